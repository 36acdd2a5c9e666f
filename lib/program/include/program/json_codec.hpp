#pragma once
/// \file json_codec.hpp
/// The one JSON form of the workbench's values, written by every program (--json), by figure
/// files and by the exercise driver, and read by the exercise driver (--input) and the grader.
///
///   number          a JSON number; NaN and ±Inf (which JSON lacks) as the strings "nan", "inf", "-inf"
///   vector          a flat list of numbers                     [1, 2, 3]
///   matrix          a list of rows                             [[1, 2], [3, 4]]
///   complex number  [re, im] (a plain number reads as real)    [-1, 2]
///   complex vector  a list of [re, im]                         [[-1, 2], [-1, -2]]
///   transfer fn     {"num": vector, "den": vector}
///   state space     {"A": matrix, "B": matrix, "C": matrix, "D": matrix}
/// Readers throw ctl::ValueError (wrong kind of value) or ctl::DimensionError (wrong shape) with
/// `what` (the key or path) in the message.
#include <Eigen/Core>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace program {

using json = nlohmann::json;

json to_json(double x);
json to_json(std::complex<double> z);
json to_json(const ctl::TransferFunction& G);
json to_json(const ctl::StateSpace& sys);
/// Non-finite numbers anywhere inside `j` written as the strings above.
json to_json(json j);
inline json to_json(const char* s) { return json(s); }
inline json to_json(const std::string& s) { return json(s); }
inline json to_json(bool b) { return json(b); }
inline json to_json(int x) { return json(x); }
inline json to_json(long x) { return json(x); }
inline json to_json(long long x) { return json(x); }
inline json to_json(unsigned x) { return json(x); }
inline json to_json(unsigned long x) { return json(x); }
/// Any Eigen vector or matrix expression: a vector (one column at compile time) as a flat list,
/// anything else as a list of rows; complex entries as [re, im].
template <typename Derived>
json to_json(const Eigen::DenseBase<Derived>& M) {
  json out = json::array();
  constexpr bool is_vector = Derived::ColsAtCompileTime == 1;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    if (is_vector) {
      out.push_back(to_json(M(i, 0)));
      continue;
    }
    json row = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(to_json(M(i, j)));
    out.push_back(std::move(row));
  }
  return out;
}

/// Readers of the same forms; non-finite strings read as NaN / ±Inf.
double number_from_json(const json& j, const std::string& what);
Eigen::VectorXd vector_from_json(const json& j, const std::string& what);
Eigen::MatrixXd matrix_from_json(const json& j, const std::string& what);
std::complex<double> complex_from_json(const json& j, const std::string& what);
Eigen::VectorXcd complex_vector_from_json(const json& j, const std::string& what);

/// The value as short text for a message: its JSON, cut to about `bytes` at a character boundary.
std::string json_excerpt(const json& j, std::size_t bytes = 60);

}  // namespace program
