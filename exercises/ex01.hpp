#pragma once
// 演習1「数式処理ソフト Mathematica を使ってみよう」 in C++: the item functions, shared by the
// skeleton (exercises/ex01.cpp) and the reference solution (solutions/ex01.cpp).
#include <Eigen/Core>
#include <complex>
#include <string>

namespace ex01 {

// 1-1 exact and approximate values: Mathematica's 2^100, 2.^100, N[2^100, 2], Pi/2., I*I, I^3,
// (1+I)^2, for the data's base, exponent, digits, divisor and z.
struct Values {
  std::string power_exact;    // base^exponent, exact: all its decimal digits ("1267650600228229401496703205376")
  double power = 0.0;         // base^exponent in floating point (2.^100)
  double power_rounded = 0.0; // base^exponent rounded to `digits` significant digits (N[2^100, 2] = 1.3e30)
  double pi_over = 0.0;       // π / divisor (Pi/2.)
  std::complex<double> i_squared, i_cubed;  // I*I and I^3
  std::complex<double> z_squared;           // z^2 ((1+I)^2)
};
Values item1_exact_and_approximate(int base, int exponent, int digits, int divisor, std::complex<double> z);

// 1-2 Solve / NSolve: the roots of the polynomial p (descending coefficients, p(0) != 0), all of
// them, complex ones included.
Eigen::VectorXcd item2_roots(const Eigen::VectorXd& p);

// 1-2 DSolve: x'(t) + a x(t) = u, x(0) = x0 on [0, t_end]: the closed-form solution and the
// classical Runge-Kutta solution with `steps` equal steps, both on the grid t_k = k t_end / steps.
struct OdeComparison {
  Eigen::VectorXd t;            // steps + 1 times
  Eigen::VectorXd closed_form;  // x(t_k) = u/a + (x0 - u/a) e^{-a t_k}
  Eigen::VectorXd rk4;          // the RK4 solution at t_k
  double max_error = 0.0;       // max_k |rk4_k - closed_form_k|
};
OdeComparison item3_ode(double a, double u, double x0, double t_end, int steps);

}  // namespace ex01
