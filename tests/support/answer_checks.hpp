#pragma once
// Checks of the values a program prints under --json, shared by the program and exercise tests:
// a transfer function by its values, a set of complex numbers in any order, a polynomial
// coefficient by coefficient. Each adds GoogleTest failures that name what differs.
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ctl_test {

// The JSON transfer function {num, den} equals n/d (descending powers) as a rational function:
// their values at a few complex points agree within tol (relative to max(1, |n/d|)).
void expect_tf(const nlohmann::json& G, const std::vector<double>& n, const std::vector<double>& d, double tol = 1e-9);

// got and want hold the same values in any order: each expected value is matched once, within tol.
void expect_same_set(std::vector<std::complex<double>> got, const std::vector<std::complex<double>>& want, double tol);

// Coefficient-wise comparison relative to max(1, |want_k|).
void expect_poly(const std::vector<double>& got, const std::vector<double>& want, double tol, const std::string& what);

}  // namespace ctl_test
