// The quadcopter case study runs as a student runs it and its --json reproduces the lecture's
// numbers (ω0, e0, τ, Kw, Kp, Kq, Kr, the PI design table to the graph-reading accuracy, the PID
// tables' Kqp and Td as printed) and the corrected ones (ERRATA.md), and its simulated flights
// settle as the linear predictions do.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using ctl_test::num;

const nlohmann::json& program() {
  static const nlohmann::json j = ctl_test::run_json("case_quadcopter");
  return j;
}

// |x - printed| within half a unit of the printed number's last digit.
void expect_printed(double x, double printed, double last_digit) { EXPECT_LE(std::abs(x - printed), 0.5 * last_digit + 1e-12) << printed; }

TEST(Quadcopter, EquilibriumAndGainsAsPrinted) {
  const auto& j = program();
  EXPECT_NEAR(num(j["mass"]), 0.71, 1e-12);
  expect_printed(num(j["omega0"]), 1.45e3, 0.01e3);
  expect_printed(num(j["e0"]), 7.05, 0.01);
  expect_printed(num(j["tau"]), 1.93e-2, 0.01e-2);
  expect_printed(num(j["Kw"]), 0.524, 0.001);
  expect_printed(num(j["Kp"]), 10.3, 0.1);
  expect_printed(num(j["Kq"]), 9.11, 0.01);
  expect_printed(num(j["Kr"]), 2.15, 0.01);
  // ω0 from the balance 4 C_T ω0² = m g, e0 from the motor balance with D = Q_f = 0.
  const double w0 = 0.5 * std::sqrt(0.71 * 9.80665 / 8.3e-7);
  EXPECT_NEAR(num(j["omega0"]), w0, 1e-9);
  EXPECT_NEAR(num(j["e0"]), (3.28e-3 * w0 + 3e-8 * w0 * w0 * 0.12 / 3.28e-3), 1e-9);
  EXPECT_LT(num(j["hover_residual"]), 1e-9);
}

TEST(Quadcopter, InertiasComputedNotPrinted) {
  const auto& j = program();
  // The computed body inertias (the gains' inertias) and the printed ones differ by nearly 2x.
  expect_printed(num(j["Ix"]), 3.24e-3, 0.01e-3);
  expect_printed(num(j["Iy"]), 3.68e-3, 0.01e-3);
  expect_printed(num(j["Iz"]), 6.26e-3, 0.01e-3);
  EXPECT_GT(num(j["Ix_printed"]) / num(j["Ix"]), 1.8);
  expect_printed(num(j["battery_Iz"]), 5.42e-4, 0.01e-4);  // printed 5.24e-4
  expect_printed(num(j["motor_Ix"]), 5.02e-6, 0.01e-6);
  expect_printed(num(j["motor_Iz"]), 8.12e-6, 0.01e-6);
  // 1/τ is about 52 rad/s = 8.3 Hz (the text: 50 Hz).
  expect_printed(num(j["inv_tau_hz"]), 8.3, 0.1);
}

TEST(Quadcopter, LinearisationAgreesWithTheJacobian) {
  const auto& j = program();
  EXPECT_LT(num(j["jacobian_error_A"]), 1e-6);
  EXPECT_LT(num(j["jacobian_error_B"]), 1e-6);
  EXPECT_LT(num(j["mixer_error"]), 1e-15);
}

TEST(Quadcopter, PControl) {
  const auto& j = program();
  const auto& p = j["p_control"];
  EXPECT_NEAR(num(p["wc"]), 30.0, 1e-6);
  EXPECT_NEAR(num(p["pm_deg"]), 90 - std::atan(30 * num(j["tau"])) * 180 / std::acos(-1.0), 1e-6);
  EXPECT_NEAR(num(j["p_disturbance_final"]), 1 / num(p["Kqp"]), 1e-12);
  EXPECT_NEAR(num(j["p_disturbance_simulated"]), 1 / num(p["Kqp"]), 1e-3 / num(p["Kqp"]));
}

// The text's table: PM 30/40/50/60°, ωc 30/24.2/18.9/13.9 rad/s, Kqp 3.3/2.7/2.1/1.5, Ti 0.058/0.090/0.15/0.27 s,
// read from Figures A/B (two digits).
TEST(Quadcopter, PiDesignTable) {
  const auto& t = program()["pi_table"];
  ASSERT_EQ(t.size(), 4u);
  const double printed[4][4] = {{30, 30, 3.3, 0.058}, {40, 24.2, 2.7, 0.090}, {50, 18.9, 2.1, 0.15}, {60, 13.9, 1.5, 0.27}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(num(t[i]["pm_deg"]), printed[i][0]);
    EXPECT_NEAR(num(t[i]["wc"]), printed[i][1], 0.006 * printed[i][1]);
    EXPECT_NEAR(num(t[i]["Kp"]), printed[i][2], 0.05);
    EXPECT_NEAR(num(t[i]["Ti"]), printed[i][3], 0.04 * printed[i][3]);  // 0.0886 read as 0.090, 0.1454 as 0.15
    EXPECT_NEAR(num(t[i]["pm_fed_back"]), printed[i][0], 1e-6);
    EXPECT_NEAR(num(t[i]["Ti_ipopt"]), num(t[i]["Ti"]), 1e-5 * num(t[i]["Ti"]));
  }
  EXPECT_LT(num(program()["pi_sweep_peak_error"]), 0.05);
  EXPECT_TRUE(program()["pi_stable_above_tau"].get<bool>());
  EXPECT_FALSE(program()["pi_stable_below_tau"].get<bool>());
}

TEST(Quadcopter, PidTablesAsPrinted) {
  const auto& t = program()["pid_table"];
  ASSERT_EQ(t.size(), 14u);
  for (const auto& row : t) {
    // Kqp = 3.80423 for PM 60° (printed 3.8043: the author's Kq differed from ours in the sixth digit); 3.5752 exactly.
    EXPECT_NEAR(num(row["Kqp"]), num(row["Kqp_printed"]), 1e-4);
    expect_printed(num(row["Td"]), num(row["Td_printed"]), 1e-4);
    EXPECT_NEAR(num(row["pm_fed_back"]), num(row["pm_deg"]), 1e-6);
    EXPECT_NEAR(num(row["wc_fed_back"]), 30.0, 1e-6);
    EXPECT_TRUE(row["stable"].get<bool>());
    EXPECT_GT(num(row["Td"]), num(row["Td_bound"]));
  }
  EXPECT_LT(num(program()["pid_recipe_error"]), 1e-10);
}

TEST(Quadcopter, DiscreteAndDeadTime) {
  const auto& j = program();
  EXPECT_LT(num(j["discrete_pm_deg"]), num(j["continuous_pm_deg"]));
  EXPECT_LT(num(j["pid_forms_difference"]), 1e-9);
  const auto& d = j["dead_time"];
  for (std::size_t i = 1; i < d.size(); ++i) EXPECT_LT(num(d[i]["pm_deg"]), num(d[i - 1]["pm_deg"]));
}

// The nonlinear flights settle like the linear predictions, and PI rejects what P leaves.
TEST(Quadcopter, FlightsFollowTheLinearPrediction) {
  const auto& j = program();
  EXPECT_LT(num(j["pitch_max_error"]), 0.1);
  EXPECT_NEAR(num(j["pitch_settling_time"]), num(j["pitch_settling_time_linear"]), 0.1 * num(j["pitch_settling_time_linear"]) + 0.02);
  EXPECT_LT(num(j["altitude_max_error"]), 0.1);
  EXPECT_NEAR(num(j["altitude_settling_time"]), num(j["altitude_settling_time_linear"]), 0.1 * num(j["altitude_settling_time_linear"]) + 0.02);
  EXPECT_NEAR(num(j["disturbance_q_P"]), num(j["disturbance_q_P_predicted"]), 0.05 * num(j["disturbance_q_P_predicted"]));
  EXPECT_LT(std::abs(num(j["disturbance_q_PI"])), 0.05 * num(j["disturbance_q_P_predicted"]));
  EXPECT_TRUE(j["simulation"].is_object());
}

}  // namespace
