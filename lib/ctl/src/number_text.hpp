#pragma once
/// \file number_text.hpp
/// Private to lib/src: numbers in error messages, six significant digits throughout.
#include <Eigen/Core>
#include <complex>
#include <string>

namespace ctl::detail {

/// x as "%.6g": "0.333333", "1e-12", "inf", "nan".
std::string num(double x);

/// "a+bi" (as num for a real z): "-1+2i", "0.5".
std::string complex_str(std::complex<double> z);

/// Descending coefficients as "s^2 + 3s - 0.5" (as num per coefficient; zero terms left out).
std::string polynomial_str(const Eigen::VectorXd& p);

}  // namespace ctl::detail
