// 演習1「数式処理ソフト Mathematica を使ってみよう」: your answers. Replace each `throw` by the
// computation; `ex01` shows every item, `ex01 --item 2` one, `./workbench grade ex01` grades them.
// Declarations and the meaning of every argument and result: ex01.hpp.
#include "ex01.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

#include <cmath>    // std::pow, std::acos
#include <iomanip>  // std::setprecision
#include <sstream>  // std::ostringstream
#include <string>

namespace ex01 {

Values item1_exact_and_approximate(int base, int exponent, int digits, int divisor, std::complex<double> z) {
  (void)base, (void)exponent, (void)digits, (void)divisor, (void)z;
  throw ctl::NotImplemented(
      "演習1-1: exact: a double has 16 digits, not 31, so keep base^exponent as a decimal digit string and "
      "multiply it by base, exponent times (`std::string exact = \"1\";`, one digit at a time with a carry); "
      "approximate: `double power = std::pow(base, exponent);`, rounded through `std::ostringstream out; out << "
      "std::setprecision(digits) << power;` and `std::stod(out.str())`; π is `std::acos(-1.0)`; I is "
      "`std::complex<double> I(0.0, 1.0);`, so `I * I`, `I * I * I` and `z * z`");
}

Eigen::VectorXcd item2_roots(const Eigen::VectorXd& p) {
  (void)p;
  throw ctl::NotImplemented(
      "演習1-2: `Eigen::VectorXcd r = ctl::roots(p);` (MATLAB roots, NSolve): the eigenvalues of the companion "
      "matrix");
}

OdeComparison item3_ode(double a, double u, double x0, double t_end, int steps) {
  (void)a, (void)u, (void)x0, (void)t_end, (void)steps;
  throw ctl::NotImplemented(
      "演習1-2 (DSolve): closed form x(t) = u/a + (x0 - u/a) e^{-at}, in C++ `u / a + (x0 - u / a) * std::exp(-a "
      "* t_end)`; numerically with the right-hand side f(t, x) = u - a x as a lambda (ode.hpp) `auto f = [a, "
      "u](double, const Eigen::VectorXd& x) -> Eigen::VectorXd { return Eigen::VectorXd::Constant(1, u - a * "
      "x(0)); };` and `ctl::Trajectory r = ctl::rk4(f, Eigen::VectorXd::Constant(1, x0), 0.0, t_end, steps);`: "
      "the times `r.t`, the solution `r.x.col(0)` (column 0 of the state, one row per time)");
}

}  // namespace ex01
