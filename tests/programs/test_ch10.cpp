// The chapter 10 program (サーボ系) runs as a student runs it and its --json holds the lecture's
// results: table 10-1 for the example loops, the (10-3), (10-4) errors, the internal-model identity
// (10-7), and the 演習10 designs with their final errors. Expected values are recomputed here from
// the printed loops and gains with Eigen and closed forms (never through the ctl library).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using nlohmann::json;
using cd = std::complex<double>;
using ctl_test::cvec;
using ctl_test::mat;
using ctl_test::num;
using ctl_test::polyval;
using ctl_test::vec;
using Eigen::MatrixXd;
using Eigen::VectorXd;

int trailing_zeros(const std::vector<double>& p) {
  int k = 0;
  while (k + 1 < static_cast<int>(p.size()) && p[p.size() - 1 - static_cast<std::size_t>(k)] == 0.0) ++k;
  return k;
}

const json& program() {
  static const json j = ctl_test::run_json("ch10_servo");
  return j;
}

TEST(Chapter10, SteadyStateErrorOfPAndIControl) {
  const json& j = program();
  const double rd = num(j["eq10_3_rd"]), K = num(j["eq10_3_K"]);
  // P = 2/(s² + s + 1): (10-3) e = r_d/(1 + P(0)K) = r_d/(1 + 2K); (10-4) integrator: 0.
  const std::vector<double> want{rd / (1.0 + 2.0 * K), 0.0};
  for (const char* key : {"eq10_3_error_formula", "eq10_3_error", "eq10_3_error_simulated"}) {
    const std::vector<double> e = vec(j[key]);
    ASSERT_EQ(e.size(), 2u) << key;
    for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(e[k], want[k], std::string(key) == "eq10_3_error_simulated" ? 1e-6 : 1e-14) << key;
  }
}

TEST(Chapter10, Table101) {
  const json& j = program();
  const std::vector<double> types = vec(j["table10_1_types"]), step = vec(j["table10_1_step"]), ramp = vec(j["table10_1_ramp"]),
                            parabola = vec(j["table10_1_parabola"]), constants = vec(j["table10_1_constants"]);
  ASSERT_EQ(types.size(), 4u);
  for (int N = 0; N < 4; ++N) {
    const auto n = static_cast<std::size_t>(N);
    const std::vector<double> nL = vec(j["table10_1_type" + std::to_string(N) + "_num"]);
    const std::vector<double> dL = vec(j["table10_1_type" + std::to_string(N) + "_den"]);
    // Its type by counting exact factors s, and the closed loop as stated: s + 1 + K for the type-0
    // loop K/(s + 1), (s + 1)^(N+1) for N = 1..3.
    const int type = trailing_zeros(dL) - trailing_zeros(nL);
    EXPECT_EQ(type, N);
    EXPECT_EQ(types[n], N);
    std::vector<double> cl = dL;
    for (std::size_t k = 0; k < nL.size(); ++k) cl[cl.size() - nL.size() + k] += nL[k];
    if (N == 0) {
      ASSERT_EQ(dL.size(), 2u);
      EXPECT_EQ(dL[1], 1.0);
      EXPECT_EQ(cl, (std::vector<double>{1.0, 1.0 + nL.back()}));
    }
    double binom = 1.0;
    for (int k = 0; N > 0 && k <= N + 1; ++k) {
      EXPECT_NEAR(cl[static_cast<std::size_t>(k)], binom, 1e-14) << "type " << N;
      binom = binom * (N + 1 - k) / (k + 1);
    }
    // K_N = lim s^N L = n_L(0)/(d_L/s^N)(0); table 10-1 by the final value theorem.
    const double KN = nL.back() / dL[dL.size() - 1 - n];
    EXPECT_NEAR(constants[n], KN, 1e-14);
    const std::vector<double> got{step[n], ramp[n], parabola[n]};
    for (int k = 1; k <= 3; ++k) {
      const double e = got[static_cast<std::size_t>(k - 1)];
      if (k <= N)
        EXPECT_EQ(e, 0.0) << "type " << N << ", R = 1/s^" << k;
      else if (k == N + 1)
        EXPECT_NEAR(e, N == 0 ? 1.0 / (1.0 + KN) : 1.0 / KN, 1e-14) << "type " << N << ", R = 1/s^" << k;
      else
        EXPECT_TRUE(std::isinf(e) && e > 0) << "type " << N << ", R = 1/s^" << k;
    }
  }
  EXPECT_TRUE(j["table10_1_agrees"].get<bool>());
}

TEST(Chapter10, InternalModelInTheErrorTransferFunction) {
  const json& j = program();
  // E(s)/R(s) vanishes at the reference poles ±j (10-7) and is stable.
  const std::vector<double> n = vec(j["eq10_7_E"]["num"]), d = vec(j["eq10_7_E"]["den"]);
  EXPECT_LT(std::abs(polyval(n, cd(0, 1))), 1e-9 * std::abs(polyval(d, cd(0, 1))));
  EXPECT_LT(num(j["eq10_7_remainder"]), 1e-9);
  // The denominator is the placed (s + 2)(s + 3)(s + 4)(s + 5) = s⁴ + 14s³ + 71s² + 154s + 120.
  const std::vector<double> want{1, 14, 71, 154, 120};
  ASSERT_EQ(d.size(), want.size());
  for (std::size_t k = 0; k < d.size(); ++k) EXPECT_NEAR(d[k] / d[0], want[k], 1e-9 * want[k]);
  EXPECT_TRUE(j["eq10_7_shared_root_refused"].get<bool>());
}

// The plant 2/(s² + a₁s + 1) in the controllable canonical form (tf2ss, (7-7)) augmented by r(s)
// for one output, built here by hand: z' = [A 0; -b_r C A_r] z + [B; 0] u + [0; b_r] r.
struct Augmented {
  MatrixXd A, B, Br, C;
};
Augmented augment(double a1, const std::vector<double>& r) {
  const auto q = static_cast<Eigen::Index>(r.size()) - 1;
  Augmented g;
  g.A = MatrixXd::Zero(2 + q, 2 + q);
  g.A(0, 1) = 1;
  g.A(1, 0) = -1;
  g.A(1, 1) = -a1;
  for (Eigen::Index i = 0; i + 1 < q; ++i) g.A(2 + i, 3 + i) = 1;
  for (Eigen::Index i = 0; i < q; ++i) g.A(1 + q, 2 + i) = -r[static_cast<std::size_t>(q - i)];
  g.A(1 + q, 0) = -2;  // -b_r·C with C = (2 0)
  g.B = MatrixXd::Zero(2 + q, 1);
  g.B(1, 0) = 1;
  g.Br = MatrixXd::Zero(2 + q, 1);
  g.Br(1 + q, 0) = 1;
  g.C = MatrixXd::Zero(1, 2 + q);
  g.C(0, 0) = 2;
  return g;
}

// E(s)/R(s) = 1 - C(sI - F)⁻¹B_r of the closed loop.
cd error_tf(const Augmented& g, const MatrixXd& F, cd s) {
  const Eigen::Index n = F.rows();
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - F.cast<cd>();
  return 1.0 - (g.C.cast<cd>() * M.partialPivLu().solve(g.Br.cast<cd>()))(0, 0);
}

// d/ds E(s) at s = 0: C(sI - F)⁻²B_r at 0 = C F⁻² B_r.
double error_slope_at_0(const Augmented& g, const MatrixXd& F) {
  const Eigen::PartialPivLU<MatrixXd> lu = F.partialPivLu();
  return (g.C * lu.solve(lu.solve(g.Br)))(0, 0);
}

// sup_ω |T(jω)| of y/r on a log grid, with a 10 % margin.
double peak_gain(const Augmented& g, const MatrixXd& F) {
  double peak = 0.0;
  for (int k = 0; k <= 400; ++k) peak = std::max(peak, std::abs(1.0 - error_tf(g, F, cd(0, std::pow(10.0, -3.0 + 0.015 * k)))));
  return 1.1 * peak;
}

TEST(Chapter10, Exercise10Designs) {
  const json& j = program();
  const double dt = 1e-3, t_end = 20.0;
  for (int i = 1; i <= 2; ++i) {
    const double a1 = i == 1 ? 1.0 : -1.0;
    const std::string ex = "ex10_" + std::to_string(i);
    EXPECT_EQ(vec(j[ex + "_plant"]["den"]), (std::vector<double>{1, a1, 1}));
    for (const std::string ref : {"step", "ramp", "sine"}) {
      const std::string k = ex + "_" + ref;
      const std::vector<double> r = vec(j[k + "_model"]);
      const std::vector<double> want_r = ref == "step" ? std::vector<double>{1, 0}
                                         : ref == "ramp" ? std::vector<double>{1, 0, 0}
                                                         : std::vector<double>{1, 0, 1};
      EXPECT_EQ(r, want_r) << k;
      const Augmented g = augment(a1, r);
      const std::vector<double> Kv = vec(j[k + "_K"]);
      ASSERT_EQ(Kv.size(), static_cast<std::size_t>(g.A.rows())) << k;
      const MatrixXd K = Eigen::Map<const Eigen::RowVectorXd>(Kv.data(), static_cast<Eigen::Index>(Kv.size()));
      const MatrixXd F = g.A - g.B * K;
      // The stated poles -2, -3, ... are the eigenvalues of A_a - B_a K.
      Eigen::VectorXcd eig = F.eigenvalues();
      std::vector<double> re;
      for (Eigen::Index m = 0; m < eig.size(); ++m) {
        EXPECT_NEAR(eig(m).imag(), 0.0, 1e-6) << k;
        re.push_back(eig(m).real());
      }
      std::sort(re.begin(), re.end());
      for (std::size_t m = 0; m < re.size(); ++m) EXPECT_NEAR(re[m], -2.0 - static_cast<double>(re.size() - 1 - m), 1e-6) << k;
      EXPECT_EQ(cvec(j[k + "_poles"]).size(), re.size());
      // The final error recomputed from E(s)/R(s): step 3·E(0), ramp 2·E'(0) (E(0) = 0), sin t:
      // Im(E(j)e^{jt}); each vanishes by the internal model. Tolerance: the slowest pole -2 decays
      // to e^{-2·20}·(modal amplitude < 1e4) for the exact first-order hold of the step and ramp;
      // the hold error of sin t is below dt²/8·(1 + sup|T|) through the closed loop.
      const cd E0 = error_tf(g, F, 0.0);
      const double dE0 = error_slope_at_0(g, F);
      double exact = 0.0, tol = 1e4 * std::exp(-2.0 * 15.0) + 1e-9 * 40.0;
      if (ref == "step") exact = 3.0 * E0.real();
      if (ref == "ramp") {
        EXPECT_NEAR(std::abs(E0), 0.0, 1e-12) << k;
        exact = 2.0 * dE0;
      }
      if (ref == "sine") {
        exact = (error_tf(g, F, cd(0, 1)) * std::exp(cd(0, t_end))).imag();
        tol += 2.0 * dt * dt / 8.0 * (1.0 + peak_gain(g, F));
      }
      EXPECT_NEAR(exact, 0.0, 1e-8) << k;
      EXPECT_NEAR(num(j[k + "_final_error"]), exact, tol) << k;
      EXPECT_LE(num(j[k + "_tail_error"]), tol) << k;
    }
    // The integrator-only design on the ramp and on sin t (the comparison of 演習10).
    const std::vector<double> Ki = vec(j[ex + "_integrator_K"]);
    ASSERT_EQ(Ki.size(), 3u);
    const Augmented g = augment(a1, {1, 0});
    const MatrixXd K = Eigen::Map<const Eigen::RowVectorXd>(Ki.data(), 3);
    const MatrixXd F = g.A - g.B * K;
    // Ramp: e(∞) = 2/K_v with K_v = -K_ξ·P'(0), P'(0) = C(-(A - BK_x))⁻¹B (table 10-1, type 1).
    const MatrixXd Ai = g.A.topLeftCorner(2, 2) - g.B.topRows(2) * K.leftCols(2);
    const double P0 = (g.C.leftCols(2) * (-Ai).partialPivLu().solve(g.B.topRows(2)))(0, 0);
    const double e_ramp = 2.0 / (-K(0, 2) * P0);
    EXPECT_GT(std::abs(e_ramp), 0.1);
    EXPECT_NEAR(2.0 * error_slope_at_0(g, F), e_ramp, 1e-10 * std::abs(e_ramp)) << ex;  // E(0) = 0, lim s·E·2/s²
    EXPECT_NEAR(num(j[ex + "_ramp_integrator_predicted_error"]), e_ramp, 1e-10 * std::abs(e_ramp)) << ex;
    EXPECT_NEAR(num(j[ex + "_ramp_integrator_final_error"]), e_ramp, 1e-7) << ex;
    // sin t: the error oscillates as Im(E(j)e^{jt}) with amplitude |E(j)| > 0.
    const cd Ej = error_tf(g, F, cd(0, 1));
    EXPECT_GT(std::abs(Ej), 0.01);
    const double tol = 2.0 * dt * dt / 8.0 * (1.0 + peak_gain(g, F)) + 1e4 * std::exp(-2.0 * 15.0);
    EXPECT_NEAR(num(j[ex + "_sine_integrator_final_error"]), (Ej * std::exp(cd(0, t_end))).imag(), tol) << ex;
    EXPECT_LE(num(j[ex + "_sine_integrator_tail_error"]), std::abs(Ej) + tol) << ex;
    EXPECT_GT(num(j[ex + "_sine_integrator_tail_error"]), 0.5 * std::abs(Ej)) << ex;
  }
}

TEST(Chapter10, JapaneseTitlesAndInfinitySymbol) {
  const auto ja = ctl_test::run_program(ctl_test::program_path("ch10_servo"), {"--lang", "ja"});
  ASSERT_EQ(ja.exit_code, 0) << ja.err;
  for (const char* s : {"サーボ系", "システムの形と定常偏差", "内部モデル原理", "演習10-1", "演習10-2", "∞"})
    EXPECT_NE(ja.out.find(s), std::string::npos) << s;
}

}  // namespace

namespace {

// 10-3 computed torque: the error-equation poles of both signs, and the simulated tracking
// errors: the pure cancellation tracks only with an exact model and start, PD feedback (10-11)
// follows the closed form (1 + ωt)e^{-ωt}e₀ of (10-12) and stays small under the payload.
TEST(Chapter10, ComputedTorque_10_11_10_12) {
  const json& j = program();
  const double w = num(j["eq10_11_omega"]), Kp = num(j["eq10_11_Kp"]), Kv = num(j["eq10_11_Kv"]);
  EXPECT_DOUBLE_EQ(Kp, w * w);
  EXPECT_DOUBLE_EQ(Kv, 2 * w);
  for (const cd& p : cvec(j["eq10_12_poles"])) EXPECT_NEAR(std::abs(p - cd(-w, 0)), 0.0, 1e-6);
  // s² - K_v s - K_p: roots (K_v ± √(K_v² + 4K_p))/2, one positive.
  std::vector<cd> printed = cvec(j["eq10_11_printed_sign_poles"]);
  ASSERT_EQ(printed.size(), 2u);
  std::sort(printed.begin(), printed.end(), [](cd a, cd b) { return a.real() < b.real(); });
  const double disc = std::sqrt(Kv * Kv + 4 * Kp);
  EXPECT_NEAR(printed[0].real(), (Kv - disc) / 2, 1e-12);
  EXPECT_NEAR(printed[1].real(), (Kv + disc) / 2, 1e-12);
  EXPECT_GT(printed[1].real(), 0.0);
  EXPECT_GT(num(j["eq10_11_payload"]), 0.0);
  // Exact model and start: q = q_d (10-10) to integration accuracy.
  EXPECT_LT(num(j["eq10_11_ff_exact_max_error"]), 1e-6);
  // Without feedback an initial offset is never corrected, and the payload makes the arm drift.
  EXPECT_GT(num(j["eq10_11_ff_offset_tail_error"]), 0.05);
  EXPECT_GT(num(j["eq10_11_ff_payload_max_error"]), 0.05);
  // PD: the offset 0.1·√2 decays as (1 + ωt)e^{-ωt} (checked sample by sample in the program
  // against the closed form; the gap is integration error).
  EXPECT_NEAR(num(j["eq10_11_pd_offset_max_error"]), 0.1 * std::sqrt(2.0), 1e-9);
  EXPECT_LT(num(j["eq10_12_closed_form_gap"]), 1e-7);
  EXPECT_LT(num(j["eq10_11_pd_offset_tail_error"]), 1e-7);
  // Payload: the error stays bounded and far below the feedforward's.
  EXPECT_LT(num(j["eq10_11_pd_payload_max_error"]), 0.1 * num(j["eq10_11_ff_payload_max_error"]));
}

}  // namespace
