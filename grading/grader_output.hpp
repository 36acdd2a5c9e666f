#pragma once
// What the grader reads from a graded program: the JSON it writes to --answers FILE (which a
// hostile program controls byte for byte) and the answers in it. No GoogleTest here, so that the fuzz target
// tests/fuzz/fuzz_grader_output.cpp can feed it arbitrary bytes.
#include <Eigen/Dense>
#include <complex>
#include <cstddef>
#include <program/json_codec.hpp>
#include <string>

namespace grade {

using program::json;
using program::to_json;

// The item K of a program's answers (the text of its --answers file): status "answered" (answers is the item's object),
// "open" (problem is the skeleton's hint), "error" (problem is the item's message) or
// "invalid_output" (problem says what is wrong with the output). Never throws.
struct ItemOutput {
  std::string status;
  std::string problem;
  json answers;
};
ItemOutput read_item_output(const std::string& out, const std::string& item);

// s cut to at most n bytes (at a UTF-8 character boundary) with the number of bytes left out.
std::string clip(const std::string& s, std::size_t n);
// JSON text with invalid UTF-8 (from a program's output) written as U+FFFD instead of throwing.
std::string json_text(const json& j, int indent = -1);

// Reading an answer in the form of program/json_codec.hpp: throws std::runtime_error (a ctl::Error
// from the codec) naming the key when it is missing or malformed. number() reads a non-number as
// NaN (which no comparison passes).
const json& get(const json& j, const std::string& key);
double number(const json& j);
Eigen::MatrixXd matrix(const json& j, const std::string& what);
Eigen::VectorXd vector(const json& j, const std::string& what);
Eigen::VectorXcd complex_vector(const json& j, const std::string& what);
std::complex<double> complex_number(const json& j, const std::string& what);

}  // namespace grade
