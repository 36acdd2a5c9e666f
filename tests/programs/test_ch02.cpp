// The chapter 2 program (運動方程式): its Lagrange-derived equations agree with Newton's, written
// here by hand: the falling mass (2-25) = (2-26), energy conservation (2-17) along its free fall,
// and the spring-mass-damper (3-1) from (2-18), (2-19). (The pendulum of 演習2: tests/exercises.)
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using ctl_test::mat;
using ctl_test::num;
using ctl_test::vec;
constexpr double g = 9.81;

const nlohmann::json& program() {
  static const nlohmann::json j = ctl_test::run_json("ch02_equations_of_motion");
  return j;
}

TEST(Chapter2, FallingMass_2_20_to_2_26) {
  const auto& j = program();
  const double m = num(j["eq2_20_m"]), F = num(j["eq2_20_F"]);
  EXPECT_NEAR(num(j["eq2_23_mass"]), m, 1e-14);
  EXPECT_NEAR(num(j["eq2_24_bias"]), m * g, 1e-12);
  EXPECT_NEAR(num(j["eq2_25_acceleration"]), F / m - g, 1e-12);
  EXPECT_NEAR(num(j["eq2_26_acceleration"]), F / m - g, 1e-12);
}

TEST(Chapter2, EnergyIsConserved_2_17) {
  const auto& j = program();
  const double m = num(j["eq2_20_m"]);
  const std::vector<double> x0 = vec(j["eq2_17_x0"]);
  ASSERT_EQ(x0.size(), 2u);
  EXPECT_NEAR(num(j["eq2_17_energy"]), 0.5 * m * x0[1] * x0[1] + m * g * x0[0], 1e-12);  // T + U at the start
  EXPECT_LT(num(j["eq2_17_energy_drift"]), 1e-8);
}

TEST(Chapter2, SpringMassDamperFromDissipation_2_18_2_19) {
  const auto& j = program();
  const double m = num(j["eq2_18_m"]), c = num(j["eq2_18_c"]), k = num(j["eq2_18_k"]);
  Eigen::Matrix2d A;
  A << 0, 1, -k / m, -c / m;
  EXPECT_LT((mat(j["eq2_18_A"]) - A).norm(), 1e-13);
  EXPECT_LT((mat(j["eq2_18_B"]) - Eigen::Vector2d(0, 1 / m)).norm(), 1e-13);
}

}  // namespace
