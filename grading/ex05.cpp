// The graded tests of 演習5 (poles and the stability verdict, roots in the right half plane, the
// poles of x' = Ax): one TEST per item, named ex05.itemK_what, with its points and a hint for the
// student (GRADE). Each runs the program on the lecture's data and on seeded random variants
// (grade::check_variants: an answer typed in from the lecture fails) and compares with references
// computed here by ctl from the data it generated — never with numbers of the program under test,
// nor with numbers written into this file (the lecture's data is data).
#include <Eigen/Dense>
#include <ctl/ctl.hpp>
#include <program/program.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "exercise_inputs.hpp"
#include "grader.hpp"
#include "shared.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using grade::json;

namespace {

json ex05_lecture() { return ctl_test::lecture_input("ex05"); }

// A polynomial from factors: (s + a) with a random sign, (s² + 2ζω s + ω²) stable or not, and, when
// `axis`, possibly s or s² + w² (simple roots on the imaginary axis).
struct Ex05Poly {
  VectorXd p;
  std::string verdict;
};
Ex05Poly ex05_polynomial(std::mt19937_64& g, bool axis) {
  auto r1 = [&](double lo, double hi) { return std::round(grade::uniform(g, lo, hi) * 10.0) / 10.0; };
  VectorXd p = VectorXd::Ones(1);
  bool right = false, on_axis = false;
  const int factors = grade::uniform_int(g, 1, 3);
  for (int k = 0; k < factors; ++k) {
    VectorXd f;
    const int kind = grade::uniform_int(g, 0, axis ? 3 : 1);
    if (kind == 0) {
      const double a = r1(0.5, 3.0) * (grade::uniform(g, 0.0, 1.0) < 0.3 ? -1.0 : 1.0);
      right = right || a < 0;
      f = (VectorXd(2) << 1, a).finished();
    } else if (kind == 1) {
      const double b = r1(-2.0, 2.0), c = r1(0.5, 4.0);
      if (b == 0.0) continue;
      right = right || b < 0;
      f = (VectorXd(3) << 1, b, c).finished();
    } else if (!on_axis) {
      on_axis = true;  // one factor on the axis at most: no repeated imaginary root
      f = kind == 2 ? (VectorXd(2) << 1, 0).finished() : (VectorXd(3) << 1, 0, r1(0.5, 4.0)).finished();
    } else {
      continue;
    }
    p = ctl::conv(p, f);
  }
  if (p.size() < 2) p = (VectorXd(2) << 1, 1).finished();
  return {p, right ? "unstable" : on_axis ? "marginal" : "stable"};
}

json ex05_random(std::mt19937_64& g) {
  json dens = json::array(), chars = json::array();
  for (int k = 0; k < 6; ++k) dens.push_back(grade::to_json(ex05_polynomial(g, true).p));
  for (int k = 0; k < 3; ++k) chars.push_back(grade::to_json(ex05_polynomial(g, false).p));
  return {{"denominators", dens}, {"characteristic", chars}, {"A", grade::to_json(grade::random_matrix(g, 4, 4))}};
}

// The verdict of 1/p from its roots: the same rule as the lecture's 5-1, decided here.
std::string ex05_verdict(const VectorXd& p) {
  const VectorXcd z = ctl::roots(p);
  auto on_axis = [](std::complex<double> s) { return std::abs(s.real()) <= 1e-7 * std::max(1.0, std::abs(s)); };
  bool right = false, axis = false, repeated = false;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    if (on_axis(z(i))) {
      axis = true;
      for (Eigen::Index j = 0; j < i; ++j)
        if (on_axis(z(j)) && std::abs(z(i) - z(j)) <= 1e-5 * std::max(1.0, std::abs(z(i)))) repeated = true;
    } else if (z(i).real() > 0) {
      right = true;
    }
  }
  return right || repeated ? "unstable" : axis ? "marginal" : "stable";
}

TEST(ex05, item1_poles) {
  GRADE(3, "演習5-1: for each denominator, the poles of 1/den(s) and the verdict: stable (all Re < 0), marginal (simple "
           "poles on the imaginary axis, none with Re > 0) or unstable. Reread 5-1; ctl::roots(den) or ctl::pole.");
  grade::check_variants("1", ex05_lecture(), ex05_random, [](const grade::Variant& v, const json& a) {
    const json& systems = grade::get(a, "systems");
    if (!grade::is_list(systems, v.data["denominators"].size(), v.label + ": expected one answer per denominator")) return false;
    for (std::size_t k = 0; k < systems.size(); ++k) {
      const VectorXd den = grade::vector(v.data["denominators"][k], "den");
      const std::string what = v.label + ", 1/(" + program::format_polynomial(den) + ")";
      if (!grade::same_roots(what + ": poles", grade::complex_vector(grade::get(systems[k], "poles"), "poles"), den, 1e-8)) return false;
      const json& verdict = grade::get(systems[k], "verdict");
      const std::string want = ex05_verdict(den);
      if (!verdict.is_string() || verdict.get<std::string>() != want) {
        grade::wrong(what + ": the verdict is '" + want + "', your answer " + verdict.dump());
        return false;
      }
    }
    return true;
  });
}

TEST(ex05, item2_stability) {
  GRADE(2, "演習5-2: for each characteristic equation, its roots, the number of roots with Re > 0 and whether the system "
           "is stable. Reread 5-2, 5-3 (the Routh criterion); ctl::roots(p), ctl::routh(p).sign_changes.");
  grade::check_variants("2", ex05_lecture(), ex05_random, [](const grade::Variant& v, const json& a) {
    const json& eqs = grade::get(a, "equations");
    if (!grade::is_list(eqs, v.data["characteristic"].size(),
                        v.label + ": expected one answer per characteristic equation"))
      return false;
    for (std::size_t k = 0; k < eqs.size(); ++k) {
      const VectorXd p = grade::vector(v.data["characteristic"][k], "p");
      const VectorXcd z = ctl::roots(p);
      int rhp = 0;
      for (Eigen::Index i = 0; i < z.size(); ++i) rhp += z(i).real() > 0 ? 1 : 0;
      const std::string what = v.label + ", " + program::format_polynomial(p) + " = 0";
      if (!grade::same_roots(what + ": roots", grade::complex_vector(grade::get(eqs[k], "roots"), "roots"), p, 1e-8)) return false;
      if (!grade::close(what + ": roots with Re > 0", grade::number(grade::get(eqs[k], "right_half_plane")), rhp, 0.0, 0.0)) return false;
      const json& stable = grade::get(eqs[k], "stable");
      if (!stable.is_boolean() || stable.get<bool>() != (rhp == 0)) {
        grade::wrong(what + ": stable must be " + std::string(rhp == 0 ? "true" : "false"));
        return false;
      }
    }
    return true;
  });
}

TEST(ex05, item3_matrix_poles) {
  GRADE(2, "演習5-3: |sI - A| (descending coefficients) and its roots, the poles of x' = Ax. Reread 5-1; ctl::charpoly(A), "
           "ctl::roots or A.eigenvalues().");
  grade::check_variants("3", ex05_lecture(), ex05_random, [](const grade::Variant& v, const json& a) {
    const VectorXd p = ctl::charpoly(grade::matrix(v.data["A"], "A"));
    if (!grade::same_polynomial(v.label + ": |sI - A|", grade::vector(grade::get(a, "charpoly"), "charpoly"), p, 1e-9)) return false;
    return grade::same_roots(v.label + ": poles", grade::complex_vector(grade::get(a, "poles"), "poles"), p, 1e-7);
  });
}

}  // namespace
