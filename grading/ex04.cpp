// The graded tests of 演習4 (the matrix exponential, its series and identities, a step response three
// ways, second-order systems): one TEST per item, named ex04.itemK_what, with its points and a hint
// for the student (GRADE). Each runs the program on the lecture's data and on seeded random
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

json ex04_lecture() { return ctl_test::lecture_input("ex04"); }

// Random variants: a 2 x 2 or 3 x 3 A with well separated eigenvalues, other times, series time and
// tolerance; a stable a2 y'' + a1 y' + a0 y = u; the three kinds of 1/(s² + as + b) in a random
// order (the double pole with a = 2k, b = k², k a multiple of 1/2, so that a² = 4b exactly).
json ex04_random(std::mt19937_64& g) {
  const Eigen::Index n = grade::uniform_int(g, 2, 3);
  MatrixXd A;
  for (;;) {
    A = grade::random_matrix(g, n, n);
    const VectorXcd e = ctl::roots(ctl::charpoly(A));
    double gap = INFINITY;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < i; ++j) gap = std::min(gap, std::abs(e(i) - e(j)));
    if (gap > 0.2 && e.real().maxCoeff() < 1.0) break;
  }
  auto r = [&](double lo, double hi, double step) { return grade::round_to(grade::uniform(g, lo, hi), step); };
  const double b_real = r(0.3, 2.0, 0.1), b_complex = r(0.5, 3.0, 0.1), k = 0.5 * grade::uniform_int(g, 1, 5);
  json cases = json::array({json::array({grade::round_to(2.0 * std::sqrt(b_real) * grade::uniform(g, 1.3, 2.0), 0.1), b_real}),
                            json::array({2.0 * k, k * k}),
                            json::array({grade::round_to(2.0 * std::sqrt(b_complex) * grade::uniform(g, 0.1, 0.7), 0.1), b_complex})});
  std::shuffle(cases.begin(), cases.end(), g);
  const double tolerances[] = {0.05, 0.01, 1e-3, 1e-4};
  return {{"A", grade::to_json(A)},
          {"times", {0.0, r(0.1, 0.9, 0.01), r(1.0, 2.0, 0.01), r(2.0, 3.0, 0.01)}},
          {"taylor_t", r(0.05, 0.5, 0.01)},
          {"taylor_tolerance", tolerances[grade::uniform_int(g, 0, 3)]},
          {"taylor_max_order", 8},
          {"ode", {r(0.5, 2.0, 0.1), r(0.3, 3.0, 0.1), r(0.3, 3.0, 0.1)}},
          {"u", r(0.5, 3.0, 0.1)},
          {"sample_times", {r(0.3, 2.0, 0.01), r(2.0, 4.0, 0.01), r(4.0, 8.0, 0.01), r(8.0, 14.0, 0.01)}},
          {"cases", cases}};
}

// The step response y(t) = u·c x(t) of a2 y'' + a1 y' + a0 y = u at the times, by the exact exponential of the
// companion form (x = (y, ẏ)).
VectorXd ex04_step(const VectorXd& ode, double u, const VectorXd& times) {
  MatrixXd A(2, 2), b(2, 1);
  A << 0, 1, -ode(2) / ode(0), -ode(1) / ode(0);
  b << 0, u / ode(0);
  VectorXd y(times.size());
  for (Eigen::Index k = 0; k < times.size(); ++k) y(k) = grade::step_state(A, b, times(k))(0);
  return y;
}

TEST(ex04, item1_exponential) {
  GRADE(1, "演習4-1 1): e^{At} at each of the times (the identity at t = 0, (4-4)). Reread 4-1 (4-3); ctl::expm(A * t).");
  grade::check_variants("1", ex04_lecture(), ex04_random, [](const grade::Variant& v, const json& a) {
    const MatrixXd A = grade::matrix(v.data["A"], "A");
    const json& list = grade::get(a, "exponentials");
    if (!grade::is_list(list, v.data["times"].size(), v.label + ": expected one e^{At} per time")) return false;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const double t = v.data["times"][k].get<double>();
      if (!grade::close(v.label + ": e^{At} at t = " + std::to_string(t), grade::matrix(grade::get(list[k], "expm"), "expm"),
                        ctl::expm(A * t), 1e-9, 1e-12))
        return false;
    }
    return true;
  });
}

TEST(ex04, item2_taylor_series) {
  GRADE(2, "演習4-1 2): the relative error ‖T_n - e^{At}‖_F/‖e^{At}‖_F (Frobenius norm) of the series (4-3) cut after "
           "(At)^n/n! and its largest absolute entry error, for n = 0 .. taylor_max_order, and the smallest n with error <= "
           "taylor_tolerance. Reread 4-1 (4-3); ctl::expm_taylor(A * t, n) and ctl::expm.");
  grade::check_variants("2", ex04_lecture(), ex04_random, [](const grade::Variant& v, const json& a) {
    const MatrixXd At = grade::matrix(v.data["A"], "A") * v.data["taylor_t"].get<double>();
    const int max_order = v.data["taylor_max_order"].get<int>();
    const double tol = v.data["taylor_tolerance"].get<double>();
    const MatrixXd E = ctl::expm(At);
    // the partial sums, term by term
    MatrixXd term = MatrixXd::Identity(At.rows(), At.cols()), sum = term;
    VectorXd errors(max_order + 1), entry_errors(max_order + 1);
    int order = -1;
    for (int n = 0; n <= max_order; ++n) {
      if (n > 0) {
        term = term * At / n;
        sum += term;
      }
      errors(n) = (sum - E).norm() / E.norm();
      entry_errors(n) = (sum - E).cwiseAbs().maxCoeff();
      if (order < 0 && errors(n) <= tol) order = n;
    }
    if (!grade::close(v.label + ": the relative errors for n = 0 .. " + std::to_string(max_order),
                      grade::vector(grade::get(a, "errors"), "errors"), errors, 1e-6, 1e-13))
      return false;
    if (!grade::close(v.label + ": the largest entry errors for n = 0 .. " + std::to_string(max_order),
                      grade::vector(grade::get(a, "entry_errors"), "entry_errors"), entry_errors, 1e-6, 1e-13))
      return false;
    return grade::close(v.label + ": the smallest n with error <= " + std::to_string(tol), grade::number(grade::get(a, "order")), order,
                        0.0, 0.0);
  });
}

TEST(ex04, item3_identities) {
  GRADE(3, "演習4-1 3)-5): at each time (e^{At})^-1 and e^{-At} (4-5), d/dt e^{At} (a difference quotient) and Ae^{At} "
           "(4-7), and the inverse Laplace transform of (sI - A)^-1 entry by entry (4-6). Reread 4-1; ctl::expm, "
           "ctl::ss2tf, ctl::residue, ctl::impulse_from_residues.");
  grade::check_variants("3", ex04_lecture(), ex04_random, [](const grade::Variant& v, const json& a) {
    const MatrixXd A = grade::matrix(v.data["A"], "A");
    const json& list = grade::get(a, "identities");
    if (!grade::is_list(list, v.data["times"].size(), v.label + ": expected one answer per time")) return false;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const double t = v.data["times"][k].get<double>();
      const std::string at = v.label + ", t = " + std::to_string(t);
      const MatrixXd E = ctl::expm(A * t), Einv = ctl::expm(-A * t);
      auto m = [&](const char* key) { return grade::matrix(grade::get(list[k], key), key); };
      if (!grade::close(at + ": 3) (e^{At})^-1", m("inverse"), Einv, 1e-8, 1e-12)) return false;
      if (!grade::close(at + ": 3) e^{-At}", m("exp_minus"), Einv, 1e-9, 1e-12)) return false;
      if (!grade::close(at + ": 4) d/dt e^{At}", m("derivative"), A * E, 1e-5, 1e-8)) return false;
      if (!grade::close(at + ": 4) A e^{At}", m("A_exp"), A * E, 1e-9, 1e-12)) return false;
      if (!grade::close(at + ": 5) the inverse Laplace transform of (sI - A)^-1", m("inverse_laplace"), E, 1e-7, 1e-10)) return false;
    }
    return true;
  });
}

TEST(ex04, item4_three_ways) {
  GRADE(3, "演習4-2: the step response of a2 y'' + a1 y' + a0 y = u from rest three ways: i) the ODE's solution, ii) G(s) "
           "and the inverse Laplace transform of G(s)u/s, iii) a state equation (any realization of G) and its solution. "
           "Reread 3-2, 4-1, 4-2; ctl::roots, ctl::tf, ctl::residue, ctl::impulse_from_residues, ctl::tf2ss, ctl::lsim.");
  grade::check_variants("4", ex04_lecture(), ex04_random, [](const grade::Variant& v, const json& a) {
    const VectorXd ode = grade::vector(v.data["ode"], "ode"), times = grade::vector(v.data["sample_times"], "sample_times");
    const grade::Tf G = [&](std::complex<double> s) { return 1.0 / ctl::polyval(ode, s); };
    if (!grade::same_values(v.label + ": ii) G(s)", grade::tf_of(grade::get(a, "G"), "G"), G)) return false;
    if (!grade::same_realization(v.label + ": iii) the state equation", grade::get(a, "state_space"), G, 2)) return false;
    const VectorXd y = ex04_step(ode, v.data["u"].get<double>(), times);
    for (const char* key : {"y_ode", "y_laplace", "y_state"})
      if (!grade::close(v.label + ": " + key + " at the sample times", grade::vector(grade::get(a, key), key), y, 1e-6, 1e-9)) return false;
    return true;
  });
}

TEST(ex04, item5_second_order) {
  GRADE(2, "演習4-3, 4-4: for each [a, b], the poles of 1/(s^2 + as + b), their kind (real: a^2 > 4b, double: a^2 = 4b, "
           "complex: a^2 < 4b), the unit-step response at the sample times and its stepinfo (rise, settling, overshoot, "
           "and the peak and peak time of a response that overshoots). Reread 4-3; ctl::roots, ctl::step, ctl::stepinfo.");
  grade::check_variants("5", ex04_lecture(), ex04_random, [](const grade::Variant& v, const json& a) {
    const json& cases = grade::get(a, "cases");
    if (!grade::is_list(cases, v.data["cases"].size(), v.label + ": expected one answer per case")) return false;
    const VectorXd times = grade::vector(v.data["sample_times"], "sample_times");
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const double ca = v.data["cases"][k][0].get<double>(), cb = v.data["cases"][k][1].get<double>();
      const VectorXd den = (VectorXd(3) << 1, ca, cb).finished();
      const std::string what = v.label + ", 1/(" + program::format_polynomial(den) + ")";
      if (!grade::same_roots(what + ": poles", grade::complex_vector(grade::get(cases[k], "poles"), "poles"), den, 1e-8)) return false;
      const double disc = ca * ca - 4.0 * cb;
      const std::string kind = disc == 0.0 ? "double" : disc > 0.0 ? "real" : "complex";
      const json& got = grade::get(cases[k], "kind");
      if (!got.is_string() || got.get<std::string>() != kind) {
        grade::wrong(what + ": the kind is '" + kind + "' (a^2 - 4b = " + std::to_string(disc) + "), your answer " + got.dump());
        return false;
      }
      if (!grade::close(what + ": y at the sample times", grade::vector(grade::get(cases[k], "y"), "y"), ex04_step(den, 1.0, times),
                        1e-6, 1e-9))
        return false;
      // the peak of a response that does not overshoot is its last simulated value: graded only with overshoot
      const ctl::StepInfo want = ctl::stepinfo(ctl::tf(VectorXd::Ones(1), den));
      std::vector<std::pair<const char*, double>> graded{
          {"rise_time", want.rise_time}, {"settling_time", want.settling_time}, {"overshoot", want.overshoot}};
      if (want.overshoot > 1e-6) graded.insert(graded.end(), {{"peak", want.peak}, {"peak_time", want.peak_time}});
      const json& info = grade::get(cases[k], "step_info");
      for (const auto& [key, x] : graded)
        if (!grade::close(what + ": stepinfo " + key, grade::number(grade::get(info, key)), x, 1e-3, 1e-6)) return false;
    }
    return true;
  });
}

}  // namespace
