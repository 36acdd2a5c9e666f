// The chapter 10 program (サーボ系) runs as a student runs it and its --json holds the lecture's
// results: table 10-1 for the example loops, the (10-3), (10-4) errors and the internal-model
// identity (10-7) on the plant of 例 6-3 (the designs of 演習10: tests/exercises/test_solutions_6_10.cpp).
// Expected values are recomputed here from the printed loops and gains by closed forms (never
// through the ctl library).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "answer_checks.hpp"
#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using nlohmann::json;
using cd = std::complex<double>;
using ctl_test::cvec;
using ctl_test::num;
using ctl_test::polyval;
using ctl_test::vec;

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
  // P = 1/(s + 1): (10-3) e = r_d/(1 + P(0)K) = r_d/(1 + K); (10-4) integrator: 0.
  const std::vector<double> want{rd / (1.0 + K), 0.0};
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
  ctl_test::expect_tf(j["eq10_6_plant"], {1}, {1, 1});
  EXPECT_EQ(vec(j["eq10_5_model"]), (std::vector<double>{1, 0, 1}));  // y_d = sin t
  // E(s)/R(s) vanishes at the reference poles ±j (10-7): its numerator is the printed quotient
  // q₀s + q₁ times r(s) = s² + 1.
  const std::vector<double> n = vec(j["eq10_7_E"]["num"]), d = vec(j["eq10_7_E"]["den"]);
  EXPECT_LT(std::abs(polyval(n, cd(0, 1))), 1e-9 * std::abs(polyval(d, cd(0, 1))));
  EXPECT_LT(num(j["eq10_7_remainder"]), 1e-9);
  const std::vector<double> q = vec(j["eq10_7_quotient"]);
  ASSERT_EQ(q.size(), 2u);
  ASSERT_EQ(n.size(), 4u);
  const std::vector<double> product{q[0], q[1], q[0], q[1]};
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(n[k], product[k], 1e-9 * std::max(1.0, std::abs(n[k])));
  // The denominator is the placed (s + 2)(s + 3)(s + 4) = s³ + 9s² + 26s + 24.
  const std::vector<double> want{1, 9, 26, 24};
  ASSERT_EQ(d.size(), want.size());
  for (std::size_t k = 0; k < d.size(); ++k) EXPECT_NEAR(d[k] / d[0], want[k], 1e-9 * want[k]);
  EXPECT_TRUE(j["eq10_7_shared_root_refused"].get<bool>());
}

TEST(Chapter10, JapaneseTitlesAndInfinitySymbol) {
  const auto ja = ctl_test::run_program(ctl_test::program_path("ch10_servo"), {"--lang", "ja"});
  ASSERT_EQ(ja.exit_code, 0) << ja.err;
  for (const char* s : {"サーボ系", "システムの形と定常偏差", "内部モデル原理", "演習10", "∞"})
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
