// Chapter 12: trajectory control of a mobile robot (12. ロボットの軌道制御の例). The unicycle model
// (12-1)-(12-5), the PI speed loop (12-7) and the PID heading loop (12-8)-(12-10) in the discrete
// form of the robot's program, the experiments ① and ② (12-3), the linear analysis (12-11)-(12-14)
// with the linear-versus-nonlinear comparison (図 12-7, 12-8), and the nonlinear law of 12-5. The
// robot, its program and the odometry in full are the case study case_wheeled_robot.
#include <ctl/ctl.hpp>

#include <cmath>

#include "chapter_tools.hpp"
#include "wheeled_robot/controllers.hpp"
#include "wheeled_robot/experiment.hpp"
#include "wheeled_robot/lecture_sections.hpp"
#include "wheeled_robot/robot.hpp"

using program::Report;
using robot::mm;

namespace {

void model_section(Report& r) {
  r.section("12-1", {"The robot's motion model", "ロボットの運動モデル"});
  r.text({"dx/dt = v1 cos θ (12-3), dy/dt = v1 sin θ (12-4), dθ/dt = v2 (12-5). At constant v1, v2 the robot drives an arc of "
          "radius v1/v2; the closed form against fourth-order Runge-Kutta (1000 steps) for v1 = 0.1 m/s, v2 = 0.5 rad/s, 10 s:",
          "dx/dt = v1 cos θ (12-3)、dy/dt = v1 sin θ (12-4)、dθ/dt = v2 (12-5)。v1, v2 が一定なら半径 v1/v2 の円弧を走る。"
          "v1 = 0.1 m/s、v2 = 0.5 rad/s、10 s の閉じた式と 4 次 Runge-Kutta (1000 ステップ) の比較:"});
  const double v1 = 0.1, v2 = 0.5, T = 10.0;
  const robot::Pose arc = robot::unicycle_arc({}, v1, v2, T);
  const ctl::Trajectory rk = ctl::rk4(
      [&](double, const Eigen::VectorXd& s) {
        Eigen::VectorXd ds(3);
        ds << v1 * std::cos(s(2)), v1 * std::sin(s(2)), v2;
        return ds;
      },
      Eigen::VectorXd::Zero(3), 0.0, T, 1000);
  const Eigen::Index n = rk.t.size() - 1;
  r.vector("arc_pose", {"(x, y, θ) at 10 s, closed form", "10 s 後の (x, y, θ) 閉じた式"},
           ctl::vec({arc.x, arc.y, arc.theta}));
  r.value("arc_rk4_difference", {"largest difference from RK4", "RK4 との差の最大"},
          std::max({std::abs(rk.x(n, 0) - arc.x), std::abs(rk.x(n, 1) - arc.y), std::abs(rk.x(n, 2) - arc.theta)}));
  const robot::WheelSpeeds w = robot::wheel_speeds(v1, v2, 0.118);
  r.text({"Left and right wheel speeds (d = 0.118 m): v_r = v1 + v2 d/2, v_l = v1 - v2 d/2 (from (D-11), (D-13)):",
          "左右の車輪速度 (d = 0.118 m): v_r = v1 + v2 d/2、v_l = v1 - v2 d/2 ((D-11), (D-13) より):"});
  r.value("v_right", "v_r", w.right, "m/s");
  r.value("v_left", "v_l", w.left, "m/s");
}

void control_section(Report& r) {
  r.section("12-2", {"PI speed control and PID heading control", "並進速度の PI 制御と旋回角速度の PID 制御"});
  r.text({"The robot's program computes the integral as a sum and the derivative as a difference over the pass dt (appendix E). "
          "For e(t) = 0.1 e^(-t) sampled every 17 ms over 5 s, the discrete forms against the exact integral and derivative:",
          "ロボットのプログラムは積分を和、微分を周期 dt の差分で計算する (付録 E)。e(t) = 0.1 e^(-t) を 17 ms ごとに 5 s 間"
          "サンプルしたときの離散形と厳密な積分・微分の比較:"});
  robot::HeadingPID p(0.0, 1.0, 1.0, 0.1);  // u2 = ei + ed: the integral and the derivative
  const long dt = 17;
  double max_derivative_error = 0.0, t = 0.0;
  for (int k = 1; k <= 5000 / dt; ++k) {
    t = k * dt / 1000.0;
    p.update(0.1 * std::exp(-t), dt);
    max_derivative_error = std::max(max_derivative_error, std::abs(p.ed - (-0.1 * std::exp(-t))));
  }
  const double integral_error = std::abs(p.ei - 0.1 * (1.0 - std::exp(-t)));
  r.value("derivative_error", {"largest |ed - de/dt|", "|ed - de/dt| の最大"}, max_derivative_error, "m/s");
  r.value("integral_error", {"|ei - ∫e dt| at 5 s", "5 s での |ei - ∫e dt|"}, integral_error, "m s");
  r.conclusion({"Both are first order in dt: the backward difference lags by dt/2, the sum (taken at the end of each pass) by dt/2.",
                "どちらも dt の 1 次の誤差: 後退差分も和も dt/2 の遅れに相当する。"});
}

void experiment_section(Report& r) {
  r.section("12-3", {"Experimental results (simulated robot)", "実験結果と考察 (ロボットのシミュレーション)"});
  const robot::RunResult run1 = robot::run_experiment(robot::experiment(1)), run2 = robot::run_experiment(robot::experiment(2));
  r.text({"Kp = 2.0, Ki = 8.0; ① kp = 30, ki = 0, kd = 45, ② kp = 30, ki = 10, kd = 45; the robot with motor lag and dead bands "
          "(case_wheeled_robot has the model, the odometry and the other runs). Lateral error in the odometry at the stop:",
          "Kp = 2.0, Ki = 8.0。① kp = 30, ki = 0, kd = 45、② kp = 30, ki = 10, kd = 45。モータの遅れと不感帯のあるロボット"
          "(モデル、オドメトリ、他の走行は case_wheeled_robot)。停止時のオドメトリ上の偏差:"});
  r.value("exp1_final_error", {"① y_r - y", "① y_r - y"}, run1.seen.final_error, "m");
  r.value("exp2_final_error", {"② y_r - y", "② y_r - y"}, run2.seen.final_error, "m");
  r.value("exp2_overshoot", {"② overshoot", "② 行き過ぎ"}, run2.seen.overshoot, "m");
  r.conclusion({"① keeps an offset of " + mm(std::abs(run1.seen.final_error)) + "; ② removes it after overshooting by " + mm(run2.seen.overshoot) + ".",
                "① は " + mm(std::abs(run1.seen.final_error)) + " の定常偏差が残り、② は " + mm(run2.seen.overshoot) + " 行き過ぎた後に偏差がなくなる。"});
}

void nonlinear_section(Report& r) {
  r.section("12-5", {"Nonlinear control", "非線形制御"});
  r.text({"With x as the time axis, y'' = v2/(v1 cos³θ); v2 = w v1 cos³θ with w = k1 e + k2 e' + k0 ∫e dx (poles -20, -20, -4 "
          "per metre) makes the error dynamics linear in x (chapter 11's exact linearization). On the same robot as ②:",
          "x を時間軸にとると y'' = v2/(v1 cos³θ)。v2 = w v1 cos³θ、w = k1 e + k2 e' + k0 ∫e dx (極 -20, -20, -4 [1/m]) で誤差の"
          "動特性が x について線形になる (第 11 章の厳密な線形化)。② と同じロボットで:"});
  robot::ExperimentConfig c = robot::experiment(2);
  c.steering = robot::Steering::time_axis;
  const robot::RunResult nl = robot::run_experiment(c), p = robot::run_experiment(robot::experiment(2));
  r.value("nonlinear_overshoot", {"overshoot", "行き過ぎ"}, nl.seen.overshoot, "m");
  r.value("nonlinear_lateral_std",
          {"steady variation (std of e, x >= 1.2 m), nonlinear", "定常の変動 (e の標準偏差, x >= 1.2 m) 非線形"},
          nl.seen.lateral_std, "m");
  r.value("pid_lateral_std", {"the same with PID ②", "PID ② の場合"}, p.seen.lateral_std, "m");
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch12_mobile_robot",
      {"Trajectory control of a mobile robot", "ロボットの軌道制御の例"},
      "12-1 .. 12-5",
      {{"arc_pose, arc_rk4_difference", "12-1: the arc (x, y, θ) at 10 s and its RK4 check"},
       {"v_right, v_left", "wheel speeds for v1 = 0.1, v2 = 0.5"},
       {"derivative_error, integral_error", "12-2: discrete forms against the exact ones"},
       {"exp1_final_error, exp2_final_error, exp2_overshoot", "12-3: the experiments on the simulated robot [m]"},
       {"pd_polynomial, pd_poles, pd_poles_kd0, pid_polynomial, pid_poles", "12-4: (12-14)"},
       {"linear_vs_nonlinear", "12-4: ② on (12-12) and on (12-3)-(12-5)"},
       {"speed_loop_poles_ideal, speed_loop_poles_lag", "the program's speed loop as a discrete system"},
       {"nonlinear_overshoot, nonlinear_lateral_std, pid_lateral_std", "12-5 [m]"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("12", {"Trajectory control of a mobile robot", "ロボットの軌道制御の例"});
    model_section(r);
    control_section(r);
    experiment_section(r);
    robot::linear_analysis_section(r, 0.1, 0.017);
    nonlinear_section(r);
  });
}
