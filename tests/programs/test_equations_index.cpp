// docs/equations.tsv, the index of the lecture's numbered equations, against the repository: its
// header, one well-formed row per equation with no number missing, and every function, program,
// section and JSON key it names exists (the keys in the programs' --json output, each program run
// once). The lecture text itself is not read here (it is not part of the repository): the number
// of equations per chapter is written down below, counted in the lecture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_program.hpp"
#include "test_paths.hpp"

namespace {

using nlohmann::json;

// The columns, in this order (README.md, "Course map"): the equation number as the lecture prints
// it without parentheses, what it says (English, then Japanese), the ctl functions that implement
// or show it (comma-separated, qualified: ctl::care, ctl::LagrangianSystem::energy), the program
// that prints it, the section heading it is printed under, and a JSON pointer into that program's
// --json output that carries a number of it. Empty cells mean "none".
const std::vector<std::string> kHeader{"equation", "what", "内容", "function", "program", "section", "json_key"};

// Numbered equations per chapter of the lecture (制御工学特論), 203 in all: (2-1)-(2-26),
// (3-1)-(3-27), (4-1)-(4-18), (6-1)-(6-10), (7-1)-(7-21), (8-1)-(8-19), (9-1)-(9-20),
// (10-1)-(10-12), (11-1)-(11-15), (12-1)-(12-14) and appendix D (D-1)-(D-21). Chapters 1 and 5
// and appendices A, B, C, E number none (chapter 5 repeats (3-18), (3-20), (4-15)). The text also
// cites (5-8) and (D-25), which it never defines (ERRATA.md: (D-25)).
const std::map<std::string, int> kEquationsPerChapter{{"2", 26},  {"3", 27},  {"4", 18},  {"6", 10},
                                                      {"7", 21},  {"8", 19},  {"9", 20},  {"10", 12},
                                                      {"11", 15}, {"12", 14}, {"D", 21}};

struct Row {
  int line = 0;
  std::vector<std::string> cells;
  const std::string& operator[](std::size_t i) const { return cells[i]; }
  std::string where() const { return "docs/equations.tsv line " + std::to_string(line); }
};

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    cells.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return cells;
    start = tab + 1;
  }
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!trim(item).empty()) out.push_back(trim(item));
  return out;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The header line and the rows of docs/equations.tsv (read once).
struct Index {
  std::vector<std::string> header;
  std::vector<Row> rows;
  bool found = false;
};
const Index& equation_index() {
  static const Index idx = [] {
    Index out;
    std::ifstream in(ctl_test::source_dir() + "/docs/equations.tsv");
    out.found = static_cast<bool>(in);
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (n == 1) {
        out.header = split_tabs(line);
        continue;
      }
      if (line.empty()) continue;
      out.rows.push_back({n, split_tabs(line)});
    }
    return out;
  }();
  return idx;
}

// Rows with the documented number of cells (the others are reported by the header test).
std::vector<Row> rows() {
  std::vector<Row> out;
  for (const Row& r : equation_index().rows)
    if (r.cells.size() == kHeader.size()) out.push_back(r);
  return out;
}

// "8-18" -> ("8", 18); false unless chapter 1-12 or appendix A-E, number from 1, no leading zero.
bool parse_equation(const std::string& eq, std::string& chapter, int& number) {
  const auto dash = eq.find('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 >= eq.size()) return false;
  chapter = eq.substr(0, dash);
  const std::string num = eq.substr(dash + 1);
  const bool letter = chapter.size() == 1 && chapter[0] >= 'A' && chapter[0] <= 'E';
  bool digits = !chapter.empty() && chapter.size() <= 2 && chapter[0] != '0';
  for (char c : chapter) digits = digits && std::isdigit(static_cast<unsigned char>(c));
  if (digits && (std::stoi(chapter) < 1 || std::stoi(chapter) > 12)) return false;
  if (!letter && !digits) return false;
  if (num.size() > 2 || num[0] == '0') return false;
  for (char c : num)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  number = std::stoi(num);
  return true;
}

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// `name` as a whole word followed (after blanks) by `(`: a declaration or definition of a
// function or member function in the headers' text.
bool declares_function(const std::string& text, const std::string& name) {
  for (std::size_t pos = text.find(name); pos != std::string::npos; pos = text.find(name, pos + 1)) {
    if (pos > 0 && is_identifier_char(text[pos - 1])) continue;
    std::size_t end = pos + name.size();
    if (end < text.size() && is_identifier_char(text[end])) continue;
    while (end < text.size() && (text[end] == ' ' || text[end] == '\n')) ++end;
    if (end < text.size() && text[end] == '(') return true;
  }
  return false;
}

// `struct Name` or `class Name` as whole words.
bool declares_type(const std::string& text, const std::string& name) {
  for (const char* kw : {"struct ", "class "}) {
    const std::string what = std::string(kw) + name;
    for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) {
      const std::size_t end = pos + what.size();
      if ((pos == 0 || !is_identifier_char(text[pos - 1])) && (end >= text.size() || !is_identifier_char(text[end])))
        return true;
    }
  }
  return false;
}

// `"<section>"` as the first argument of a Report::section call: section("8-2", ...) or
// section({"演習8-2, 8-3"}, ...).
bool has_section_call(const std::string& text, const std::string& section) {
  const std::string quoted = "\"" + section + "\"";
  for (std::size_t pos = text.find(quoted); pos != std::string::npos; pos = text.find(quoted, pos + 1)) {
    std::size_t k = pos;
    auto skip_blanks = [&] {
      while (k > 0 && (text[k - 1] == ' ' || text[k - 1] == '\n')) --k;
    };
    skip_blanks();
    if (k > 0 && text[k - 1] == '{') {
      --k;
      skip_blanks();
    }
    const std::string call = "section(";
    if (k >= call.size() && text.compare(k - call.size(), call.size(), call) == 0) return true;
  }
  return false;
}

// A number somewhere in the value (non-finite ones too, as run_json restores them).
bool carries_number(const json& v) {
  if (v.is_number()) return true;
  if (v.is_array() || v.is_object()) {
    for (const auto& x : v)
      if (carries_number(x)) return true;
  }
  return false;
}

}  // namespace

TEST(EquationIndex, HeaderIsAsDocumented) {
  ASSERT_TRUE(equation_index().found) << "docs/equations.tsv is missing in " << ctl_test::source_dir();
  EXPECT_EQ(equation_index().header, kHeader);
  ASSERT_FALSE(equation_index().rows.empty());
  for (const Row& r : equation_index().rows) {
    EXPECT_EQ(r.cells.size(), kHeader.size()) << r.where() << ": " << r.cells.size() << " tab-separated cells";
  }
}

TEST(EquationIndex, EveryEquationOnceWellFormedAndNoneMissing) {
  std::map<std::string, std::set<int>> numbers;
  std::set<std::string> seen;
  for (const Row& r : rows()) {
    std::string chapter;
    int number = 0;
    ASSERT_TRUE(parse_equation(r[0], chapter, number)) << r.where() << ": '" << r[0] << "' is not N-M or D-M";
    EXPECT_TRUE(seen.insert(r[0]).second) << r.where() << ": " << r[0] << " listed twice";
    numbers[chapter].insert(number);
    EXPECT_FALSE(trim(r[1]).empty()) << r.where() << ": " << r[0] << " says nothing in 'what'";
  }
  // Contiguous per chapter: (N-1) to the largest (N-M) with no gap ...
  for (const auto& [chapter, set] : numbers) {
    for (int k = 1; k <= *set.rbegin(); ++k)
      EXPECT_TRUE(set.count(k)) << "(" << chapter << "-" << k << ") is missing from docs/equations.tsv";
  }
  // ... and as many as the lecture numbers (which also catches a missing last equation).
  std::map<std::string, int> counts;
  for (const auto& [chapter, set] : numbers) counts[chapter] = static_cast<int>(set.size());
  EXPECT_EQ(counts, kEquationsPerChapter);
}

TEST(EquationIndex, FunctionsAreDeclaredInTheLibraryHeaders) {
  std::string headers;
  for (const auto& entry : std::filesystem::directory_iterator(ctl_test::source_dir() + "/lib/ctl/include/ctl"))
    if (entry.path().extension() == ".hpp") headers += read_file(entry.path()) + "\n";
  ASSERT_FALSE(headers.empty());
  int named = 0;
  for (const Row& r : rows()) {
    for (const std::string& f : split_list(r[3])) {
      ++named;
      ASSERT_EQ(f.rfind("ctl::", 0), 0u) << r.where() << ": '" << f << "' is not a ctl:: name";
      std::vector<std::string> parts;
      for (std::size_t start = 5;;) {
        const std::size_t sep = f.find("::", start);
        parts.push_back(f.substr(start, sep == std::string::npos ? std::string::npos : sep - start));
        if (sep == std::string::npos) break;
        start = sep + 2;
      }
      for (std::size_t i = 0; i + 1 < parts.size(); ++i)
        EXPECT_TRUE(declares_type(headers, parts[i])) << r.where() << " (" << r[0] << "): no struct/class " << parts[i]
                                                      << " in lib/ctl/include/ctl";
      EXPECT_TRUE(declares_function(headers, parts.back()))
          << r.where() << " (" << r[0] << "): " << f << " is not declared in lib/ctl/include/ctl/*.hpp";
    }
  }
  EXPECT_GT(named, 0);
}

TEST(EquationIndex, ProgramsAreBuiltAndPrintTheSections) {
  std::string sources;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(ctl_test::source_dir() + "/chapters"))
    if (entry.path().extension() == ".cpp" || entry.path().extension() == ".hpp") sources += read_file(entry.path()) + "\n";
  for (const Row& r : rows()) {
    const std::string& program = r[4];
    if (program.empty()) {
      // Nothing to look at without a program.
      EXPECT_TRUE(r[5].empty() && r[6].empty()) << r.where() << " (" << r[0] << "): a section or key without a program";
      continue;
    }
    EXPECT_TRUE(std::filesystem::is_regular_file(ctl_test::bin_dir() + "/" + program))
        << r.where() << " (" << r[0] << "): " << program << " is not a program of the build (" << ctl_test::bin_dir() << ")";
    EXPECT_FALSE(r[5].empty()) << r.where() << " (" << r[0] << "): " << program << " without a section";
    if (!r[5].empty()) {
      EXPECT_TRUE(has_section_call(sources, r[5]))
          << r.where() << " (" << r[0] << "): no r.section(\"" << r[5] << "\", ...) in chapters/";
    }
  }
}

TEST(EquationIndex, JsonKeysAreInTheProgramsOutput) {
  // Each program named with a key runs once (--json), all of them at the same time.
  std::map<std::string, std::future<json>> runs;
  for (const Row& r : rows())
    if (!r[6].empty() && !r[4].empty() && !runs.count(r[4]) &&
        std::filesystem::is_regular_file(ctl_test::bin_dir() + "/" + r[4]))
      runs.emplace(r[4], std::async(std::launch::async, [p = r[4]] { return ctl_test::run_json(p, {}, 120.0); }));
  std::map<std::string, json> output;
  for (auto& [program, run] : runs) output[program] = run.get();
  int keys = 0;
  for (const Row& r : rows()) {
    const std::string& key = r[6];
    if (key.empty()) continue;
    ++keys;
    ASSERT_FALSE(r[4].empty()) << r.where() << ": key " << key << " without a program";
    const auto out = output.find(r[4]);
    ASSERT_NE(out, output.end()) << r.where() << ": " << r[4] << " did not run";
    const std::string pointer = key.front() == '/' ? key : "/" + key;
    json::json_pointer ptr;
    try {
      ptr = json::json_pointer(pointer);
    } catch (const json::exception& e) {
      ADD_FAILURE() << r.where() << ": '" << key << "' is not a JSON pointer: " << e.what();
      continue;
    }
    if (!out->second.contains(ptr)) {
      ADD_FAILURE() << r.where() << " (" << r[0] << "): " << r[4] << " --json has no " << pointer;
      continue;
    }
    EXPECT_TRUE(carries_number(out->second.at(ptr)))
        << r.where() << " (" << r[0] << "): " << r[4] << " " << pointer << " holds no number: " << out->second.at(ptr).dump();
  }
  EXPECT_GT(keys, 0);
}
