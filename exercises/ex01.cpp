// 演習1「数式処理ソフト Mathematica を使ってみよう」: your answers. Replace each `throw` by the
// computation; `ex01` shows every item, `ex01 --item 2` one, `./workbench grade ex01` grades them.
// Declarations and the meaning of every argument and result: ex01.hpp.
#include "ex01.hpp"

#include <ctl/ctl.hpp>

namespace ex01 {

Values item1_exact_and_approximate(int base, int exponent, int digits, int divisor, std::complex<double> z) {
  (void)base, (void)exponent, (void)digits, (void)divisor, (void)z;
  throw ctl::NotImplemented(
      "演習1-1: exact: multiply a decimal digit string by base, exponent times (a double has 16 digits, not 31); "
      "approximate: std::pow(base, exponent), rounded with std::ostringstream << std::setprecision(digits); "
      "π is std::acos(-1.0); I is std::complex<double>(0, 1)");
}

Eigen::VectorXcd item2_roots(const Eigen::VectorXd& p) {
  (void)p;
  throw ctl::NotImplemented("演習1-2: ctl::roots(p) (MATLAB roots, NSolve): the eigenvalues of the companion matrix");
}

OdeComparison item3_ode(double a, double u, double x0, double t_end, int steps) {
  (void)a, (void)u, (void)x0, (void)t_end, (void)steps;
  throw ctl::NotImplemented(
      "演習1-2 (DSolve): closed form x(t) = u/a + (x0 - u/a) e^{-at}; numerically ctl::rk4(f, x0, 0, t_end, steps) "
      "with f(t, x) = u - a x (ode.hpp), Trajectory.t and .x");
}

}  // namespace ex01
