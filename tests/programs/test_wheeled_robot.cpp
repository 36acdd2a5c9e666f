// The wheeled-robot case study and chapter 12: the odometry of appendix D against a hand-computed
// encoder sequence, the kinematics against closed-form arcs, the discrete controllers against
// their continuous counterparts at small steps, the simulated robot's encoders, the lane change's
// optimality conditions, and the lecture's claims as the programs report them.
#include <gtest/gtest.h>

#include <ctl/ctl.hpp>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>

#include "controllers.hpp"
#include "experiment.hpp"
#include "json_values.hpp"
#include "lane_change.hpp"
#include "lecture_model.hpp"
#include "odometry.hpp"
#include "robot.hpp"
#include "run_program.hpp"

namespace {

using ctl_test::num;
const double kPi = std::acos(-1.0);

const nlohmann::json& case_study() {
  static const nlohmann::json j = ctl_test::run_json("case_wheeled_robot");
  return j;
}

TEST(WheeledRobot, DistancePerPulseIsThePrograms) {
  EXPECT_NEAR(robot::Geometry{}.distance_per_pulse(), 0.064 * kPi / 768.0, 1e-19);
}

// (D-15)-(D-21) by hand for four passes, one with dt = 0.
TEST(WheeledRobot, OdometryFollowsAppendixDOnAHandComputedSequence) {
  const double a = robot::Geometry{}.distance_per_pulse(), d = 0.118;
  robot::Odometry o(a, d);
  o.update(100, 100, 16);
  EXPECT_DOUBLE_EQ(o.theta, 0.0);
  EXPECT_DOUBLE_EQ(o.x, 200 * a / 2);
  EXPECT_DOUBLE_EQ(o.y, 0.0);
  EXPECT_DOUBLE_EQ(o.v1, 200 * a / 2 / 0.016);
  o.update(150, 130, 20);
  const double th2 = 20 * a / d, x2 = 100 * a + 80 * a / 2 * std::cos(th2), y2 = 80 * a / 2 * std::sin(th2);
  EXPECT_NEAR(o.theta, th2, 1e-15);
  EXPECT_NEAR(o.x, x2, 1e-15);
  EXPECT_NEAR(o.y, y2, 1e-15);
  EXPECT_NEAR(o.v2, th2 / 0.020, 1e-12);
  EXPECT_NEAR(o.v1, 80 * a / 2 / 0.020, 1e-12);
  o.update(160, 130, 0);  // dt = 0: θ follows the counts, the position waits
  EXPECT_NEAR(o.theta, 30 * a / d, 1e-15);
  EXPECT_NEAR(o.x, x2, 1e-15);
  EXPECT_EQ(o.sum0, 280);
  o.update(160, 130, 10);  // the 10 counts of pass 3 arrive now, at pass 4's angle; Δθ since pass 3 is 0
  EXPECT_NEAR(o.x, x2 + 10 * a / 2 * std::cos(30 * a / d), 1e-15);
  EXPECT_NEAR(o.y, y2 + 10 * a / 2 * std::sin(30 * a / d), 1e-15);
  EXPECT_DOUBLE_EQ(o.v2, 0.0);
}

TEST(WheeledRobot, WheelSplitInvertsD11AndD13) {
  for (double v1 : {-0.2, 0.0, 0.1})
    for (double v2 : {-3.0, 0.0, 0.5}) {
      const robot::WheelSpeeds w = robot::wheel_speeds(v1, v2, 0.118);
      double b1 = 0, b2 = 0;
      robot::body_speeds(w, 0.118, b1, b2);
      EXPECT_NEAR(b1, v1, 1e-15);
      EXPECT_NEAR(b2, v2, 1e-14);
      EXPECT_NEAR(w.right - w.left, v2 * 0.118, 1e-15);
    }
}

// (12-3)-(12-5) at constant speeds: the arc's closed form against RK4, and a full circle.
TEST(WheeledRobot, UnicycleArcMatchesIntegrationAndClosesACircle) {
  for (double v2 : {-0.7, 0.0, 0.3, 2.0}) {
    const double v1 = 0.12, T = 4.0;
    const robot::Pose p0{0.3, -0.2, 0.4};
    const robot::Pose p = robot::unicycle_arc(p0, v1, v2, T);
    const ctl::Trajectory rk = ctl::rk4(
        [&](double, const Eigen::VectorXd& s) {
          Eigen::VectorXd ds(3);
          ds << v1 * std::cos(s(2)), v1 * std::sin(s(2)), v2;
          return ds;
        },
        (Eigen::VectorXd(3) << p0.x, p0.y, p0.theta).finished(), 0.0, T, 2000);
    const Eigen::Index n = rk.t.size() - 1;
    EXPECT_NEAR(p.x, rk.x(n, 0), 1e-12) << v2;
    EXPECT_NEAR(p.y, rk.x(n, 1), 1e-12) << v2;
    EXPECT_NEAR(p.theta, rk.x(n, 2), 1e-12) << v2;
  }
  const robot::Pose round = robot::unicycle_arc({1.0, 2.0, 0.5}, 0.1, 0.5, 2 * kPi / 0.5);
  EXPECT_NEAR(round.x, 1.0, 1e-12);
  EXPECT_NEAR(round.y, 2.0, 1e-12);
}

// The simulated robot with ideal motors drives the exact arc of its (quantised) duty commands,
// and its encoders count the wheel travel.
TEST(WheeledRobot, IdealRobotDrivesTheArcOfItsCommands) {
  robot::MotorModel m;
  m.effects = false;
  const robot::Geometry g;
  robot::Robot bot(g, m, {}, 1);
  const double vr = 0.12, vl = 0.08, T = 3.0;
  bot.advance(vr, vl, T, false);
  const double wr = robot::duty_command(vr, m) / 600.0, wl = robot::duty_command(vl, m) / 600.0;
  double v1 = 0, v2 = 0;
  robot::body_speeds({wr, wl}, g.track, v1, v2);
  const robot::Pose want = robot::unicycle_arc({}, v1, v2, T);
  EXPECT_NEAR(bot.pose().x, want.x, 1e-12);
  EXPECT_NEAR(bot.pose().y, want.y, 1e-12);
  EXPECT_NEAR(bot.pose().theta, want.theta, 1e-12);
  const double a = g.distance_per_pulse();
  EXPECT_NEAR(static_cast<double>(bot.count_right()), std::floor(wr * T / a), 1.0);
  EXPECT_NEAR(static_cast<double>(bot.count_left()), std::floor(wl * T / a), 1.0);
  EXPECT_EQ(bot.miscounted_pulses(), 0);
}

TEST(WheeledRobot, DutyCommandIsMotorDrives) {
  const robot::MotorModel m;
  EXPECT_EQ(robot::duty_command(0.1, m), 60);
  EXPECT_EQ(robot::duty_command(0.10083, m), 60);  // (int) truncates
  EXPECT_EQ(robot::duty_command(-0.2, m), -120);
  EXPECT_EQ(robot::duty_command(1.0, m), 150);     // the limiter
  EXPECT_EQ(robot::duty_command(-1.0, m), -150);
  EXPECT_EQ(robot::duty_command(std::nan(""), m), 0);  // neither v > 0 nor v < 0
  EXPECT_DOUBLE_EQ(robot::steady_speed(60, 10, m), 50.0 / 600.0);
  EXPECT_DOUBLE_EQ(robot::steady_speed(-5, 10, m), 0.0);
}

// A wheel still turning forward under a reverse command is counted backwards (count_r, count_l).
TEST(WheeledRobot, EncodersCountWithTheCommandedSign) {
  robot::MotorModel m;
  m.dead_band_left = m.dead_band_right = 0;
  robot::Robot bot(robot::Geometry{}, m, {}, 1);
  bot.advance(0.2, 0.2, 0.5, false);  // up to speed
  const long before = bot.count_right();
  EXPECT_GT(before, 0);
  bot.advance(-0.05, -0.05, 0.02, false);  // 20 ms of reverse command: the wheel still rolls forward
  EXPECT_GT(bot.wheels().right, 0.0);
  EXPECT_LT(bot.count_right(), before);
  EXPECT_GT(bot.miscounted_pulses(), 0);
}

// The program's sums and differences converge to the integral and derivative as dt -> 0.
TEST(WheeledRobot, DiscreteControllersApproachTheirContinuousForms) {
  for (long dt : {10L, 1L}) {
    robot::HeadingPID pid(0.0, 1.0, 1.0, std::sin(0.0));
    robot::SpeedPI pi{0.0, 1.0};
    double worst_d = 0, t = 0;
    for (long k = 1; k * dt <= 3000; ++k) {
      t = k * dt / 1000.0;
      pid.update(std::sin(t), dt);
      pi.update(std::cos(t), 0.0, dt);
      worst_d = std::max(worst_d, std::abs(pid.ed - std::cos(t)));
    }
    const double h = dt / 1000.0;
    EXPECT_LT(worst_d, 0.6 * h) << dt;                          // backward difference: |e''| h/2
    // Right-end sums: error h/2·|f(0) - f(T)| + O(h²) <= h for |f| <= 1.
    EXPECT_NEAR(pid.ei, 1.0 - std::cos(t), h) << dt;
    EXPECT_NEAR(pi.integral, std::sin(t), h) << dt;
  }
  robot::HeadingPID first(30, 0, 45, 0.1);
  EXPECT_TRUE(std::isnan(first.update(0.1, 0)));  // the program's first pass: 0/0
}

TEST(WheeledRobot, TimeAxisGainsPlaceTheRequestedPoles) {
  const robot::TimeAxisController c = robot::TimeAxisController::with_poles(20.0, 4.0);
  const Eigen::VectorXcd r = ctl::roots((Eigen::VectorXd(4) << 1.0, c.k2, c.k1, c.k0).finished());
  int near_20 = 0, near_4 = 0;
  for (Eigen::Index k = 0; k < r.size(); ++k) {
    near_20 += std::abs(r(k) + 20.0) < 1e-5;
    near_4 += std::abs(r(k) + 4.0) < 1e-9;
  }
  EXPECT_EQ(near_20, 2);
  EXPECT_EQ(near_4, 1);
}

// The ideal wheel: z² + (Kp + Ki h - 1) z - Kp (and 0), closed form; with the lag all inside.
TEST(WheeledRobot, SpeedLoopPolesAsTheProgramRunsIt) {
  const double kp = 2.0, ki = 8.0, h = 0.017;
  const Eigen::VectorXcd ideal = robot::speed_loop_poles(kp, ki, h, 0.0);
  const double b = kp + ki * h - 1.0, disc = std::sqrt(b * b + 4 * kp);
  const double want[] = {0.0, (-b + disc) / 2, (-b - disc) / 2};
  for (double w : want) {
    double best = 1e9;
    for (Eigen::Index k = 0; k < 3; ++k) best = std::min(best, std::abs(ideal(k) - w));
    EXPECT_LT(best, 1e-12) << w;
  }
  EXPECT_GT(ideal.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_LT(robot::speed_loop_poles(kp, ki, h, 0.05).cwiseAbs().maxCoeff(), 1.0);
}

TEST(WheeledRobot, LaneChangeMeetsItsConditions) {
  const robot::LaneChange lc;
  const robot::LanePath p = robot::optimal_lane_change(lc);
  EXPECT_EQ(p.status, "solved");
  const Eigen::Index n = p.x.size() - 1;
  EXPECT_NEAR(p.y(n), lc.offset, 1e-8);
  EXPECT_NEAR(p.theta(n), 0.0, 1e-8);
  EXPECT_NEAR(p.x(n) - p.x(0), lc.length, 1e-12);
  EXPECT_LE(p.kappa.cwiseAbs().maxCoeff(), p.kappa_bound * (1 + 1e-6));
  EXPECT_DOUBLE_EQ(p.kappa_bound, 2.0 * (0.15 / 0.1 - 1.0) / 0.118);
  // The bound acts: the cubic through the same end conditions needs more curvature, and the optimum rides the bound.
  EXPECT_GT(p.cubic_max_kappa, p.kappa_bound);
  EXPECT_GT(p.kappa.cwiseAbs().maxCoeff(), 0.999 * p.kappa_bound);
  // The path is a path: y(x) integrates tan θ (trapezoidal, to the grid's accuracy).
  double y = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) y += (p.x(k + 1) - p.x(k)) * (std::tan(p.theta(k)) + std::tan(p.theta(k + 1))) / 2;
  EXPECT_NEAR(y, lc.offset, 2e-4);
  // Symmetric manoeuvre: κ antisymmetric about the middle.
  EXPECT_NEAR(p.kappa(0), -p.kappa(n), 1e-3 * p.kappa_bound);
  EXPECT_THROW(robot::optimal_lane_change(robot::LaneChange{0.1, 0.22, 0.3, 0.1, 0.1, 0.15}), ctl::ValueError);
}

// 12-3 and 図 12-6: ① keeps an offset on the robot, ② removes it with an overshoot, the ideal model
// converges under ①.
TEST(WheeledRobot, ExperimentsShowTheLecturesStory) {
  const auto& j = case_study();
  EXPECT_GT(std::abs(num(j["exp1"]["seen"]["final_error"])), 0.005);
  EXPECT_TRUE(std::isnan(num(j["exp1"]["seen"]["settling_distance"])));
  EXPECT_LT(std::abs(num(j["exp2"]["seen"]["final_error"])), 0.002);
  EXPECT_GT(num(j["exp2"]["seen"]["overshoot"]), 0.005);
  EXPECT_LT(num(j["exp2"]["seen"]["settling_distance"]), 2.0);
  EXPECT_LT(std::abs(num(j["ideal_exp1"]["final_error"])), 1e-4);
  EXPECT_LT(num(j["ideal_exp1"]["settling_distance"]), 1.0);
  EXPECT_EQ(num(j["ideal_exp1"]["odometry_error"]), 0.0);
  for (const char* run : {"exp1", "exp2", "ideal_exp1", "nonlinear", "optimal"})
    for (const char* key : {"final_error", "overshoot", "settling_distance", "odometry_error"})
      EXPECT_TRUE(j[run].contains(key)) << run << "." << key;
  EXPECT_EQ(num(j["exp1"]["nan_passes"]), 1.0);  // the first pass, dt = 0
  EXPECT_GT(num(j["ideal_motor_speed_chatter"]), 0.05);
}

TEST(WheeledRobot, PdPolesAreTheRootsOf12_14) {
  const auto& j = case_study();
  const auto poles = ctl_test::cvec(j["pd_poles"]);
  ASSERT_EQ(poles.size(), 2u);
  const double v1 = 0.1, kp = 30, kd = 45, b = v1 * kd, c = v1 * kp;  // s² + b s + c
  const double r1 = (-b + std::sqrt(b * b - 4 * c)) / 2, r2 = (-b - std::sqrt(b * b - 4 * c)) / 2;
  const double got_hi = std::max(poles[0].real(), poles[1].real()), got_lo = std::min(poles[0].real(), poles[1].real());
  EXPECT_NEAR(got_hi, r1, 1e-12);
  EXPECT_NEAR(got_lo, r2, 1e-12);
  for (const auto& p : ctl_test::cvec(j["pd_poles_kd0"])) {
    EXPECT_NEAR(p.real(), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(p.imag()), std::sqrt(c), 1e-12);
  }
}

TEST(WheeledRobot, NonlinearLawBeatsPidInTheSteadyState) {
  const auto& j = case_study();
  EXPECT_LT(num(j["nonlinear"]["seen"]["lateral_std"]), num(j["exp2"]["seen"]["lateral_std"]));
  EXPECT_LT(num(j["nonlinear"]["seen"]["overshoot"]), num(j["exp2"]["seen"]["overshoot"]));
  EXPECT_LT(std::abs(num(j["optimal"]["seen"]["final_error"])), 0.002);
  EXPECT_LT(num(j["optimal"]["seen"]["overshoot"]), 0.005);
}

TEST(WheeledRobot, LinearModelUnderestimatesTheHeading) {
  const auto& j = case_study();
  EXPECT_GT(num(j["linear_vs_nonlinear"]["nonlinear_max_theta_deg"]), num(j["linear_vs_nonlinear"]["linear_max_theta_deg"]));
  EXPECT_GT(num(j["linear_vs_nonlinear"]["nonlinear_max_theta_deg"]), 30.0);  // assumption 2 fails
}

// Appendix E: no printing makes the passes short, pulses are lost and the odometry drifts.
TEST(WheeledRobot, ShortLoopsLosePulsesAndDrift) {
  const auto& j = case_study();
  EXPECT_EQ(num(j["odometry"]["printed"]["dropped_pulses"]), 0.0);
  EXPECT_GT(num(j["odometry"]["fast"]["dropped_pulses"]), 0.0);
  EXPECT_GT(num(j["odometry"]["fast"]["odometry_error"]), 10 * num(j["odometry"]["printed"]["odometry_error"]));
  EXPECT_GT(num(j["odometry"]["slow"]["mean_dt_ms"]), 2 * num(j["odometry"]["printed"]["mean_dt_ms"]));
}

TEST(Chapter12, ReportsTheLecturesExamples) {
  const nlohmann::json j = ctl_test::run_json("ch12_mobile_robot");
  EXPECT_LT(num(j["arc_rk4_difference"]), 1e-10);
  EXPECT_NEAR(num(j["v_right"]), 0.1 + 0.5 * 0.118 / 2, 1e-15);
  EXPECT_LT(num(j["derivative_error"]), 0.017 * 0.1);
  EXPECT_GT(std::abs(num(j["exp1_final_error"])), 0.005);
  EXPECT_LT(std::abs(num(j["exp2_final_error"])), 0.002);
  const auto pid = j["pid_polynomial"];
  ASSERT_EQ(pid.size(), 4u);
  EXPECT_NEAR(num(pid[1]), 4.5, 1e-15);
  EXPECT_NEAR(num(pid[2]), 3.0, 1e-15);
  EXPECT_NEAR(num(pid[3]), 1.0, 1e-15);
  EXPECT_LT(num(j["nonlinear_lateral_std"]), num(j["pid_lateral_std"]));
}

}  // namespace
