// The chapter 11 program (簡単な非線形制御): the exact linearization (11-5) converges to the nπ of
// the branch it starts in, the linear law (11-7) works only for |x(0)| < π/2, and the Lyapunov
// functions (11-11), (11-14) decrease along the computed motion with V̇ as in (11-12), (11-15).
// Expected outcomes are derived here from the closed forms (sin x(t) = sin x(0) e^{(1-k)t}, the
// sign of (sin x - kx)/cos x), not from the program's simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using ctl_test::num;
using ctl_test::vec;
const double kPi = std::acos(-1.0);

const nlohmann::json& program() {
  static const nlohmann::json j = ctl_test::run_json("ch11_nonlinear");
  return j;
}

TEST(Chapter11, ExactLinearisationConvergesToNPi_11_5) {
  const auto& j = program();
  const double k = num(j["eq11_5_k"]);
  EXPECT_GT(k, 1.0);  // the lecture's condition for ż = (1 - k)z to be stable
  const std::vector<double> x0 = vec(j["eq11_5_x0"]), xf = vec(j["eq11_5_x_final"]);
  ASSERT_EQ(x0.size(), xf.size());
  ASSERT_GE(x0.size(), 6u);
  bool some_to_pi = false;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    // The branch (nπ - π/2, nπ + π/2) of x(0) keeps x; sin x → 0 gives x → nπ.
    const double limit = kPi * std::round(x0[i] / kPi);
    // After 8 s, |sin x| = |sin x0| e^{(1-k)8}: the distance to nπ is about that.
    EXPECT_NEAR(xf[i], limit, 2 * std::exp((1 - k) * 8.0)) << "x0 = " << x0[i];
    some_to_pi = some_to_pi || std::abs(limit) > 1.0;
  }
  EXPECT_TRUE(some_to_pi) << "the runs should show convergence to ±π (note on (11-5))";
  EXPECT_LT(num(j["eq11_5_closed_form_error"]), 1e-7);
}

TEST(Chapter11, LinearApproximationHoldsOnlyNearZero_11_7) {
  const auto& j = program();
  const std::vector<double> x0 = vec(j["eq11_5_x0"]), xe = vec(j["eq11_7_x_end"]), te = vec(j["eq11_7_t_end"]),
                            ok = vec(j["eq11_7_converged"]);
  ASSERT_EQ(x0.size(), ok.size());
  for (std::size_t i = 0; i < x0.size(); ++i) {
    if (std::abs(x0[i]) < kPi / 2) {
      // (sin x - kx) has the sign of -x and cos x > 0; moreover |ẋ| >= (k - 1)|x| there (as
      // x(k - cos x) >= (k - 1) sin x for k >= 1), so |x(8)| <= |x(0)| e^{(1-k)8}.
      const double k = num(j["eq11_5_k"]);
      EXPECT_EQ(ok[i], 1.0) << x0[i];
      EXPECT_LE(std::abs(xe[i]), 1.01 * std::abs(x0[i]) * std::exp((1 - k) * 8.0)) << x0[i];
      EXPECT_NEAR(te[i], 8.0, 1e-9);
    } else {  // cos x < 0 turns the flow outward: x reaches ±3π/2, where cos x = 0, before 8 s
      EXPECT_EQ(ok[i], 0.0) << x0[i];
      EXPECT_LT(te[i], 8.0);
      EXPECT_NEAR(std::abs(xe[i]), 1.5 * kPi, 2e-3) << x0[i];
    }
  }
}

TEST(Chapter11, LyapunovFunctionsDecrease_11_12_11_15) {
  const auto& j = program();
  EXPECT_LT(num(j["eq11_12_max_Vdot"]), 0.0);
  EXPECT_LT(num(j["eq11_12_Vdot_error"]), 1e-12);
  EXPECT_LT(num(j["eq11_12_V_error"]), 1e-8);
  EXPECT_LE(num(j["eq11_15_max_Vdot"]), 0.0);
  EXPECT_LT(num(j["eq11_15_Vdot_error"]), 1e-12);
  const std::vector<double> x0 = vec(j["eq11_15_x0"]), xf = vec(j["eq11_15_x_final"]);
  ASSERT_EQ(x0.size(), xf.size());
  for (std::size_t i = 0; i < x0.size(); ++i) {
    // (11-13) is (11-2) with u = -2 sin x: sin x(t) = sin x(0) e^{-t}; from π/2 < x(0) < 3π/2 to π.
    EXPECT_NEAR(xf[i], kPi * std::round(x0[i] / kPi), 2 * std::exp(-8.0)) << x0[i];
  }
}

}  // namespace
