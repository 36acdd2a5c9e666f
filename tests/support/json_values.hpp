#pragma once
// Reading the values a program prints under --json (after run_json has put back its non-finite
// numbers, program::restore_non_finite), shared by the program tests: numbers, vectors, complex lists [[re, im], ...], matrices (lists of
// rows), and the complex evaluation of a coefficient list the tests check them with.
#include <Eigen/Core>
#include <complex>
#include <nlohmann/json.hpp>
#include <vector>

namespace ctl_test {

// A JSON number (NaN and ±Inf as restored); anything else (null, strings) as NaN.
double num(const nlohmann::json& j);
std::vector<double> vec(const nlohmann::json& j);
std::vector<std::complex<double>> cvec(const nlohmann::json& j);
Eigen::MatrixXd mat(const nlohmann::json& j);
// p(s) for descending coefficients p, by Horner's rule.
std::complex<double> polyval(const std::vector<double>& p, std::complex<double> s);

}  // namespace ctl_test
