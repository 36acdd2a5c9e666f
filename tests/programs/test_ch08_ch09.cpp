// The chapter programs 8 (regulator) and 9 (observer) run with --json, and their output holds the
// lecture's numbers (the answers of 演習8, 9: tests/exercises/test_solutions_6_10.cpp). Every expected value is computed here on its own
// route: closed forms from the lecture, characteristic polynomials by the Faddeev-LeVerrier
// recursion, matrix exponentials by Eigen's MatrixFunctions module, Riccati residuals of the JSON
// matrices — never the program's route through the ctl library.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "answer_checks.hpp"
#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using nlohmann::json;
using cd = std::complex<double>;
using ctl_test::ackermann;
using ctl_test::charpoly;
using ctl_test::conv;
using ctl_test::cvec;
using ctl_test::expect_poly;
using ctl_test::expect_same_set;
using ctl_test::mat;
using ctl_test::num;
using ctl_test::polyval;
using ctl_test::quadratic_integral;
using ctl_test::repeated_root;
using ctl_test::trajectory;
using ctl_test::vec;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// --- reading the JSON ------------------------------------------------------------------------------

// --- independent computations ---------------------------------------------------------------------

double max_abs(const MatrixXd& M) { return M.cwiseAbs().maxCoeff(); }

// The example (8-6) measured by y = x₁, the runs' initial state and the observer pole of chapter 9.
MatrixXd example_8_6_A() { return (MatrixXd(2, 2) << 0, 1, 1, 2).finished(); }
const Eigen::Vector2d kB(0, 1);
const Eigen::RowVector2d kC(1, 0);
const Eigen::Vector2d kX0(1, 1);
constexpr double kObserverPole = -4.0;

// --- chapter 8 ------------------------------------------------------------------------------------

class Chapter8 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { j_ = new json(ctl_test::run_json("ch08_regulator")); }
  static void TearDownTestSuite() {
    delete j_;
    j_ = nullptr;
  }
  static const json& j() { return *j_; }
  static json* j_;
};
json* Chapter8::j_ = nullptr;

TEST_F(Chapter8, PolePlacementExample) {
  const MatrixXd A = mat(j()["eq8_6_A"]);
  EXPECT_EQ(A, (MatrixXd(2, 2) << 0, 1, 1, 2).finished());
  // |sI - A| = s(s - 2) - 1 = s² - 2s - 1, roots 1 ± √2
  expect_poly(vec(j()["eq8_9_charpoly_open"]), {1, -2, -1}, 1e-14, "(8-9) with k = 0");
  expect_same_set(cvec(j()["eq8_6_poles"]), {1.0 + std::sqrt(2.0), 1.0 - std::sqrt(2.0)}, 1e-14);
  // (8-9) = (8-10): s² - (2 + k₂)s - (1 + k₁) = s² + α₁s + α₀ with (s + 1)² = s² + 2s + 1
  const std::vector<double> alpha = repeated_root(-1.0, 2);
  expect_poly(vec(j()["eq8_10_desired"]), alpha, 0.0, "(8-10)");
  const double k2 = -(alpha[1] + 2.0), k1 = -(alpha[2] + 1.0);
  EXPECT_EQ(k1, -2.0);
  EXPECT_EQ(k2, -4.0);
  const MatrixXd K_lecture = mat(j()["eq8_11_K_lecture"]);
  EXPECT_NEAR(K_lecture(0), k1, 1e-14);  // (8-11): u = (-2 -4)x
  EXPECT_NEAR(K_lecture(1), k2, 1e-14);
  EXPECT_LT(max_abs(mat(j()["eq8_8_closed_loop"]) - (MatrixXd(2, 2) << 0, 1, 1 + k1, 2 + k2).finished()), 1e-14);
  // MATLAB's sign: u = -Kx, K = (2 4), from acker and place alike
  for (const char* key : {"eq8_11_K_acker", "eq8_11_K_place"}) {
    const MatrixXd K = mat(j()[key]);
    EXPECT_NEAR(K(0), -k1, 1e-12) << key;
    EXPECT_NEAR(K(1), -k2, 1e-12) << key;
    const MatrixXd F = A - Eigen::Vector2d(0, 1) * K;
    expect_poly(charpoly(F), alpha, 1e-12, std::string("eig(A - bK) of ") + key);
  }
  expect_poly(vec(j()["eq8_11_closed_loop_charpoly"]), alpha, 1e-12, "printed |sI - (A - bK)|");
  expect_same_set(cvec(j()["eq8_11_closed_loop_poles"]), {-1.0, -1.0}, 1e-10);
  EXPECT_LT(num(j()["eq8_11_place_charpoly_error"]), 1e-12);
}

TEST_F(Chapter8, LargerGainFasterButLargerInput) {
  const std::vector<double> k = vec(j()["eq8_15_k"]);
  ASSERT_EQ(k, (std::vector<double>{2, 3, 5, 10}));
  const std::vector<double> pole = vec(j()["eq8_15_pole"]), settle = vec(j()["eq8_15_settling_time"]),
                            peak = vec(j()["eq8_15_peak_u"]), cost = vec(j()["eq8_15_cost"]);
  for (std::size_t i = 0; i < k.size(); ++i) {
    EXPECT_EQ(pole[i], 1.0 - k[i]);                                            // (8-14)
    EXPECT_NEAR(settle[i], std::log(50.0) / (k[i] - 1.0), 1e-6);               // e^{(1-k)t} = 0.02
    EXPECT_NEAR(peak[i], k[i], 1e-12);                                         // |u(0)| = k|x(0)|
    EXPECT_NEAR(cost[i], (1.0 + k[i] * k[i]) / (2.0 * (k[i] - 1.0)), 1e-9);   // ∫(1 + k²)e^{2(1-k)t}dt
    if (i > 0) {
      EXPECT_LT(settle[i], settle[i - 1]);
      EXPECT_GT(peak[i], peak[i - 1]);
    }
  }
}

TEST_F(Chapter8, ScalarLqrClosedFormAndCost) {
  const std::vector<double> q = vec(j()["eq8_18_q"]), r = vec(j()["eq8_18_r"]), P = vec(j()["eq8_18_P"]),
                            Pf = vec(j()["eq8_18_P_closed_form"]), k = vec(j()["eq8_17_k"]), pole = vec(j()["eq8_17_pole"]),
                            res = vec(j()["eq8_18_residual"]), Jf = vec(j()["eq8_19_J_formula"]),
                            Js = vec(j()["eq8_19_J_simulated"]);
  ASSERT_EQ(q.size(), 3u);
  for (std::size_t i = 0; i < q.size(); ++i) {
    // (8-18) for a = b = 1: 2P - P²/r + q = 0, the positive root
    const double want = r[i] + std::sqrt(r[i] * r[i] + q[i] * r[i]);
    EXPECT_NEAR(P[i], want, 1e-13 * want);
    EXPECT_NEAR(Pf[i], want, 1e-13 * want);
    EXPECT_NEAR(2.0 * P[i] - P[i] * P[i] / r[i] + q[i], 0.0, 1e-12 * want * want / r[i]);
    EXPECT_NEAR(k[i], want / r[i], 1e-13 * k[i]);              // (8-17)
    EXPECT_NEAR(k[i], 1.0 + std::sqrt(1.0 + q[i] / r[i]), 1e-13 * k[i]);
    EXPECT_NEAR(pole[i], 1.0 - k[i], 1e-13 * k[i]);
    EXPECT_LT(res[i], 1e-14);
    EXPECT_NEAR(Jf[i], want, 1e-13 * want);                    // (8-19) with x(0) = 1
    EXPECT_NEAR(Js[i], want, 1e-8 * want);                     // the integrated cost
  }
  EXPECT_LT(num(j()["eq8_19_relative_difference"]), 1e-8);
  // q = r = 1: the optimal k = 1 + √2 beats every gain of the table (8-15)
  EXPECT_EQ(q[0], 1.0);
  EXPECT_EQ(r[0], 1.0);
  for (double c : vec(j()["eq8_15_cost"])) EXPECT_LT(Jf[0], c);
}

// P(0) of the Riccati differential equation -P' = A'P + PA - Pbb'P/r + Q, P(T) = 0, by classical
// RK4 in τ = T - t with 1000 steps per unit time: the finite-horizon optimum is x0'P(0)x0.
MatrixXd finite_horizon_P0(const MatrixXd& A, const VectorXd& b, const MatrixXd& Q, double r, double T) {
  auto rhs = [&](const MatrixXd& P) {
    return MatrixXd(A.transpose() * P + P * A - P * b * b.transpose() * P / r + Q);
  };
  const int steps = static_cast<int>(std::lround(1000 * T));
  const double h = T / steps;
  MatrixXd P = MatrixXd::Zero(A.rows(), A.cols());
  for (int k = 0; k < steps; ++k) {
    const MatrixXd k1 = rhs(P), k2 = rhs(P + h / 2 * k1), k3 = rhs(P + h / 2 * k2), k4 = rhs(P + h * k3);
    P += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return P;
}

// The example (8-12) with q = r = 1, x(0) = 1: S = k = 1 + √2; with a = 1 + √2, b = 1 - √2 the roots of
// P² - 2P - 1, the Riccati equation P' = 2P - P² + 1 in τ = T - t from P = 0 gives
// P = (a - gb)/(1 - g), g = (a/b)e^{-(a - b)τ}; RK4 below checks that closed form.
TEST_F(Chapter8, FiniteHorizonLqAsNlpApproachesTheLqr) {
  ASSERT_TRUE(j().contains("lq_nlp_solved"));
  EXPECT_TRUE(j()["lq_nlp_solved"].get<bool>());
  const std::vector<double> T = vec(j()["lq_nlp_T"]), J = vec(j()["lq_nlp_cost"]), gap = vec(j()["lq_nlp_gap"]),
                            u0 = vec(j()["lq_nlp_u0"]), iterations = vec(j()["lq_nlp_iterations"]);
  ASSERT_GE(T.size(), 3u);
  ASSERT_EQ(J.size(), T.size());
  ASSERT_EQ(gap.size(), T.size());
  ASSERT_EQ(u0.size(), T.size());
  ASSERT_EQ(iterations.size(), T.size());
  const double a = 1.0 + std::sqrt(2.0), b = 1.0 - std::sqrt(2.0);
  EXPECT_NEAR(num(j()["lq_nlp_J_lqr"]), a, 1e-13);
  EXPECT_NEAR(num(j()["lq_nlp_minus_Kx0"]), -a, 1e-13);
  const MatrixXd one = MatrixXd::Ones(1, 1);
  for (std::size_t i = 0; i < T.size(); ++i) {
    const double g = a / b * std::exp(-(a - b) * T[i]), J_T = (a - g * b) / (1.0 - g);
    EXPECT_NEAR(finite_horizon_P0(one, VectorXd::Ones(1), one, 1.0, T[i])(0, 0), J_T, 1e-10 * J_T) << "T = " << T[i];
    // The NLP's optimum is the finite-horizon optimum to the collocation's O(h⁴) accuracy.
    EXPECT_NEAR(J[i], J_T, 1e-6 * J_T) << "T = " << T[i];
    EXPECT_NEAR(u0[i], -J_T, 1e-3) << "T = " << T[i];  // u(0) = -P(0)x0/r; the end node's control: O(h²), h = 0.025
    EXPECT_NEAR(gap[i], (a - J[i]) / a, 1e-12) << "T = " << T[i];
    EXPECT_LE(iterations[i], 30) << "T = " << T[i];  // a convex QP with the exact Hessian
    if (i > 0) {
      EXPECT_GT(T[i], T[i - 1]);
      EXPECT_LT(gap[i], gap[i - 1]) << "the gap shrinks as the horizon grows";
    }
  }
  EXPECT_GT(gap.front(), 0.1);   // T = 0.5 is far short of the infinite horizon
  EXPECT_LT(gap.back(), 1e-4);   // T = 5: the LQR's cost
  EXPECT_GT(gap.back(), -1e-6);  // and not below it (J_T <= x0'Sx0 up to the discretization)
  EXPECT_NEAR(u0.back(), -a, 1e-3);
}

// --- chapter 9 ------------------------------------------------------------------------------------

class Chapter9 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { j_ = new json(ctl_test::run_json("ch09_observer")); }
  static void TearDownTestSuite() {
    delete j_;
    j_ = nullptr;
  }
  static const json& j() { return *j_; }
  static json* j_;
};
json* Chapter9::j_ = nullptr;

// 9-1 on (8-6) with c = (1 0): |sI - (A - Lc)| = s² + (l₁ - 2)s + l₂ - 2l₁ - 1 = (s + 4)² for L = (10, 37).
TEST_F(Chapter9, FullOrderObserverAndErrorConvergence) {
  const MatrixXd A = example_8_6_A();
  EXPECT_TRUE(j()["eq9_1_observable"].get<bool>());
  const VectorXd e0 = kX0;  // x(0) - x̂(0) with x̂(0) = 0
  const std::vector<double> t{1, 2, 5, 10};
  // (9-2) without correction: e' = Ae
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double want = ((A * t[i]).exp() * e0).norm();
    EXPECT_NEAR(vec(j()["eq9_2_error_norm"])[i], want, 1e-9 * want);
  }
  const MatrixXd L = mat(j()["eq9_4_L"]);
  ASSERT_EQ(L.rows(), 2);
  ASSERT_EQ(L.cols(), 1);
  EXPECT_LT(max_abs(L - Eigen::Vector2d(10, 37)), 1e-10);
  const std::vector<double> want = repeated_root(kObserverPole, 2);
  expect_poly(charpoly(A - L * kC), want, 1e-12, "eig(A - Lc)");
  expect_poly(charpoly(A - mat(j()["eq9_4_L_acker"]) * kC), want, 1e-10, "acker");
  expect_poly(vec(j()["eq9_5_charpoly"]), want, 1e-12, "printed");
  // (9-4), (9-5) in the lecture's sign: eig(A + L_lecture c) = the same poles
  const MatrixXd Ll = mat(j()["eq9_4_L_lecture"]);
  EXPECT_LT(max_abs(Ll + L), 1e-12);
  expect_poly(charpoly(A + Ll * kC), want, 1e-12, "lecture's A + Lc");
  // ‖e(t)‖ = ‖e^{(A - Lc)t}e(0)‖
  const MatrixXd F = A - L * kC;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double e = ((F * t[i]).exp() * e0).norm();
    EXPECT_NEAR(vec(j()["eq9_5_error_norm"])[i], e, 1e-7 * e + 1e-13) << "t = " << t[i];
  }
  EXPECT_LT(num(j()["eq9_5_error_law_gap"]), 1e-9);
  const double ts = num(j()["eq9_5_settling_time"]);
  EXPECT_NEAR(((F * ts).exp() * e0).norm(), 0.02 * e0.norm(), 1e-4);
}

TEST_F(Chapter9, MinimalOrderObserver) {
  const MatrixXd A = example_8_6_A();
  const MatrixXd T = mat(j()["eq9_8_T"]), V = mat(j()["eq9_6_V"]), L = mat(j()["eq9_8_L"]);
  ASSERT_EQ(T.rows(), 1);
  ASSERT_EQ(V.rows(), 1);
  ASSERT_EQ(V.cols(), 2);
  EXPECT_NEAR(T(0, 0), kObserverPole, 1e-12);
  EXPECT_LT(max_abs(V * (A - L * kC) - T * V), 1e-10);  // (9-8)
  EXPECT_LT(num(j()["eq9_8_residual"]), 1e-10);
  EXPECT_LT(max_abs(mat(j()["eq9_10_VL"]) - V * L), 1e-12);
  EXPECT_LT(max_abs(mat(j()["eq9_10_VB"]) - V * kB), 1e-12);
  expect_poly(vec(j()["eq9_13_charpoly_T"]), repeated_root(kObserverPole, 1), 1e-12, "printed |sI - T|");
  // (9-6), (9-9): [C; V] invertible with inverse (Ψ Θ)
  MatrixXd CV(2, 2), inv(2, 2);
  CV << kC, V;
  inv << mat(j()["eq9_9_Psi"]), mat(j()["eq9_9_Theta"]);
  EXPECT_EQ(j()["eq9_6_rank"].get<int>(), 2);
  EXPECT_LT(max_abs(CV * inv - MatrixXd::Identity(2, 2)), 1e-10);
  // From x(0) = (1, 1), ẑ(0) = 0: x - x̂ = Θ(z - ẑ) = Θe^{Tt}Vx(0) (9-13)
  const VectorXd x0 = kX0;
  const MatrixXd Theta = mat(j()["eq9_9_Theta"]);
  EXPECT_NEAR(num(j()["eq9_9_initial_error"]), (Theta * V * x0).norm(), 1e-9 * (Theta * V * x0).norm());
  const std::vector<double> t{1, 2, 5, 10};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double want = (Theta * (T * t[i]).exp() * V * x0).norm();
    EXPECT_NEAR(vec(j()["eq9_13_error_norm"])[i], want, 1e-7 * want + 1e-13);
  }
  EXPECT_LT(num(j()["eq9_13_error_law_gap"]), 1e-9);
}

TEST_F(Chapter9, SeparationPrinciple) {
  const MatrixXd A = example_8_6_A();
  const MatrixXd K = mat(j()["eq9_15_K"]), L = mat(j()["eq9_15_L"]), M = mat(j()["eq9_15_A"]);
  ASSERT_EQ(M.rows(), 4);
  // K is the gain (2 4) of (8-11) (poles -1), L the observer of 9-1 (poles -4)
  EXPECT_LT(max_abs(K - ackermann(A, kB, {-1, -1})), 1e-12);
  EXPECT_LT(max_abs(K - Eigen::RowVector2d(2, 4)), 1e-12);
  expect_poly(charpoly(A - L * kC), repeated_root(kObserverPole, 2), 1e-10, "A - Lc");
  // (9-15) in the lecture's signs (K_l = -K, L_l = -L): [A, BK_l; -L_lC, A + BK_l + L_lC]
  MatrixXd lecture(4, 4);
  lecture << A, kB * (-K), L * kC, A + kB * (-K) + (-L) * kC;
  EXPECT_LT(max_abs(M - lecture), 1e-12);
  EXPECT_LT(num(j()["eq9_15_difference"]), 1e-12);
  // (9-16): |sI - (9-15)| = |sI - (A + BK)||sI - (A + LC)| = (s + 1)²(s + 4)²
  const std::vector<double> want = conv(repeated_root(-1.0, 2), repeated_root(kObserverPole, 2));
  expect_poly(charpoly(M), want, 1e-10, "|sI - (9-15)|");
  expect_poly(vec(j()["eq9_16_charpoly"]), want, 1e-10, "printed |sI - (9-15)|");
  expect_poly(vec(j()["eq9_16_charpoly_product"]), want, 1e-12, "printed product");
  EXPECT_LT(num(j()["eq9_16_difference"]), 1e-10);
  // the responses from x(0) = (1, 1), x̂(0) = 0 on the program's grid (0 .. 10 s, dt = 0.005)
  double sf = 0.0, ob = 0.0;
  for (const VectorXd& x : trajectory(A - kB * K, kX0, 10.0, 0.005)) sf = std::max(sf, std::abs(x(0)));
  VectorXd z0 = VectorXd::Zero(4);
  z0.head(2) = kX0;
  for (const VectorXd& z : trajectory(M, z0, 10.0, 0.005)) ob = std::max(ob, std::abs(z(0)));
  EXPECT_NEAR(num(j()["eq9_15_peak_y_state_feedback"]), sf, 1e-9 * sf);
  EXPECT_NEAR(num(j()["eq9_15_peak_y_observer"]), ob, 1e-9 * ob);
  EXPECT_GT(ob, sf);  // the wrong start x̂(0) = 0 costs overshoot
  // C(s) = K(sI - A + bK + Lc)⁻¹L is the same with the poles of K and L swapped (-1 and -4)
  const MatrixXd K4 = ackermann(A, kB, {kObserverPole, kObserverPole});
  const MatrixXd L1 = ackermann(A.transpose(), kC.transpose(), {-1, -1}).transpose();
  for (cd s : {cd(0.3, 0.8), cd(-0.7, 1.9), cd(2.2, -0.5)}) {
    const auto C_of = [&](const MatrixXd& Kc, const MatrixXd& Lc) {
      const Eigen::MatrixXcd Ms = s * Eigen::MatrixXcd::Identity(2, 2) - (A - kB * Kc - Lc * kC).cast<cd>();
      return (Kc.cast<cd>() * Ms.partialPivLu().solve(Lc.cast<cd>()))(0, 0);
    };
    const cd c14 = C_of(K, L), c41 = C_of(K4, L1);
    EXPECT_NEAR(std::abs(c14 - c41), 0.0, 1e-9 * std::abs(c14));
    for (const char* key : {"eq9_14_controller_K1_L4", "eq9_14_controller_K4_L1"}) {
      const json& G = j()[key];
      EXPECT_NEAR(std::abs(polyval(vec(G["num"]), s) / polyval(vec(G["den"]), s) - c14), 0.0, 1e-9 * std::abs(c14)) << key;
    }
  }
}

TEST_F(Chapter9, KalmanFilter) {
  const std::vector<double> qr = vec(j()["eq9_17_q_r"]);
  ASSERT_EQ(qr.size(), 2u);
  const double q = qr[0], r = qr[1];
  MatrixXd A(2, 2);
  A << 0, 1, 0, 0;
  const Eigen::RowVector2d C(1, 0);
  // (9-20) for the double integrator, G = I: p₂ = √(qr), p₁ = √(r(q + 2p₂)), p₃ = p₁p₂/r
  const double p2 = std::sqrt(q * r), p1 = std::sqrt(r * (q + 2.0 * p2));
  const MatrixXd P = mat(j()["eq9_20_P"]);
  EXPECT_LT(max_abs(P - (MatrixXd(2, 2) << p1, p2, p2, p1 * p2 / r).finished()), 1e-13);
  const MatrixXd res = P * A.transpose() + A * P - P * C.transpose() * C * P / r + q * MatrixXd::Identity(2, 2);
  EXPECT_LT(max_abs(res), 1e-13);
  EXPECT_LT(num(j()["eq9_20_residual"]), 1e-14);
  const MatrixXd L = mat(j()["eq9_19_L"]);
  EXPECT_LT(max_abs(L - P * C.transpose() / r), 1e-13);  // (9-19)
  // eig(A - LC): s² + l₁s + l₂
  const double l1 = p1 / r, l2 = p2 / r, disc = l1 * l1 - 4 * l2;
  ASSERT_LT(disc, 0.0);
  expect_same_set(cvec(j()["eq9_19_poles"]), {cd(-l1 / 2, std::sqrt(-disc) / 2), cd(-l1 / 2, -std::sqrt(-disc) / 2)}, 1e-12);

  // The sampled run: Φ = e^{A Ts}, discrete Riccati equation of the a-priori covariance
  const double Ts = num(j()["kalman_Ts"]);
  const MatrixXd Phi = mat(j()["kalman_Phi"]), Qd = mat(j()["kalman_Qd"]), Rd = mat(j()["kalman_Rd"]);
  EXPECT_LT(max_abs(Phi - (MatrixXd(2, 2) << 1, Ts, 0, 1).finished()), 1e-15);
  EXPECT_LT(max_abs(Qd - q * Ts * MatrixXd::Identity(2, 2)), 1e-15);
  EXPECT_NEAR(Rd(0, 0), r / Ts, 1e-12);
  const MatrixXd Pd = mat(j()["kalman_P"]), Zd = mat(j()["kalman_Z"]), M = mat(j()["kalman_M"]);
  const double S = (C * Pd * C.transpose())(0, 0) + Rd(0, 0);
  const MatrixXd dare = Phi * Pd * Phi.transpose() - Phi * Pd * C.transpose() * C * Pd * Phi.transpose() / S + Qd - Pd;
  EXPECT_LT(max_abs(dare), 1e-12 * max_abs(Pd));
  EXPECT_LT(max_abs(M - Pd * C.transpose() / S), 1e-13);
  EXPECT_LT(max_abs(Zd - (MatrixXd::Identity(2, 2) - M * C) * Pd), 1e-13);
  EXPECT_NEAR(num(j()["kalman_innovation_variance"]), S, 1e-12 * S);
  // what the seeded run measured: within the sampling error of 19800 correlated samples
  const MatrixXd Pm = mat(j()["kalman_measured_P"]), Zm = mat(j()["kalman_measured_Z"]);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(Pm(i, k), Pd(i, k), 0.1 * std::sqrt(Pd(i, i) * Pd(k, k))) << "P(" << i << "," << k << ")";
      EXPECT_NEAR(Zm(i, k), Zd(i, k), 0.1 * std::sqrt(Zd(i, i) * Zd(k, k))) << "Z(" << i << "," << k << ")";
    }
  EXPECT_NEAR(num(j()["kalman_measured_innovation_variance"]), S, 0.1 * S);
  EXPECT_LT(num(j()["kalman_max_relative_deviation"]), 0.1);
  // the filtered position error is close to Z(1,1), far below the measurement noise r/Ts
  EXPECT_NEAR(num(j()["kalman_position_mse_filter"]), Zd(0, 0), 0.1 * Zd(0, 0));
  EXPECT_NEAR(num(j()["kalman_position_mse_measurement"]), Rd(0, 0), 0.1 * Rd(0, 0));
  EXPECT_LT(num(j()["kalman_position_mse_filter"]), 0.5 * num(j()["kalman_position_mse_measurement"]));
}

}  // namespace
