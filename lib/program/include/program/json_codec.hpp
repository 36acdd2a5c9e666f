#pragma once
/// \file json_codec.hpp
/// The one JSON form of the workbench's values, written by every program (--json), by figure
/// files and by the exercise driver, and read by the exercise driver (--input) and the grader.
/// docs/JSON.md describes it for users; the programs' --json output is checked against it
/// (tests/programs/test_json_shape.cpp).
///
///   number          a JSON number in full double precision (17 significant digits)
///   non-finite      NaN and ±Inf, which JSON lacks, are null; where a Report writes the value
///                   it adds beside the key "<key>_status": {"<pointer inside the value>":
///                   "inf" | "-inf" | "nan"} ("" for the value itself), which restore_non_finite
///                   reads back. Figure files keep the null only (a gap in the curve).
///   vector          a flat list of numbers                     [1, 2, 3]
///   matrix          a list of rows                             [[1, 2], [3, 4]]
///   complex number  [re, im] (a plain number reads as real)    [-1, 2]
///   complex vector  a list of [re, im]                         [[-1, -2], [-1, 2]]
///                   (poles, zeros, roots: ascending real part, then ascending imaginary part,
///                   the order of ctl::pole)
///   polynomial      full length, descending powers             [1, 0, 2] for s² + 2
///   transfer fn     {"num": polynomial, "den": polynomial}, both of one length (MATLAB's tfdata:
///                   1/(s² + 1) is {"num": [0, 0, 1], "den": [1, 0, 1]})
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
inline json to_json(json j) { return j; }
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

/// An object key as one token of a JSON pointer (RFC 6901: '~' as "~0", '/' as "~1").
std::string json_pointer_token(const std::string& key);
/// The non-finite numbers inside `value`: {"<JSON pointer inside value>": "inf" | "-inf" | "nan"}
/// (an empty object when every number is finite).
json non_finite_status(const json& value);
/// Puts back the non-finite numbers of every "<key>_status" in `document` (at any depth) into
/// the nulls of <key>, and removes the status keys: the document then holds the values written.
/// Throws ctl::ValueError for a status that does not point at a null of its key.
void restore_non_finite(json& document);

/// Readers of the same forms (a non-finite number is one restore_non_finite has put back).
double number_from_json(const json& j, const std::string& what);
Eigen::VectorXd vector_from_json(const json& j, const std::string& what);
Eigen::MatrixXd matrix_from_json(const json& j, const std::string& what);
std::complex<double> complex_from_json(const json& j, const std::string& what);
Eigen::VectorXcd complex_vector_from_json(const json& j, const std::string& what);

/// The value as short text for a message: its JSON, cut to about `bytes` at a character boundary.
std::string json_excerpt(const json& j, std::size_t bytes = 60);

}  // namespace program
