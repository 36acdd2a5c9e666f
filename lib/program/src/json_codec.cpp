#include "program/json_codec.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ctl/errors.hpp"

namespace program {

json to_json(double x) { return x; }
json to_json(std::complex<double> z) { return json::array({to_json(z.real()), to_json(z.imag())}); }
json to_json(const ctl::TransferFunction& G) {
  // both polynomials of one length, with leading zeros (MATLAB's tfdata)
  const Eigen::Index n = std::max(G.num.size(), G.den.size());
  Eigen::VectorXd num = Eigen::VectorXd::Zero(n), den = Eigen::VectorXd::Zero(n);
  num.tail(G.num.size()) = G.num;
  den.tail(G.den.size()) = G.den;
  return {{"num", to_json(num)}, {"den", to_json(den)}};
}
json to_json(const ctl::StateSpace& sys) {
  return {{"A", to_json(sys.A)}, {"B", to_json(sys.B)}, {"C", to_json(sys.C)}, {"D", to_json(sys.D)}};
}
namespace {

const char* kind_of(double x) { return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf"; }

void collect_non_finite(const json& v, const std::string& pointer, json& out) {
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (!std::isfinite(x)) out[pointer] = kind_of(x);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) collect_non_finite(v[i], pointer + "/" + std::to_string(i), out);
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) collect_non_finite(it.value(), pointer + "/" + json_pointer_token(it.key()), out);
  }
}

double non_finite_value(const json& kind, const std::string& what) {
  if (kind == "nan") return std::nan("");
  if (kind == "inf") return INFINITY;
  if (kind == "-inf") return -INFINITY;
  throw ctl::ValueError(what + " must be \"inf\", \"-inf\" or \"nan\" (got " + json_excerpt(kind) + ")");
}

}  // namespace

std::string json_pointer_token(const std::string& key) {
  std::string token;
  for (const char c : key) token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return token;
}

json non_finite_status(const json& value) {
  json out = json::object();
  collect_non_finite(value, "", out);
  return out;
}

void restore_non_finite(json& document) {
  if (document.is_array()) {
    for (json& item : document) restore_non_finite(item);
    return;
  }
  if (!document.is_object()) return;
  std::vector<std::string> statuses;
  for (auto it = document.begin(); it != document.end(); ++it) {
    restore_non_finite(it.value());
    const std::string& key = it.key();
    if (key.size() > 7 && key.compare(key.size() - 7, 7, "_status") == 0 && it.value().is_object()) statuses.push_back(key);
  }
  for (const std::string& key : statuses) {
    const std::string base = key.substr(0, key.size() - 7);
    if (!document.contains(base)) throw ctl::ValueError("'" + key + "' has no value '" + base + "' beside it");
    for (auto it = document[key].begin(); it != document[key].end(); ++it) {
      const std::string what = "'" + key + "' entry '" + it.key() + "'";
      json::json_pointer at;
      try {
        at = json::json_pointer(it.key());
      } catch (const json::exception&) {
        throw ctl::ValueError(what + " is not a JSON pointer");
      }
      if (!document[base].contains(at) || !document[base][at].is_null())
        throw ctl::ValueError(what + " does not point at a null of '" + base + "'");
      document[base][at] = non_finite_value(it.value(), what);
    }
    document.erase(key);
  }
}

std::string json_excerpt(const json& j, std::size_t bytes) {
  std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() <= bytes) return s;
  std::size_t n = bytes > 3 ? bytes - 3 : 0;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;  // not inside a character
  return s.substr(0, n) + "...";
}

double number_from_json(const json& j, const std::string& what) {
  if (j.is_number()) return j.get<double>();
  throw ctl::ValueError(what + " must be a number (got " + json_excerpt(j) + ")");
}

Eigen::VectorXd vector_from_json(const json& j, const std::string& what) {
  if (!j.is_array()) throw ctl::DimensionError(what + " must be a list of numbers (got " + json_excerpt(j) + ")");
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = number_from_json(j[i], what + "[" + std::to_string(i) + "]");
  return v;
}

Eigen::MatrixXd matrix_from_json(const json& j, const std::string& what) {
  if (!j.is_array() || j.empty() || !j[0].is_array())
    throw ctl::DimensionError(what + " must be a list of rows (got " + json_excerpt(j) + ")");
  const std::size_t n = j[0].size();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Eigen::VectorXd row = vector_from_json(j[i], what + "[" + std::to_string(i) + "]");
    if (static_cast<std::size_t>(row.size()) != n)
      throw ctl::DimensionError("the rows of " + what + " differ in length (" + std::to_string(n) + " and " +
                                std::to_string(row.size()) + ")");
    M.row(static_cast<Eigen::Index>(i)) = row.transpose();
  }
  return M;
}

std::complex<double> complex_from_json(const json& j, const std::string& what) {
  if (j.is_number()) return {j.get<double>(), 0.0};
  if (j.is_array() && j.size() == 2) return {number_from_json(j[0], what + "[0]"), number_from_json(j[1], what + "[1]")};
  throw ctl::ValueError(what + " must be a number or [re, im] (got " + json_excerpt(j) + ")");
}

Eigen::VectorXcd complex_vector_from_json(const json& j, const std::string& what) {
  if (!j.is_array()) throw ctl::DimensionError(what + " must be a list of [re, im] (got " + json_excerpt(j) + ")");
  Eigen::VectorXcd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = complex_from_json(j[i], what + "[" + std::to_string(i) + "]");
  return v;
}

}  // namespace program
