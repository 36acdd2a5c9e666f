// Every program's --json against the one documented shape (docs/JSON.md, json_codec.hpp), and
// its --help against its JSON: one test per program.
//   - non-finite numbers are null, each one listed in a "<key>_status" beside the key that holds
//     it, and every status entry points at such a null; no number is a string ("inf", "nan");
//   - a state space {A, B, C, D} has matrices (lists of rows) of consistent sizes;
//   - a transfer function {num, den} has both polynomials full length, of one length, den leading
//     coefficient non-zero; a key named charpoly or *polynomial is a polynomial with a non-zero
//     leading coefficient;
//   - poles, zeros, roots and eigenvalues are lists of numbers or [re, im] in the stated order
//     (ascending real part, then ascending imaginary part), except the poles of a partial-fraction
//     expansion {residues, poles, ...}, paired with their residues in MATLAB's residue order;
//   - every key of a chapter's or case study's JSON is documented in its --help exactly once
//     (a name, "a, b", a pattern with <...> or *, or a shorthand "_suffix" after a first name),
//     and every answer key of an exercise item is named in the help line of its item.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_program.hpp"
#include "test_paths.hpp"

namespace {

using nlohmann::json;

struct Problems {
  std::vector<std::string> list;
  void add(const std::string& where, const std::string& what) {
    if (list.size() < 20) list.push_back((where.empty() ? "/" : where) + ": " + what);
  }
};

std::string token(const std::string& key) {
  std::string t;
  for (const char c : key) t += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return t;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The nulls of the document and the pointers its status keys explain, both as full pointers.
void collect(const json& v, const std::string& at, std::set<std::string>& nulls, std::map<std::string, std::string>& explained,
             Problems& p) {
  if (v.is_null()) nulls.insert(at);
  if (v.is_string() && (v == "nan" || v == "inf" || v == "-inf")) p.add(at, "a non-finite number written as a string");
  if (v.is_array())
    for (std::size_t i = 0; i < v.size(); ++i) collect(v[i], at + "/" + std::to_string(i), nulls, explained, p);
  if (!v.is_object()) return;
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string& key = it.key();
    if (ends_with(key, "_status") && it.value().is_object()) {
      const std::string base = key.substr(0, key.size() - 7);
      if (!v.contains(base)) p.add(at + "/" + token(key), "a status without the key '" + base + "' beside it");
      for (auto e = it.value().begin(); e != it.value().end(); ++e) {
        if (e.value() != "inf" && e.value() != "-inf" && e.value() != "nan")
          p.add(at + "/" + token(key), "status '" + e.key() + "' is not inf, -inf or nan");
        explained[at + "/" + token(base) + e.key()] = at + "/" + token(key);
      }
      continue;
    }
    collect(it.value(), at + "/" + token(key), nulls, explained, p);
  }
}

bool is_matrix(const json& m) {
  if (!m.is_array() || m.empty() || !m[0].is_array()) return false;
  return std::all_of(m.begin(), m.end(), [&](const json& row) {
    return row.is_array() && row.size() == m[0].size() &&
           std::all_of(row.begin(), row.end(), [](const json& x) { return x.is_number() || x.is_null(); });
  });
}

std::size_t rows(const json& m) { return m.size(); }
std::size_t cols(const json& m) { return m[0].size(); }

bool is_polynomial(const json& p) {
  return p.is_array() && !p.empty() && std::all_of(p.begin(), p.end(), [](const json& x) { return x.is_number(); });
}

// Numbers or [re, im] pairs as complex values; false when the list is something else.
bool complex_list(const json& v, std::vector<std::complex<double>>& out) {
  if (!v.is_array()) return false;
  for (const json& z : v) {
    if (z.is_number()) {
      out.emplace_back(z.get<double>(), 0.0);
    } else if (z.is_array() && z.size() == 2 && z[0].is_number() && z[1].is_number()) {
      out.emplace_back(z[0].get<double>(), z[1].get<double>());
    } else {
      return false;
    }
  }
  return true;
}

bool names_a_root_set(const std::string& key) {
  static const std::regex root_set("(^|_)(poles|zeros|roots|eigenvalues)$");
  return std::regex_search(key, root_set);
}

void check_forms(const json& v, const std::string& at, const std::string& key, Problems& p) {
  if (v.is_object()) {
    if (v.contains("A") && v.contains("B") && v.contains("C") && v.contains("D")) {
      const json &A = v["A"], &B = v["B"], &C = v["C"], &D = v["D"];
      if (!is_matrix(A) || !is_matrix(B) || !is_matrix(C) || !is_matrix(D)) {
        p.add(at, "a state space whose A, B, C, D are not all lists of rows of one length");
      } else if (rows(A) != cols(A) || rows(B) != rows(A) || cols(C) != cols(A) || rows(D) != rows(C) || cols(D) != cols(B)) {
        p.add(at, "a state space with inconsistent sizes");
      }
    }
    if (v.contains("num") && v.contains("den")) {
      const json &num = v["num"], &den = v["den"];
      if (!is_polynomial(num) || !is_polynomial(den)) {
        p.add(at, "a transfer function whose num and den are not lists of numbers");
      } else if (num.size() != den.size()) {
        p.add(at, "num and den of different lengths (" + std::to_string(num.size()) + ", " + std::to_string(den.size()) +
                      "): both full length");
      } else if (std::all_of(den.begin(), den.end(), [](const json& x) { return x.get<double>() == 0.0; })) {
        p.add(at, "a zero denominator");
      } else if (num[0].get<double>() == 0.0 && den[0].get<double>() == 0.0) {
        p.add(at, "num and den both start with 0: one coefficient too many");
      }
    }
    // A partial-fraction expansion {residues, poles, powers} keeps the pairs in MATLAB's residue order.
    const bool expansion = v.contains("residues");
    for (auto it = v.begin(); it != v.end(); ++it)
      check_forms(it.value(), at + "/" + token(it.key()), expansion && it.key() == "poles" ? "expansion poles" : it.key(), p);
    return;
  }
  if (!v.is_array()) return;
  if ((key == "charpoly" || ends_with(key, "charpoly") || ends_with(key, "polynomial")) && is_polynomial(v) &&
      v[0].get<double>() == 0.0)
    p.add(at, "a polynomial with a zero leading coefficient (full length, descending powers)");
  std::vector<std::complex<double>> z;
  if (names_a_root_set(key) && complex_list(v, z)) {
    for (std::size_t k = 1; k < z.size(); ++k) {
      const std::complex<double> a = z[k - 1], b = z[k];
      const double tol = 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
      // ascending real part; where the real parts agree to rounding, ascending imaginary part
      // (or the exact real order, which a sort by real part keeps for a pair split by rounding)
      const bool ordered = std::abs(a.real() - b.real()) <= tol ? a.imag() <= b.imag() + tol || a.real() < b.real()
                                                                : a.real() < b.real();
      if (!ordered) {
        std::ostringstream s;
        s << "roots not in ascending real, then imaginary part: " << a << " before " << b;
        p.add(at, s.str());
        break;
      }
    }
    return;  // a root set: its [re, im] pairs are not lists of their own
  }
  for (std::size_t i = 0; i < v.size(); ++i) check_forms(v[i], at + "/" + std::to_string(i), key, p);
}

// The "JSON keys" lines of --help: {documented key field, meaning}.
std::vector<std::pair<std::string, std::string>> help_keys(const std::string& help) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(help);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("JSON keys", 0) == 0) {
      inside = true;
      std::getline(in, line);  // the second line of the heading
      continue;
    }
    if (!inside) continue;
    if (line.empty() || line.rfind("  ", 0) != 0) break;
    const std::size_t gap = line.find("  ", 2);
    if (gap == std::string::npos) {
      out.emplace_back(line.substr(2), "");
      continue;
    }
    const std::size_t meaning = line.find_first_not_of(' ', gap);
    out.emplace_back(line.substr(2, gap - 2), meaning == std::string::npos ? "" : line.substr(meaning));
  }
  return out;
}

// The names of one documented key field: "a, b", "x {fields}", "p_<L>_gm, _gm_db" (the shorthand
// replaces the first name from its last "_gm"), as regular expressions (<...> and * any text)
// with the number of their literal characters.
std::vector<std::pair<std::regex, std::size_t>> key_patterns(const std::string& field) {
  std::vector<std::string> names;
  std::string rest;  // the field without the structures it shows: "x {a, b}", "t [{k, ...}]"
  int depth = 0;
  for (const char c : field) {
    depth += (c == '{' || c == '[') - (c == '}' || c == ']');
    if (depth == 0 && c != '}' && c != ']') rest += c;
  }
  for (std::size_t at = 0; at <= rest.size();) {
    std::size_t comma = rest.find(", ", at);
    if (comma == std::string::npos) comma = rest.size();
    std::string name = rest.substr(at, comma - at);
    name = name.substr(0, name.find_first_of(" {["));
    if (!name.empty() && name[0] == '_' && !names.empty()) {
      const std::string first = names.front();
      const std::string head = name.substr(0, name.find('_', 1));
      const std::size_t from = first.rfind(head);
      name = (from == std::string::npos ? first.substr(0, first.rfind('_')) : first.substr(0, from)) + name;
    }
    if (!name.empty()) names.push_back(name);
    at = comma + 2;
  }
  std::vector<std::pair<std::regex, std::size_t>> out;
  for (const std::string& name : names) {
    std::string re;
    std::size_t literal = 0;
    for (std::size_t i = 0; i < name.size(); ++i) {
      const char c = name[i];
      if (c == '<') {
        i = name.find('>', i);
        if (i == std::string::npos) i = name.size();
        re += ".+";
      } else if (c == '*') {
        re += ".*";
      } else if (std::string("\\^$.|?+()[]{}").find(c) != std::string::npos) {
        re += std::string("\\") + c;
        ++literal;
      } else {
        re += c;
        ++literal;
      }
    }
    out.emplace_back(std::regex(re), literal);
  }
  return out;
}

bool is_exercise(const std::string& program) { return std::regex_match(program, std::regex("ex[0-9][0-9](_solution)?")); }

class JsonShape : public testing::TestWithParam<std::string> {};

TEST_P(JsonShape, IsTheDocumentedShape) {
  const std::string program = GetParam();
  const ctl_test::ProgramResult run = ctl_test::run_program(ctl_test::program_path(program), {"--json"}, 240);
  ASSERT_EQ(run.exit_code, 0) << program << " --json: " << run.err.substr(0, 400);
  json doc;
  ASSERT_NO_THROW(doc = json::parse(run.out)) << program << " --json is not JSON";
  ASSERT_TRUE(doc.is_object());

  Problems p;
  std::set<std::string> nulls;
  std::map<std::string, std::string> explained;
  collect(doc, "", nulls, explained, p);
  for (const std::string& n : nulls)
    if (!explained.count(n)) p.add(n, "null without a status (\"<key>_status\") beside its key");
  for (const auto& [at, status] : explained)
    if (!nulls.count(at)) p.add(status, "lists '" + at + "', which is not a null");
  check_forms(doc, "", "", p);

  const ctl_test::ProgramResult help = ctl_test::run_program(ctl_test::program_path(program), {"--help"}, 60);
  ASSERT_EQ(help.exit_code, 0) << program << " --help";
  const auto documented = help_keys(help.out);
  ASSERT_FALSE(documented.empty()) << program << " --help documents no JSON key";
  if (is_exercise(program)) {
    for (const auto& [id, item] : doc["items"].items()) {
      const std::regex names_item("(^|, )items\\." + id + "(,|$)");
      const auto line = std::find_if(documented.begin(), documented.end(),
                                     [&](const auto& d) { return std::regex_search(d.first, names_item); });
      if (line == documented.end()) {
        p.add("/items/" + id, "no help line items." + id);
        continue;
      }
      for (const auto& [key, value] : item.items()) {
        if (key == "title" || key == "status" || ends_with(key, "_status") || item["status"] != "answered") continue;
        if (!std::regex_search(line->second, std::regex("(^|[^A-Za-z0-9_])" + key + "($|[^A-Za-z0-9_])")))
          p.add("/items/" + id + "/" + key, "not named in the help line items." + id + " (" + line->second + ")");
      }
    }
  } else {
    // A key matched by several documented names is documented by the most specific one (the
    // most literal characters: "ex6_<L>_all_gm" before "ex6_<L>_gm"); two of equal rank are two
    // documentations of one key.
    std::vector<std::pair<std::string, std::vector<std::pair<std::regex, std::size_t>>>> patterns;
    for (const auto& d : documented) patterns.emplace_back(d.first, key_patterns(d.first));
    for (const auto& [key, value] : doc.items()) {
      if (ends_with(key, "_status")) continue;
      std::size_t best = 0;
      std::vector<std::string> where;
      for (const auto& [field, names] : patterns)
        for (const auto& [re, literal] : names) {
          if (!std::regex_match(key, re) || literal < best) continue;
          if (literal > best) where.clear();
          best = literal;
          where.push_back(field);
        }
      if (where.empty()) p.add("/" + token(key), "not documented in --help");
      if (where.size() > 1) p.add("/" + token(key), "documented " + std::to_string(where.size()) + " times (" + where[0] + "; " + where[1] + ")");
    }
  }
  std::string all;
  for (const std::string& s : p.list) all += "\n  " + s;
  EXPECT_TRUE(p.list.empty()) << program << ":" << all;
}

INSTANTIATE_TEST_SUITE_P(EveryProgram, JsonShape, testing::ValuesIn(ctl_test::programs()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
