// 演習1「数式処理ソフト Mathematica を使ってみよう」: the reference solution.
#include "ex01.hpp"

#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ex01 {

namespace {
// n as decimal digits (least significant first) times m, exactly.
void multiply(std::string& digits, int m) {
  int carry = 0;
  for (char& d : digits) {
    const int v = (d - '0') * m + carry;
    d = static_cast<char>('0' + v % 10);
    carry = v / 10;
  }
  for (; carry > 0; carry /= 10) digits.push_back(static_cast<char>('0' + carry % 10));
}
}  // namespace

Values item1_exact_and_approximate(int base, int exponent, int digits, int divisor, std::complex<double> z) {
  if (base < 1 || exponent < 0 || digits < 1 || divisor == 0) throw ctl::ValueError("ex01 item 1: base >= 1, exponent >= 0, digits >= 1, divisor != 0");
  Values v;
  std::string little = "1";
  for (int k = 0; k < exponent; ++k) multiply(little, base);
  v.power_exact.assign(little.rbegin(), little.rend());
  v.power = std::pow(static_cast<double>(base), exponent);
  std::ostringstream rounded;
  rounded << std::setprecision(digits) << v.power;  // N[x, digits]: `digits` significant digits
  v.power_rounded = std::stod(rounded.str());
  v.pi_over = std::acos(-1.0) / divisor;
  const std::complex<double> I(0.0, 1.0);
  v.i_squared = I * I;
  v.i_cubed = I * I * I;
  v.z_squared = z * z;
  return v;
}

Eigen::VectorXcd item2_roots(const Eigen::VectorXd& p) { return ctl::roots(p); }

OdeComparison item3_ode(double a, double u, double x0, double t_end, int steps) {
  if (a == 0.0) throw ctl::ValueError("ex01 item 3: a must not be 0");
  const ctl::Trajectory tr = ctl::rk4([a, u](double, const Eigen::VectorXd& x) { return Eigen::VectorXd((u - a * x.array()).matrix()); },
                                      Eigen::VectorXd::Constant(1, x0), 0.0, t_end, steps);
  OdeComparison c;
  c.t = tr.t;
  c.rk4 = tr.x.col(0);
  c.closed_form = (u / a + (x0 - u / a) * (-a * tr.t.array()).exp()).matrix();
  c.max_error = (c.rk4 - c.closed_form).cwiseAbs().maxCoeff();
  return c;
}

}  // namespace ex01
