// The chapter 1 program: the (1/6)ⁿ·6ⁿ experiment recomputed here, 2¹⁰⁰ exactly, the complex
// powers, and roots that satisfy their polynomials (residuals evaluated here by Horner).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <vector>

#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using cd = std::complex<double>;
using ctl_test::cvec;
using ctl_test::num;
using ctl_test::polyval;

const nlohmann::json& program() {
  static const nlohmann::json j = ctl_test::run_json("ch01_intro");
  return j;
}

template <class Real>
Real sixths(int n) {
  Real x = 1;
  for (int i = 0; i < n; ++i) x /= Real(6);
  for (int i = 0; i < n; ++i) x *= Real(6);
  return x;
}

TEST(Chapter1, SixthsExperiment) {
  const auto& j = program();
  const int nd = static_cast<int>(num(j["sixths_first_n_double"])), nf = static_cast<int>(num(j["sixths_first_n_float"]));
  ASSERT_GT(nd, 1);
  for (int n = 1; n < nd; ++n) EXPECT_EQ(sixths<double>(n), 1.0) << n;
  EXPECT_NE(sixths<double>(nd), 1.0);
  for (int n = 1; n < nf; ++n) EXPECT_EQ(sixths<float>(n), 1.0f) << n;
  EXPECT_NE(sixths<float>(nf), 1.0f);
  const std::vector<double> e = ctl_test::vec(j["sixths_error_n1_to_60"]);
  ASSERT_EQ(e.size(), 60u);
  for (int n = 1; n <= 60; ++n) EXPECT_LE(e[static_cast<std::size_t>(n - 1)], 2 * n * std::ldexp(1.0, -53)) << n;
  const int nu = static_cast<int>(num(j["sixths_underflow_n_float"]));
  EXPECT_EQ(sixths<float>(nu), 0.0f);
  EXPECT_NE(sixths<float>(nu - 1), 0.0f);
}

TEST(Chapter1, ExactIntegersAndComplexPowers) {
  const auto& j = program();
  EXPECT_EQ(j["pow2_100_exact"].get<std::string>(), "1267650600228229401496703205376");
  EXPECT_EQ(num(j["pow2_100_double"]), std::ldexp(1.0, 100));
  EXPECT_EQ(j["pow2_100_two_digits"].get<std::string>(), "1.3e+30");
  EXPECT_DOUBLE_EQ(num(j["half_pi"]), std::acos(-1.0) / 2);
  const std::vector<cd> z = cvec(j["complex_powers"]);
  ASSERT_EQ(z.size(), 3u);
  EXPECT_EQ(z[0], cd(-1, 0));
  EXPECT_EQ(z[1], cd(0, -1));
  EXPECT_EQ(z[2], cd(0, 2));
}

TEST(Chapter1, RootsSatisfyTheirPolynomials) {
  const auto& j = program();
  const std::vector<double> cubic{1, 1, 0, 1}, quintic{1, 0, 0, 1, 0, 1};
  const std::vector<cd> rc = cvec(j["cubic_roots"]), rq = cvec(j["quintic_roots"]);
  ASSERT_EQ(rc.size(), 3u);
  ASSERT_EQ(rq.size(), 5u);
  for (const cd& r : rc) EXPECT_LT(std::abs(polyval(cubic, r)), 1e-13);
  for (const cd& r : rq) EXPECT_LT(std::abs(polyval(quintic, r)), 1e-13);
  const double x = num(j["cubic_cardano_real_root"]);
  EXPECT_LT(std::abs(x * x * x + x * x + 1), 1e-14);
  EXPECT_LT(num(j["quintic_residual"]), 1e-13);
}

}  // namespace
