#include "program/json_codec.hpp"

#include <cmath>

#include "ctl/errors.hpp"

namespace program {

json to_json(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}
json to_json(std::complex<double> z) { return json::array({to_json(z.real()), to_json(z.imag())}); }
json to_json(const ctl::TransferFunction& G) { return {{"num", to_json(G.num)}, {"den", to_json(G.den)}}; }
json to_json(const ctl::StateSpace& sys) {
  return {{"A", to_json(sys.A)}, {"B", to_json(sys.B)}, {"C", to_json(sys.C)}, {"D", to_json(sys.D)}};
}
json to_json(json j) {
  if (j.is_number_float()) return to_json(j.get<double>());
  if (j.is_structured())
    for (auto& item : j) item = to_json(std::move(item));
  return j;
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
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return std::nan("");
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
  }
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
