// The graded tests of 演習1 (exact and approximate values, the roots of polynomials, a first-order
// ODE (closed form and RK4)): one TEST per item, named ex01.itemK_what, with its points and a hint
// for the student (GRADE). Each runs the program on the lecture's data and on seeded random
// variants (grade::check_variants: an answer typed in from the lecture fails) and compares with
// references computed here by ctl from the data it generated — never with numbers of the program
// under test, nor with numbers written into this file (the lecture's data is data).
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "exercise_inputs.hpp"
#include "grader.hpp"
#include "shared.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using grade::json;

namespace {

json ex01_lecture() { return ctl_test::lecture_input("ex01"); }

json ex01_random(std::mt19937_64& g) {
  json polys = json::array();
  for (int k = 0; k < 2; ++k) {
    const int degree = grade::uniform_int(g, 3, 7);
    VectorXd p = grade::random_matrix(g, degree + 1, 1, -3.0, 3.0).col(0);
    p(0) = grade::uniform_int(g, 1, 3);
    polys.push_back(grade::to_json(p));
  }
  int zr = 0, zi = 0;
  while (zr == 0 && zi == 0) zr = grade::uniform_int(g, -3, 3), zi = grade::uniform_int(g, -3, 3);
  return {{"base", grade::uniform_int(g, 2, 9)},
          {"exponent", grade::uniform_int(g, 10, 150)},
          {"digits", grade::uniform_int(g, 1, 6)},
          {"pi_divisor", grade::uniform_int(g, 1, 12)},
          {"z", json::array({zr, zi})},
          {"polynomials", polys},
          {"ode", {{"a", std::round(grade::uniform(g, 0.2, 3.0) * 10) / 10},
                   {"u", std::round(grade::uniform(g, -2.0, 2.0) * 10) / 10},
                   {"x0", std::round(grade::uniform(g, -1.0, 1.0) * 10) / 10},
                   {"t_end", grade::uniform_int(g, 2, 8)},
                   {"steps", grade::uniform_int(g, 20, 100)}}}};
}

// base^exponent in decimal, exactly (schoolbook multiplication, most significant digit first).
std::string exact_power(int base, int exponent) {
  std::vector<int> digits{1};  // least significant first
  for (int k = 0; k < exponent; ++k) {
    int carry = 0;
    for (int& d : digits) {
      const int v = d * base + carry;
      d = v % 10;
      carry = v / 10;
    }
    for (; carry; carry /= 10) digits.push_back(carry % 10);
  }
  std::string s;
  for (auto it = digits.rbegin(); it != digits.rend(); ++it) s += static_cast<char>('0' + *it);
  return s;
}

bool close_complex(const std::string& what, const json& got, std::complex<double> want, double tol) {
  const std::complex<double> z = grade::complex_number(got, what);
  MatrixXd g(1, 2), w(1, 2);
  g << z.real(), z.imag();
  w << want.real(), want.imag();
  return grade::close(what + " [re, im]", g, w, 0.0, tol);
}

TEST(ex01, item1_exact_and_approximate) {
  GRADE(2, "演習1-1: base^exponent exactly (every decimal digit, as a string), as a double, and rounded to `digits` "
           "significant digits (N[x, n]); π/divisor; I·I, I³ and z² as complex numbers. Reread 演習1 (厳密値と近似値).");
  grade::check_variants("1", ex01_lecture(), ex01_random, [](const grade::Variant& v, const json& a) {
    const int base = v.data["base"], exponent = v.data["exponent"], digits = v.data["digits"], divisor = v.data["pi_divisor"];
    const json& exact = grade::get(a, "power_exact");
    const std::string want = exact_power(base, exponent);
    if (!exact.is_string() || exact.get<std::string>() != want) {
      grade::wrong(v.label + ": " + std::to_string(base) + "^" + std::to_string(exponent) + " exactly is " + want + " (" +
                   std::to_string(want.size()) + " digits), got " + exact.dump() +
                   " — a double holds only about 16 significant digits");
      return false;
    }
    const double power = std::pow(static_cast<double>(base), exponent);
    if (!grade::close(v.label + ": base^exponent as a double", grade::number(grade::get(a, "power")), power, 1e-14, 0.0)) return false;
    const double unit = std::pow(10.0, std::floor(std::log10(power)) - digits + 1);
    if (!grade::close(v.label + ": base^exponent to " + std::to_string(digits) + " significant digits",
                      grade::number(grade::get(a, "power_rounded")), std::round(power / unit) * unit, 1e-12, 0.0))
      return false;
    if (!grade::close(v.label + ": π / " + std::to_string(divisor), grade::number(grade::get(a, "pi_over")), std::acos(-1.0) / divisor,
                      1e-15, 0.0))
      return false;
    const std::complex<double> I(0.0, 1.0);
    const std::complex<double> z(grade::number(v.data["z"][0]), grade::number(v.data["z"][1]));
    if (!close_complex(v.label + ": I·I", grade::get(a, "i_squared"), I * I, 1e-15)) return false;
    if (!close_complex(v.label + ": I³", grade::get(a, "i_cubed"), I * I * I, 1e-15)) return false;
    return close_complex(v.label + ": z²", grade::get(a, "z_squared"), z * z, 1e-12);
  });
}

TEST(ex01, item2_roots) {
  GRADE(2, "演習1-2: all roots (complex ones included) of each polynomial. Reread 演習1-2 (Solve, NSolve); ctl::roots(p).");
  grade::check_variants("2", ex01_lecture(), ex01_random, [](const grade::Variant& v, const json& a) {
    const json& roots = grade::get(a, "roots");
    if (!grade::is_list(roots, v.data["polynomials"].size(),
                        v.label + ": expected one list of roots per polynomial"))
      return false;
    for (std::size_t k = 0; k < roots.size(); ++k) {
      const VectorXd p = grade::vector(v.data["polynomials"][k], "polynomial");
      if (!grade::same_roots(v.label + ": roots of polynomial " + std::to_string(k + 1), grade::complex_vector(roots[k], "roots"), p, 1e-8))
        return false;
    }
    return true;
  });
}

TEST(ex01, item3_ode) {
  GRADE(2, "演習1-2 (DSolve): x' + a x = u, x(0) = x0: the closed-form solution and the RK4 solution on the grid "
           "t_k = k t_end/steps, and their largest difference. Reread 演習1-2; ctl::rk4 (ode.hpp).");
  grade::check_variants("3", ex01_lecture(), ex01_random, [](const grade::Variant& v, const json& a) {
    const json& o = v.data["ode"];
    const double ca = grade::number(o["a"]), u = grade::number(o["u"]), x0 = grade::number(o["x0"]), t_end = grade::number(o["t_end"]);
    const int steps = o["steps"];
    const ctl::Trajectory ref = ctl::rk4([&](double, const VectorXd& x) { return VectorXd((u - ca * x.array()).matrix()); },
                                         VectorXd::Constant(1, x0), 0.0, t_end, steps);
    const VectorXd exact = (u / ca + (x0 - u / ca) * (-ca * ref.t.array()).exp()).matrix();
    if (!grade::close(v.label + ": t", grade::vector(grade::get(a, "t"), "t"), ref.t, 1e-12, 1e-12)) return false;
    if (!grade::close(v.label + ": closed form x(t)", grade::vector(grade::get(a, "closed_form"), "closed_form"), exact, 1e-10, 1e-12))
      return false;
    if (!grade::close(v.label + ": RK4 x(t)", grade::vector(grade::get(a, "rk4"), "rk4"), VectorXd(ref.x.col(0)), 1e-10, 1e-12))
      return false;
    const double err = (VectorXd(ref.x.col(0)) - exact).cwiseAbs().maxCoeff();
    return grade::close(v.label + ": max |RK4 - closed form|", grade::number(grade::get(a, "max_error")), err, 1e-3, 1e-14);
  });
}

}  // namespace
