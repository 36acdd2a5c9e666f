// The graded tests of 演習3 (Laplace transforms, partial fractions and inverse transforms, state
// equations of transfer functions): one TEST per item, named ex03.itemK_what, with its points and a
// hint for the student (GRADE). Each runs the program on the lecture's data and on seeded random
// variants (grade::check_variants: an answer typed in from the lecture fails) and compares with
// references computed here by ctl from the data it generated — never with numbers of the program
// under test, nor with numbers written into this file (the lecture's data is data).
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

json ex03_lecture() { return ctl_test::lecture_input("ex03"); }

// Random variants: the same kinds with other constants (a of either sign), real s above every growth
// rate; random proper F(s) of degree 1 to 3 (one biproper, one with a double pole); random G(s) of
// orders 2 and 3 (one biproper); other a, b, c.
json ex03_random(std::mt19937_64& g) {
  auto r = [&](double lo, double hi) { return grade::round_to(grade::uniform(g, lo, hi), 0.1); };
  const double a1 = r(-1.5, 3.0), a2 = r(0.5, 3.0), a3 = r(-1.0, 2.0);
  json functions = json::array({json{{"kind", "step"}, {"k", r(-3.0, 5.0)}}, json{{"kind", "ramp"}, {"k", r(0.5, 4.0)}},
                                json{{"kind", "sin"}, {"w", r(0.5, 4.0)}}, json{{"kind", "cos"}, {"w", r(0.5, 4.0)}},
                                json{{"kind", "exp"}, {"a", a1}}, json{{"kind", "t_exp"}, {"a", a2}},
                                json{{"kind", "exp_sin"}, {"a", a3}, {"w", r(0.5, 3.0)}}});
  const double growth = std::max({0.0, -a1, -a2, -a3});
  json s = json::array();
  for (int k = 0; k < 3; ++k) s.push_back(grade::round_to(growth + 0.5 + 1.5 * k + grade::uniform(g, 0.0, 1.0), 0.1));
  auto poly = [&](int degree) {
    json c = json::array({1.0});
    for (int k = 0; k < degree; ++k) c.push_back(r(0.2, 3.0));
    return c;
  };
  const double p = r(0.3, 2.0);
  json transforms = json::array({json{{"num", {r(0.5, 3.0)}}, {"den", poly(1)}}, json{{"num", {r(0.5, 3.0), r(-1.0, 1.0)}}, {"den", poly(2)}},
                                 json{{"num", {r(0.5, 2.0), r(0.5, 2.0), r(0.5, 2.0)}}, {"den", poly(2)}},
                                 json{{"num", {r(0.5, 3.0)}}, {"den", {1.0, 2.0 * p, p * p, 0.0}}},
                                 json{{"num", {r(0.5, 3.0), r(0.5, 3.0)}}, {"den", poly(3)}}});
  json systems = json::array({json{{"num", {r(0.5, 3.0)}}, {"den", poly(3)}}, json{{"num", {r(0.5, 3.0), r(0.5, 3.0)}}, {"den", poly(2)}},
                              json{{"num", {r(0.5, 2.0), r(0.5, 2.0), r(0.5, 2.0)}}, {"den", poly(2)}}});
  return {{"functions", functions},
          {"s_points", s},
          {"transforms", transforms},
          {"times", {0.0, r(0.1, 1.0), r(1.0, 2.0), r(2.0, 4.0)}},
          {"systems", systems},
          {"a", r(0.2, 4.0)},
          {"b", r(0.2, 4.0)},
          {"c", r(0.5, 3.0)}};
}

// F(s) of the table of 3-1 for a function of the list.
std::complex<double> ex03_table(const json& f, std::complex<double> s) {
  const std::string kind = f["kind"].get<std::string>();
  auto c = [&](const char* key) { return f[key].get<double>(); };
  if (kind == "step") return c("k") / s;
  if (kind == "ramp") return c("k") / (s * s);
  if (kind == "sin") return c("w") / (s * s + c("w") * c("w"));
  if (kind == "cos") return s / (s * s + c("w") * c("w"));
  if (kind == "exp") return 1.0 / (s + c("a"));
  if (kind == "t_exp") return 1.0 / ((s + c("a")) * (s + c("a")));
  return c("w") / ((s + c("a")) * (s + c("a")) + c("w") * c("w"));  // exp_sin
}

TEST(ex03, item1_laplace) {
  GRADE(3, "演習3-1: for each function of the list, its Laplace transform F(s) from the table (as num/den) and the "
           "integral of f(t)e^{-st} over t >= 0 computed numerically at each s of s_points (it must agree with F(s)). "
           "Reread 3-1 (3-5) and the table of transform pairs; ctl::tf, std::exp.");
  grade::check_variants("1", ex03_lecture(), ex03_random, [](const grade::Variant& v, const json& a) {
    const json& list = grade::get(a, "functions");
    if (!grade::is_list(list, v.data["functions"].size(), v.label + ": expected one answer per function")) return false;
    const VectorXd s = grade::vector(v.data["s_points"], "s_points");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const json& f = v.data["functions"][i];
      const std::string what = v.label + ", f = " + f.dump();
      if (!grade::same_values(what + ": F(s)", grade::tf_of(grade::get(list[i], "F"), "F"),
                              [&](std::complex<double> z) { return ex03_table(f, z); }))
        return false;
      VectorXd want(s.size());
      for (Eigen::Index k = 0; k < s.size(); ++k) want(k) = ex03_table(f, s(k)).real();
      if (!grade::close(what + ": the numerical integrals at s_points", grade::vector(grade::get(list[i], "numerical"), "numerical"), want,
                        1e-6, 1e-9))
        return false;
    }
    return true;
  });
}

TEST(ex03, item2_inverse_laplace) {
  GRADE(3, "演習3-2: for each F(s), its partial fractions (residues, poles, powers and the direct term: F = Σ r/(s - p)^k + "
           "direct) and f(t) at the times (the impulse of the direct term left out). Reread 3-2; ctl::residue, "
           "ctl::impulse_from_residues.");
  grade::check_variants("2", ex03_lecture(), ex03_random, [](const grade::Variant& v, const json& a) {
    const json& list = grade::get(a, "transforms");
    if (!grade::is_list(list, v.data["transforms"].size(), v.label + ": expected one answer per F(s)")) return false;
    const VectorXd times = grade::vector(v.data["times"], "times");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const VectorXd num = grade::vector(v.data["transforms"][i]["num"], "num"), den = grade::vector(v.data["transforms"][i]["den"], "den");
      const std::string what = v.label + ", F = (" + program::format_polynomial(num) + ")/(" + program::format_polynomial(den) + ")";
      const VectorXcd res = grade::complex_vector(grade::get(list[i], "residues"), "residues"),
                      poles = grade::complex_vector(grade::get(list[i], "poles"), "poles");
      const VectorXd powers = grade::vector(grade::get(list[i], "powers"), "powers"), direct = grade::vector(grade::get(list[i], "direct"), "direct");
      if (res.size() != poles.size() || powers.size() != poles.size()) {
        grade::wrong(what + ": residues, poles and powers must have the same length");
        return false;
      }
      // Structure before values, so that no fitted answer passes: the poles, each as often as its
      // multiplicity, are the roots of den, and the direct term has the degree deg num - deg den
      // (none when F is strictly proper).
      if (!grade::same_roots(what + ": the poles", poles, den, 1e-7)) return false;
      const Eigen::Index want_degree = std::max<Eigen::Index>(num.size() - den.size(), -1);
      Eigen::Index lead = 0;
      while (lead < direct.size() && std::abs(direct(lead)) <= 1e-12 * std::max(1.0, direct.cwiseAbs().maxCoeff())) ++lead;
      if (direct.size() - lead - 1 != want_degree) {
        grade::wrong(what + ": the direct term has degree " + std::to_string(direct.size() - lead - 1) + ", expected " +
                     std::to_string(want_degree) + " (deg num - deg den; -1: none, F is strictly proper)");
        return false;
      }
      const grade::Tf sum = [&](std::complex<double> s) {
        std::complex<double> y = direct.size() ? ctl::polyval(direct, s) : 0.0;
        for (Eigen::Index k = 0; k < res.size(); ++k) y += res(k) / std::pow(s - poles(k), powers(k));
        return y;
      };
      if (!grade::same_values(what + ": Σ r/(s - p)^k + direct", sum,
                              [&](std::complex<double> s) { return ctl::polyval(num, s) / ctl::polyval(den, s); }))
        return false;
      // f(t) = c e^{At} b of a realization of the strictly proper part
      const ctl::StateSpace sys = ctl::tf2ss(ctl::tf(num, den));
      VectorXd f(times.size());
      for (Eigen::Index k = 0; k < times.size(); ++k)
        f(k) = sys.A.rows() ? (sys.C * ctl::expm(sys.A * times(k)) * sys.B)(0, 0) : 0.0;
      if (!grade::close(what + ": f(t) at the times", grade::vector(grade::get(list[i], "f"), "f"), f, 1e-7, 1e-9)) return false;
    }
    return true;
  });
}

TEST(ex03, item3_state_equations) {
  GRADE(2, "演習3-3: for each G(s), a state equation (A, B, C, D) with deg den states whose transfer function C(sI - A)^-1 B "
           "+ D is G (any realization). Reread 3-3 (3-14)-(3-17); ctl::tf2ss.");
  grade::check_variants("3", ex03_lecture(), ex03_random, [](const grade::Variant& v, const json& a) {
    const json& list = grade::get(a, "systems");
    if (!grade::is_list(list, v.data["systems"].size(), v.label + ": expected one state equation per G(s)")) return false;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const VectorXd num = grade::vector(v.data["systems"][i]["num"], "num"), den = grade::vector(v.data["systems"][i]["den"], "den");
      const std::string what = v.label + ", G = (" + program::format_polynomial(num) + ")/(" + program::format_polynomial(den) + ")";
      if (!grade::same_realization(what, list[i], [&](std::complex<double> s) { return ctl::polyval(num, s) / ctl::polyval(den, s); },
                                   den.size() - 1))
        return false;
    }
    return true;
  });
}

TEST(ex03, item4_back_to_transfer_function) {
  GRADE(2, "演習3-4: the state equation (3-17) of c/(s^2 + as + b): A = [0 1; -b -a], B = (0, c)^T, C = (1 0), and "
           "G(s) = C(sI - A)^-1 B computed from it, which must be (3-12). Reread 3-3 (3-12)-(3-20); ctl::ss, ctl::ss2tf.");
  grade::check_variants("4", ex03_lecture(), ex03_random, [](const grade::Variant& v, const json& a) {
    const double ca = v.data["a"].get<double>(), cb = v.data["b"].get<double>(), cc = v.data["c"].get<double>();
    MatrixXd A(2, 2), B(2, 1), C(1, 2);
    A << 0, 1, -cb, -ca;
    B << 0, cc;
    C << 1, 0;
    const json& sys = grade::get(a, "state_space");
    if (!grade::close(v.label + ": A of (3-17)", grade::matrix(grade::get(sys, "A"), "A"), A, 0.0, 1e-12) ||
        !grade::close(v.label + ": B of (3-17)", grade::matrix(grade::get(sys, "B"), "B"), B, 0.0, 1e-12) ||
        !grade::close(v.label + ": C of (3-17)", grade::matrix(grade::get(sys, "C"), "C"), C, 0.0, 1e-12))
      return false;
    const VectorXd den = (VectorXd(3) << 1, ca, cb).finished();
    if (!grade::same_values(v.label + ": C(sI - A)^-1 B", grade::tf_of(grade::get(a, "G"), "G"),
                            [&](std::complex<double> s) { return cc / ctl::polyval(den, s); }))
      return false;
    return grade::same_polynomial(v.label + ": the denominator s^2 + as + b of (3-12)",
                                  grade::vector(grade::get(grade::get(a, "G"), "den"), "den"), den, 1e-10);
  });
}

}  // namespace
