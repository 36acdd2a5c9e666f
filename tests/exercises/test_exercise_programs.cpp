// The exercise programs as a student runs them: the skeletons show every item open with its
// hint, the driver's options (--item, --input, --json, --help) behave, one item's error does not
// stop the others; and the reference solutions on the lecture's data reproduce the lecture's
// numbers: for 演習1 .. 5 against closed forms computed here (演習6 .. 10: test_solutions_6_10.cpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exercise_inputs.hpp"
#include "json_values.hpp"
#include "run_program.hpp"

using ctl_test::mat;
using ctl_test::num;
using ctl_test::vec;
using Eigen::MatrixXd;
using nlohmann::json;

namespace {

class Skeleton : public ::testing::TestWithParam<std::string> {};

TEST_P(Skeleton, EveryItemOpenWithAHint) {
  const json j = ctl_test::run_json(GetParam());
  ASSERT_TRUE(j.contains("items"));
  EXPECT_EQ(j["exercise"], GetParam());
  EXPECT_EQ(j["program"], GetParam());
  ASSERT_GE(j["items"].size(), 3u);
  for (const auto& [id, item] : j["items"].items()) {
    EXPECT_EQ(item["status"], "open") << id;
    const std::string hint = item["hint"];
    EXPECT_NE(hint.find("演習"), std::string::npos) << id << ": the hint names the lecture section: " << hint;
    // the function to use: ctl's, or the standard library's where ctl has none (演習1-1, 演習2 1 ①)
    EXPECT_TRUE(hint.find("ctl::") != std::string::npos || hint.find("std::") != std::string::npos)
        << id << ": the hint names the function to use: " << hint;
  }
  const auto text = ctl_test::run_program(ctl_test::program_path(GetParam()), {});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("open: "), std::string::npos);
}

TEST_P(Skeleton, OptionsOfTheDriver) {
  const std::string path = ctl_test::program_path(GetParam());
  const auto help = ctl_test::run_program(path, {"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* part : {"--item K", "--input FILE", "Items:", "Input (--input FILE.json", "The lecture's data (", "--json"})
    EXPECT_NE(help.out.find(part), std::string::npos) << part;
  const json one = ctl_test::run_json(GetParam(), {"--item", "2"});
  ASSERT_TRUE(one.contains("items"));
  EXPECT_EQ(one["items"].size(), 1u);
  EXPECT_TRUE(one["items"].contains("2"));
  EXPECT_EQ(ctl_test::run_program(path, {"--item", "99"}).exit_code, 2);
  EXPECT_EQ(ctl_test::run_program(path, {"--input", "/nonexistent/data.json"}).exit_code, 2);
  const std::filesystem::path bad = std::filesystem::temp_directory_path() / ("ctl_" + GetParam() + "_not_json.json");
  std::ofstream(bad) << "{ not json";
  EXPECT_EQ(ctl_test::run_program(path, {"--input", bad.string()}).exit_code, 2);
  std::filesystem::remove(bad);
}

INSTANTIATE_TEST_SUITE_P(Exercises, Skeleton, ::testing::Values("ex01", "ex02", "ex03", "ex04", "ex05", "ex06", "ex07", "ex08", "ex09", "ex10"));

// An item whose data is wrong reports an error; the other items still answer.
// The reference solutions (compiled only with solutions/, which a course may delete).
#ifdef CTL_WITH_SOLUTIONS

double max_abs(const MatrixXd& M) { return M.cwiseAbs().maxCoeff(); }

// The transfer function {num, den} of a program's JSON at s.
std::complex<double> tf_at(const json& G, std::complex<double> s) {
  auto pv = [&](const std::vector<double>& p) {
    std::complex<double> v = 0.0;
    for (double c : p) v = v * s + c;
    return v;
  };
  return pv(vec(G["num"])) / pv(vec(G["den"]));
}

// Every value of `want` within tol of one of `got` (as many values in each).
bool near_set(const std::vector<std::complex<double>>& got, const std::vector<std::complex<double>>& want, double tol) {
  if (got.size() != want.size()) return false;
  for (const auto& z : want) {
    double best = INFINITY;
    for (const auto& g : got) best = std::min(best, std::abs(g - z));
    if (best > tol) return false;
  }
  return true;
}

TEST(Ex08Solution, AnErrorStaysInItsItem) {
  json data = ctl_test::lecture_input("ex08");  // --input gives every key
  data["weights"] = json::parse("[[1, -1]]");
  const std::string file = ctl_test::temp_file("ex08_bad_weights.json", data.dump());
  const json j = ctl_test::run_json("ex08_solution", {"--input", file});
  std::filesystem::remove(file);
  ASSERT_TRUE(j.contains("items"));
  for (const char* id : {"4", "5", "6"}) {
    EXPECT_EQ(j["items"][id]["status"], "error") << id;
    EXPECT_NE(j["items"][id]["message"].get<std::string>().find("weight"), std::string::npos) << id;
  }
  for (const char* id : {"1", "2", "3"}) EXPECT_EQ(j["items"][id]["status"], "answered") << id;
}

// The computed roots of p with Re > 0 (beyond rounding).
int right_half_plane(const std::vector<std::complex<double>>& z) {
  int n = 0;
  for (const auto& x : z) n += x.real() > 1e-9 * std::max(1.0, std::abs(x)) ? 1 : 0;
  return n;
}

// 演習5 on the lecture's data: every pole is a root of its denominator and the verdicts are the
// lecture's (only 1/(s + 2) and 1/(s² + s + 2) of the six are stable, 1/(s² + 2) is marginal, the
// higher orders have two poles with Re > 0; 1/(s + a), a = 2, 0, -2 and 1/(s² + as + b), stable ⇔
// a > 0 and b > 0); 演習5-2: s³ + s² + s - 1 (Routh's first column 1, 1, 2, -1: one root with
// Re > 0) and s⁵ + s⁴ + s³ + s² + s + 1 = (s + 1)(s⁴ + s² + 1) (roots -1, ±1/2 ± j√3/2); 演習5-3:
// |sI - A| against a determinant, = (s - 1)(s + 1)²(s + 2).
TEST(Ex05Solution, ClosedFormsOfTheLecturesData) {
  const json ex = ctl_test::run_json("ex05_solution")["items"];
  for (const auto& [id, item] : ex.items()) EXPECT_EQ(item["status"], "answered") << id;
  const json& sys = ex["1"]["systems"];
  ASSERT_EQ(sys.size(), 15u);
  const std::vector<std::string> verdicts{"stable",   "marginal", "stable",   "unstable", "unstable",
                                          "unstable", "stable",   "marginal", "unstable",  // 1/(s + a), a = 2, 0, -2
                                          "stable",   "stable",   "stable",   "marginal", "unstable", "unstable"};
  const std::vector<int> rhp{0, 0, 0, 2, 2, 2};
  for (std::size_t k = 0; k < sys.size(); ++k) {
    const std::vector<double> den = vec(sys[k]["den"]);
    const auto p = ctl_test::cvec(sys[k]["poles"]);
    EXPECT_EQ(p.size(), den.size() - 1) << k;
    for (const auto& z : p) EXPECT_LT(std::abs(ctl_test::polyval(den, z)), 1e-10) << k << " pole " << z;
    EXPECT_EQ(sys[k]["verdict"], verdicts[k]) << k;
    if (k < rhp.size()) {
      EXPECT_EQ(right_half_plane(p), rhp[k]) << k;
    }
  }
  const json& eqs = ex["2"]["equations"];
  ASSERT_EQ(eqs.size(), 2u);
  for (const auto& z : ctl_test::cvec(eqs[0]["roots"])) EXPECT_LT(std::abs(ctl_test::polyval({1, 1, 1, -1}, z)), 1e-12) << z;
  EXPECT_EQ(right_half_plane(ctl_test::cvec(eqs[0]["roots"])), 1);
  const double h = std::sqrt(3.0) / 2;
  EXPECT_TRUE(near_set(ctl_test::cvec(eqs[1]["roots"]), {-1.0, {0.5, h}, {0.5, -h}, {-0.5, h}, {-0.5, -h}}, 1e-10));
  const int want_rhp[] = {1, 2};
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(eqs[k]["right_half_plane"].get<int>(), want_rhp[k]) << k;
    EXPECT_FALSE(eqs[k]["stable"].get<bool>()) << k;
  }
  Eigen::Matrix4d A;
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  const std::vector<double> p = vec(ex["3"]["charpoly"]);
  ASSERT_EQ(p.size(), 5u);
  for (double s : {-3.0, 0.5, 2.0, 7.0})
    EXPECT_NEAR(ctl_test::polyval(p, s).real(), (s * Eigen::Matrix4d::Identity() - A).determinant(), 1e-9) << s;
  EXPECT_TRUE(near_set(ctl_test::cvec(ex["3"]["poles"]), {1.0, -1.0, -1.0, -2.0}, 1e-7));  // the double root splits by about 1e-8
}

// e^{At} of 演習4-1's A = [0 1; -1 -1] in closed form: the eigenvalues are -1/2 ± jω, ω = √3/2,
// and by Cayley-Hamilton e^{At} = e^{-t/2} (cos ωt·I + (sin ωt/ω)(A + I/2)).
MatrixXd ex04_exp_At(double t) {
  const double w = std::sqrt(3.0) / 2.0;
  MatrixXd A(2, 2);
  A << 0, 1, -1, -1;
  const MatrixXd I = MatrixXd::Identity(2, 2);
  return std::exp(-t / 2) * (std::cos(w * t) * I + std::sin(w * t) / w * (A + 0.5 * I));
}

// Root of f on [a, b] by bisection (f(a), f(b) of opposite signs).
double bisect(const std::function<double(double)>& f, double a, double b) {
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    if ((f(a) < 0) == (f(m) < 0))
      a = m;
    else
      b = m;
  }
  return 0.5 * (a + b);
}

// 演習4-1 on the lecture's data against the closed form of e^{At}: (4-4) at t = 0 exactly, every
// time of the data (t = 0.1 of 2) included); the errors of the Taylor series (4-3) at t = 0.1 from
// partial sums of the closed form, relative Frobenius and largest entry, with the smallest order
// n = 1 within 5 %; the identities (4-5), (4-7), (4-6).
TEST(Ex04Solution, Exercise41ClosedForms) {
  const json ex = ctl_test::run_json("ex04_solution")["items"];
  for (const auto& [id, item] : ex.items()) EXPECT_EQ(item["status"], "answered") << id;
  const json& E = ex["1"]["exponentials"];
  ASSERT_EQ(E.size(), 5u);
  EXPECT_EQ(mat(E[0]["expm"]), MatrixXd::Identity(2, 2));  // (4-4), exactly
  EXPECT_EQ(E[1]["t"].get<double>(), 0.1);                  // the time of 2)
  for (const json& e : E) EXPECT_LT(max_abs(mat(e["expm"]) - ex04_exp_At(e["t"].get<double>())), 1e-14) << e["t"];
  MatrixXd A(2, 2);
  A << 0, 1, -1, -1;
  const MatrixXd At = 0.1 * A, Et = ex04_exp_At(0.1);
  MatrixXd term = MatrixXd::Identity(2, 2), sum = term;
  const std::vector<double> err = vec(ex["2"]["errors"]), entry = vec(ex["2"]["entry_errors"]);
  ASSERT_EQ(err.size(), 7u);
  ASSERT_EQ(entry.size(), 7u);
  int order = -1;
  for (int n = 0; n <= 6; ++n) {
    if (n > 0) {
      term = term * At / n;
      sum += term;
    }
    const double e = (sum - Et).norm() / Et.norm(), e_entry = max_abs(sum - Et);
    EXPECT_NEAR(err[static_cast<std::size_t>(n)], e, 1e-12 + 1e-9 * e) << n;
    EXPECT_NEAR(entry[static_cast<std::size_t>(n)], e_entry, 1e-15 + 1e-9 * e_entry) << n;
    if (order < 0 && e <= 0.05) order = n;
  }
  EXPECT_EQ(order, 1);  // ‖I + At - e^{At}‖ ≈ 0.6 %
  EXPECT_EQ(ex["2"]["order"].get<int>(), order);
  EXPECT_EQ(ex["2"]["norm"], "frobenius");
  for (const json& id : ex["3"]["identities"]) {
    const double t = id["t"].get<double>();
    EXPECT_LT(max_abs(mat(id["inverse"]) - ex04_exp_At(-t)), 1e-13) << t;    // (4-5)
    EXPECT_LT(max_abs(mat(id["exp_minus"]) - ex04_exp_At(-t)), 1e-13) << t;
    EXPECT_LT(max_abs(mat(id["derivative"]) - A * ex04_exp_At(t)), 1e-8) << t;  // (4-7), a central difference
    EXPECT_LT(max_abs(mat(id["A_exp"]) - A * ex04_exp_At(t)), 1e-14) << t;
    EXPECT_LT(max_abs(mat(id["inverse_laplace"]) - ex04_exp_At(t)), 1e-13) << t;  // (4-6)
  }
}

// 演習4-2 and 4-3 on the lecture's data against closed forms: ÿ + ẏ + y = 1 from rest is
// y = 1 - e^{-t/2}(cos(√3 t/2) + sin(√3 t/2)/√3) by each of the three ways; the poles, kinds, step
// responses and stepinfo of 1/(s² + as + b) for (4, 1) (real), (2, 1) (double), (1, 1) (complex):
// rise and settling times of the monotone responses by bisection, the overshoot e^{-π/√3} (ζ = 1/2)
// at π/ω_d.
TEST(Ex04Solution, Exercise42And43ClosedForms) {
  const json ex = ctl_test::run_json("ex04_solution")["items"];
  const double r3 = std::sqrt(3.0), pi = std::acos(-1.0);
  for (std::complex<double> s : {std::complex<double>(0.3, 0.7), std::complex<double>(-1.7, 2.1)})
    EXPECT_LT(std::abs(tf_at(ex["4"]["G"], s) - 1.0 / (s * s + s + 1.0)), 1e-12) << s;
  const std::vector<double> t = vec(ex["4"]["t"]);
  ASSERT_EQ(t, (std::vector<double>{1, 2, 5, 10}));
  for (const char* key : {"y_ode", "y_laplace", "y_state"}) {
    const std::vector<double> y = vec(ex["4"][key]);
    ASSERT_EQ(y.size(), t.size()) << key;
    for (std::size_t k = 0; k < t.size(); ++k)
      EXPECT_NEAR(y[k], 1.0 - std::exp(-t[k] / 2) * (std::cos(r3 / 2 * t[k]) + std::sin(r3 / 2 * t[k]) / r3), 1e-10)
          << key << " at t = " << t[k];
  }
  const double p1 = -2 + r3, p2 = -2 - r3;
  const std::vector<std::function<double(double)>> y{
      [&](double s) { return 1.0 - (p2 * std::exp(p1 * s) - p1 * std::exp(p2 * s)) / (p2 - p1); },
      [](double s) { return 1.0 - (1.0 + s) * std::exp(-s); },
      [&](double s) { return 1.0 - std::exp(-s / 2) * (std::cos(r3 / 2 * s) + std::sin(r3 / 2 * s) / r3); }};
  const std::vector<std::vector<std::complex<double>>> poles{
      {p1, p2}, {-1.0, -1.0}, {std::complex<double>(-0.5, r3 / 2), std::complex<double>(-0.5, -r3 / 2)}};
  const char* kinds[] = {"real", "double", "complex"};
  const json& cases = ex["5"]["cases"];
  ASSERT_EQ(cases.size(), 3u);
  const std::vector<double> ts = vec(ex["5"]["t"]);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(cases[k]["kind"], kinds[k]) << k;
    EXPECT_TRUE(near_set(ctl_test::cvec(cases[k]["poles"]), poles[k], 1e-7)) << k;  // the double pole splits by about 1e-8
    const std::vector<double> yk = vec(cases[k]["y"]);
    ASSERT_EQ(yk.size(), ts.size());
    for (std::size_t i = 0; i < ts.size(); ++i) EXPECT_NEAR(yk[i], y[k](ts[i]), 1e-9) << k << " at t = " << ts[i];
  }
  for (std::size_t k = 0; k < 2; ++k) {  // monotone responses: rise and settling by bisection, no overshoot
    const json& info = cases[k]["step_info"];
    const double t10 = bisect([&](double s) { return y[k](s) - 0.1; }, 0.0, 50.0);
    const double t90 = bisect([&](double s) { return y[k](s) - 0.9; }, 0.0, 50.0);
    const double t98 = bisect([&](double s) { return y[k](s) - 0.98; }, 0.0, 50.0);
    EXPECT_NEAR(num(info["rise_time"]), t90 - t10, 2e-3 * (t90 - t10)) << k;
    EXPECT_NEAR(num(info["settling_time"]), t98, 2e-3 * t98) << k;
    EXPECT_NEAR(num(info["overshoot"]), 0.0, 1e-9) << k;
  }
  // ζ = 1/2: overshoot e^{-ζπ/√(1-ζ²)} = e^{-π/√3}, peak at π/ω_d with ω_d = √3/2
  const json& info = cases[2]["step_info"];
  EXPECT_NEAR(num(info["overshoot"]), 100.0 * std::exp(-pi / r3), 1e-3);
  EXPECT_NEAR(num(info["peak_time"]), pi / (r3 / 2), 1e-3);
  EXPECT_NEAR(num(info["peak"]), 1.0 + std::exp(-pi / r3), 1e-5);
}

// 演習1 on the lecture's data: 2¹⁰⁰ exactly and as a double, N[2¹⁰⁰, 2], π/2, the complex powers
// (exact: every product involves only 0 and ±1); the roots of x³ + x² + 1 (its real root by
// Cardano's formula, computed here, among them) and x⁵ + x² + 1 satisfy their polynomials; the
// RK4 solution of x' + x = 1 against x = 1 - e^{-t}.
TEST(Ex01Solution, ClosedFormsOfTheLecturesData) {
  const json ex = ctl_test::run_json("ex01_solution")["items"];
  for (const auto& [id, item] : ex.items()) EXPECT_EQ(item["status"], "answered") << id;
  using cd = std::complex<double>;
  EXPECT_EQ(ex["1"]["power_exact"].get<std::string>(), "1267650600228229401496703205376");
  EXPECT_EQ(num(ex["1"]["power"]), std::ldexp(1.0, 100));
  EXPECT_EQ(num(ex["1"]["power_rounded"]), 1.3e30);
  EXPECT_DOUBLE_EQ(num(ex["1"]["pi_over"]), std::acos(-1.0) / 2);
  const std::vector<cd> z = ctl_test::cvec(json::array({ex["1"]["i_squared"], ex["1"]["i_cubed"], ex["1"]["z_squared"]}));
  EXPECT_EQ(z, (std::vector<cd>{cd(-1, 0), cd(0, -1), cd(0, 2)}));
  const json& roots = ex["2"]["roots"];
  ASSERT_EQ(roots.size(), 2u);
  const std::vector<double> cubic{1, 1, 0, 1}, quintic{1, 0, 0, 1, 0, 1};
  const std::vector<cd> rc = ctl_test::cvec(roots[0]), rq = ctl_test::cvec(roots[1]);
  ASSERT_EQ(rc.size(), 3u);
  ASSERT_EQ(rq.size(), 5u);
  for (const cd& r : rc) EXPECT_LT(std::abs(ctl_test::polyval(cubic, r)), 1e-13) << r;
  for (const cd& r : rq) EXPECT_LT(std::abs(ctl_test::polyval(quintic, r)), 1e-13) << r;
  // x = t - 1/3 gives t³ + pt + q = 0, p = -1/3, q = 29/27, and t = ∛(-q/2 + √D) + ∛(-q/2 - √D), D = (q/2)² + (p/3)³ > 0
  const double p = -1.0 / 3.0, q = 29.0 / 27.0, D = q * q / 4 + p * p * p / 27;
  const double cardano = std::cbrt(-q / 2 + std::sqrt(D)) + std::cbrt(-q / 2 - std::sqrt(D)) - 1.0 / 3.0;
  double nearest = INFINITY;
  for (const cd& r : rc) nearest = std::min(nearest, std::abs(r - cardano));
  EXPECT_LT(nearest, 1e-13);
  const std::vector<double> t = vec(ex["3"]["t"]), x = vec(ex["3"]["closed_form"]), rk4 = vec(ex["3"]["rk4"]);
  ASSERT_EQ(x.size(), t.size());
  ASSERT_EQ(rk4.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(x[k], 1.0 - std::exp(-t[k]), 1e-15) << t[k];
    EXPECT_NEAR(rk4[k], x[k], 1e-6) << t[k];  // RK4 with h = 0.1: error of order h⁴
  }
}

// 演習2 on the lecture's data against closed forms: the pendulum's θ̈ = -(g/l) sin θ by Newton and by
// Lagrange at every state; the derivatives 2t, eᵗ, 1/t, -1/(t + 1)², cos t and m v v̇ of item 3,
// and ∂L/∂ẋ = ∂L/∂ẏ = m(ẋ + ẏ), d/dt of both m(ẍ + ÿ) along the polynomial motions of item 4.
TEST(Ex02Solution, ClosedFormsOfTheLecturesData) {
  const json data = ctl_test::lecture_input("ex02");
  const json ex = ctl_test::run_json("ex02_solution")["items"];
  for (const auto& [id, item] : ex.items()) EXPECT_EQ(item["status"], "answered") << id;
  const double l = num(data["pendulum"]["l"]), g = num(data["pendulum"]["g"]);
  const json& states = data["states"];
  ASSERT_GE(states.size(), 3u);
  for (const char* id : {"1", "2"}) {
    const std::vector<double> acc = vec(ex[id]["theta_ddot"]);
    ASSERT_EQ(acc.size(), states.size()) << id;
    for (std::size_t k = 0; k < acc.size(); ++k) EXPECT_NEAR(acc[k], -g / l * std::sin(num(states[k][0])), 1e-12) << id << " " << k;
  }
  // p(t), p'(t), p''(t) of descending coefficients
  auto poly = [](const json& c, double t, int derivative) {
    const std::vector<double> p = vec(c);
    double v = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int power = static_cast<int>(p.size() - 1 - i);
      if (power < derivative) continue;
      double f = 1.0;
      for (int d = 0; d < derivative; ++d) f *= power - d;
      v += f * p[i] * std::pow(t, power - derivative);
    }
    return v;
  };
  const double m = num(data["mass"]);
  const std::vector<double> t = vec(ex["3"]["t"]);
  ASSERT_EQ(t, vec(data["times"]));
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double s = t[k];
    EXPECT_NEAR(vec(ex["3"]["t_squared"])[k], 2 * s, 1e-12);
    EXPECT_NEAR(vec(ex["3"]["exp"])[k], std::exp(s), 1e-12);
    EXPECT_NEAR(vec(ex["3"]["log"])[k], 1 / s, 1e-12);
    EXPECT_NEAR(vec(ex["3"]["inverse"])[k], -1 / ((s + 1) * (s + 1)), 1e-12);
    EXPECT_NEAR(vec(ex["3"]["sin"])[k], std::cos(s), 1e-12);
    EXPECT_NEAR(vec(ex["3"]["kinetic"])[k], m * poly(data["v"], s, 0) * poly(data["v"], s, 1), 1e-10);
    const double qdot = poly(data["x"], s, 1) + poly(data["y"], s, 1), qddot = poly(data["x"], s, 2) + poly(data["y"], s, 2);
    for (const char* key : {"dL_dxdot", "dL_dydot"}) EXPECT_NEAR(vec(ex["4"][key])[k], m * qdot, 1e-10) << key;
    for (const char* key : {"ddt_dL_dxdot", "ddt_dL_dydot"}) EXPECT_NEAR(vec(ex["4"][key])[k], m * qddot, 1e-10) << key;
  }
}

// c(sI - A)⁻¹b + d of a program's {A, B, C, D} at s, by a dense solve.
std::complex<double> ss_at(const json& sys, std::complex<double> s) {
  const MatrixXd A = mat(sys["A"]);
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(A.rows(), A.cols()) - A.cast<std::complex<double>>();
  const Eigen::MatrixXcd x = M.partialPivLu().solve(mat(sys["B"]).cast<std::complex<double>>());
  return (mat(sys["C"]).cast<std::complex<double>>() * x)(0, 0) + mat(sys["D"])(0, 0);
}

// 演習3 on the lecture's data against closed forms: 3-1 every numerical integral equals F(s); 3-2
// f(t) of 1/s, K/(s + T), w/(s² + w²) (corrected, ERRATA) and 1/(s² + s + 1) for K = 2, T = 3,
// w = 2 is 1, 2e^{-3t}, sin 2t and e^{-t/2} sin(√3 t/2)/(√3/2) (and F = 1 the impulse δ(t)); 3-3
// each state equation realizes its G(s) with deg den states; 3-4 (3-17) for a = 3, b = 2, c = 2 and
// C(sI - A)⁻¹B = 2/(s² + 3s + 2).
TEST(Ex03Solution, ClosedFormsOfTheLecturesData) {
  const json ex = ctl_test::run_json("ex03_solution")["items"];
  for (const auto& [id, item] : ex.items()) EXPECT_EQ(item["status"], "answered") << id;
  const std::vector<double> s = vec(ex["1"]["s"]);
  for (const json& f : ex["1"]["functions"]) {
    const std::vector<double> got = vec(f["numerical"]);
    ASSERT_EQ(got.size(), s.size());
    for (std::size_t k = 0; k < s.size(); ++k) EXPECT_NEAR(got[k], tf_at(f["F"], s[k]).real(), 1e-9) << f.dump();
  }
  const json& inv = ex["2"]["transforms"];
  ASSERT_EQ(inv.size(), 5u);
  EXPECT_EQ(vec(inv[0]["direct"]), std::vector<double>{1.0});  // F = 1: the impulse δ(t)
  EXPECT_TRUE(inv[0]["residues"].empty());
  const double w = std::sqrt(3.0) / 2.0;
  const std::vector<std::function<double(double)>> f{[](double) { return 1.0; }, [](double t) { return 2.0 * std::exp(-3.0 * t); },
                                                     [](double t) { return std::sin(2.0 * t); },
                                                     [w](double t) { return std::exp(-t / 2) * std::sin(w * t) / w; }};
  const std::vector<double> t{0.0, 0.5, 1.0, 2.0};
  for (std::size_t k = 0; k < f.size(); ++k) {
    const std::vector<double> got = vec(inv[k + 1]["f"]);
    ASSERT_EQ(got.size(), t.size()) << k;
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(got[i], f[k](t[i]), 1e-12) << k << " at t = " << t[i];
  }
  const std::vector<std::pair<std::vector<double>, std::vector<double>>> G{{{1}, {1, 1, 1, 2}}, {{1, 1}, {1, 1, 1}}};
  ASSERT_EQ(ex["3"]["systems"].size(), G.size());
  for (std::size_t k = 0; k < G.size(); ++k) {
    const json& sys = ex["3"]["systems"][k];
    EXPECT_EQ(static_cast<std::size_t>(mat(sys["A"]).rows()), G[k].second.size() - 1) << k;
    for (std::complex<double> z : {std::complex<double>(0.3, 0.9), std::complex<double>(-1.4, 2.2)}) {
      const std::complex<double> want = ctl_test::polyval(G[k].first, z) / ctl_test::polyval(G[k].second, z);
      EXPECT_LT(std::abs(ss_at(sys, z) - want), 1e-12) << k << " at " << z;
    }
  }
  const json& back = ex["4"];
  EXPECT_EQ(mat(back["state_space"]["A"]), (MatrixXd(2, 2) << 0, 1, -2, -3).finished());  // [0 1; -b -a]
  EXPECT_EQ(mat(back["state_space"]["B"]), (MatrixXd(2, 1) << 0, 2).finished());         // (0, c)
  EXPECT_EQ(mat(back["state_space"]["C"]), (MatrixXd(1, 2) << 1, 0).finished());
  for (std::complex<double> z : {std::complex<double>(0.3, 0.9), std::complex<double>(-1.4, 2.2)})
    EXPECT_LT(std::abs(tf_at(back["G"], z) - 2.0 / (z * z + 3.0 * z + 2.0)), 1e-12) << z;
}

#endif  // CTL_WITH_SOLUTIONS

}  // namespace
