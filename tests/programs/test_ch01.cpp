// The chapter 1 program: the (1/6)ⁿ·6ⁿ experiment recomputed here. (演習1, 2¹⁰⁰ and the roots:
// tests/exercises.)
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using ctl_test::num;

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

}  // namespace
