#pragma once
// What the grader reads from a graded program: its --json output (which a hostile program
// controls byte for byte) and the answers in it. No GoogleTest here, so that the fuzz target
// tests/fuzz/fuzz_grader_output.cpp can feed it arbitrary bytes.
#include <Eigen/Dense>
#include <complex>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace grade {

using json = nlohmann::json;

// The item K of a program's --json output: status "answered" (answers is the item's object),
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

// Reading an answer: throws std::runtime_error naming the key when it is missing or malformed.
// Non-numbers read as NaN (which no comparison passes); "inf" and "-inf" as infinities.
const json& get(const json& j, const std::string& key);
double number(const json& j);
Eigen::MatrixXd matrix(const json& j, const std::string& what);
Eigen::VectorXd vector(const json& j, const std::string& what);
Eigen::VectorXcd complex_vector(const json& j, const std::string& what);
std::complex<double> complex_number(const json& j, const std::string& what);
json to_json(const Eigen::MatrixXd& M);
json to_json(const Eigen::VectorXd& v);
json to_json(const Eigen::VectorXcd& v);

}  // namespace grade
