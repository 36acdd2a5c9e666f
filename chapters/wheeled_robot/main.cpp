// Case study: the wheeled mobile robot of chapter 12 and appendices D, E, simulated from the encoder
// counts up. The program of appendix E (odometry, PI speed loop, PID heading loop, stop at x > xd)
// runs at its own varying loop period on a robot with motor lag, dead bands, duty saturation and
// encoders counted with the commanded sign; the lecture's experiments ① and ②, its linear analysis
// (12-11)-(12-14), the nonlinear law of 12-5, a minimum-effort lane change by Ipopt and the
// odometry's drift follow. This is the "experiments, to be added later" of the lecture's chapter 13.
#include <ctl/ctl.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "chapter_tools.hpp"
#include "experiment.hpp"
#include "lane_change.hpp"
#include "lecture_model.hpp"
#include "lecture_sections.hpp"

using chapter::sig;
using chapter::to_vector;
using program::Report;
using program::Text;
using robot::RunMetrics;
using robot::RunResult;
using robot::add_xy;
using robot::metres;
using robot::mm;
using robot::xy_axes;

namespace {

const double kPi = std::acos(-1.0);

// One run as a JSON object (truth, and what the odometry saw) and a table row.
void put_run(Report& r, const std::string& key, const RunResult& run) {
  const std::string k = "/" + key + "/";
  r.json(k + "final_error", run.truth.final_error);
  r.json(k + "overshoot", run.truth.overshoot);
  r.json(k + "settling_distance", run.truth.settling_distance);
  r.json(k + "odometry_error", run.truth.odometry_error);
  r.json(k + "max_theta_deg", run.truth.max_theta_deg);
  r.json(k + "lateral_std", run.truth.lateral_std);
  r.json(k + "seen/final_error", run.seen.final_error);
  r.json(k + "seen/overshoot", run.seen.overshoot);
  r.json(k + "seen/settling_distance", run.seen.settling_distance);
  r.json(k + "seen/lateral_std", run.seen.lateral_std);
  r.json(k + "passes", run.truth.passes);
  r.json(k + "dropped_pulses", run.truth.dropped_pulses);
  r.json(k + "miscounted_pulses", run.truth.miscounted_pulses);
  r.json(k + "nan_passes", run.truth.nan_passes);
}

std::vector<std::string> run_row(const Report& r, const std::string& name, const RunResult& run) {
  const RunMetrics &t = run.truth, &s = run.seen;
  return {name, mm(t.final_error), mm(s.final_error), mm(t.overshoot), metres(r, t.settling_distance),
          program::format_number(sig(t.max_theta_deg, 3)), mm(t.odometry_error), mm(s.lateral_std)};
}

void run_table(Report& r, const std::vector<std::vector<std::string>>& rows) {
  r.table({r.tr({"run", "走行"}), r.tr({"y_r - y (true)", "y_r - y (真値)"}), r.tr({"y_r - y (odometry)", "y_r - y (オドメトリ)"}),
           r.tr({"overshoot", "行き過ぎ"}), r.tr({"settles at x (5 mm)", "整定距離 (5 mm)"}), "max |θ| [deg]",
           r.tr({"odometry error", "オドメトリ誤差"}), r.tr({"std of e, x >= 1.2 m", "定常の e の標準偏差"})},
          rows);
}

void robot_section(Report& r, const robot::ExperimentConfig& c) {
  r.section("E", {"The robot and its program (appendix E)", "付録 E: ロボットとプログラム"});
  r.text({"RoboDesigner RDS-X25: the parameters below are the program's; the motor lag, the dead bands and the loop timing "
          "are not in the text and are this simulation's assumptions (stated with their values).",
          "RoboDesigner RDS-X25。以下のパラメータはプログラムのもの。モータの遅れ、不感帯、ループ周期は本文にないので、"
          "このシミュレーションの仮定として値とともに示す。"});
  r.value("track", {"track d", "タイヤ間距離 d"}, c.geometry.track, "m");
  r.value("wheel_diameter", {"wheel diameter (the program's r)", "タイヤ直径 (プログラムの r)"}, c.geometry.wheel_diameter, "m");
  r.value("distance_per_pulse", {"distance per pulse a = r·π/768", "1 パルスあたりの距離 a = r·π/768"},
          c.geometry.distance_per_pulse(), "m");
  r.text({"Wheel split from (D-11), (D-13): v_r = v1 + v2·d/2, v_l = v1 - v2·d/2 (the text's line `vr = u1 + u2*D-15` is "
          "garbled; see ERRATA.md).",
          "(D-11), (D-13) から v_r = v1 + v2·d/2, v_l = v1 - v2·d/2 (本文の `vr = u1 + u2*D-15` は変換で壊れている。ERRATA.md)。"});
  r.integer("km", {"duty per (m/s) km", "duty と速度の比 km"}, c.motor.km);
  r.integer("max_duty", {"duty limit maxDuty", "duty の上限 maxDuty"}, c.motor.max_duty);
  r.value("motor_time_constant", {"assumed motor lag", "仮定したモータの時定数"}, c.motor.time_constant, "s");
  r.string("", {"assumed dead bands (duty) right / left", "仮定した不感帯 (duty) 右 / 左"},
           std::to_string(c.motor.dead_band_right) + " / " + std::to_string(c.motor.dead_band_left));
  r.value("loop_period_ms",
          {"mean loop period (computation + 5 serial values × 3 ms + jitter)", "平均ループ周期 (計算 + シリアル 5 値 × 3 ms + ゆらぎ)"},
          c.timing.mean_period_ms(), "ms");
}

void experiment_section(Report& r, const RunResult& exp1, const RunResult& exp2, const RunResult& ideal,
                        const RunResult& ideal_motor) {
  r.section("12-3", {"The experiments ① and ② on the simulated robot", "実験結果と考察 (シミュレーション)"});
  r.text({"① kp = 30, ki = 0, kd = 45 and ② kp = 30, ki = 10, kd = 45; Kp = 2.0, Ki = 8.0; vd = 0.1 m/s, y_r = 0.1 m, stop at "
          "x > 2.0 m. 'ideal ①' is the lecture's own simulation (図 12-6): the unicycle (12-3)-(12-5) from rest, v1 from the PI loop (12-7) on wheels with a 0.05 s lag, exact states, continuous-time laws.",
          "① kp = 30, ki = 0, kd = 45、② kp = 30, ki = 10, kd = 45。Kp = 2.0, Ki = 8.0、vd = 0.1 m/s、y_r = 0.1 m、x > 2.0 m で停止。"
          "「理想 ①」は講義のシミュレーション (図 12-6): 静止から運動モデル (12-3)-(12-5)、v1 は PI 速度ループ (12-7) (車輪の遅れ 0.05 s)、状態は正確に既知、連続時間の制御則。"});
  run_table(r, {run_row(r, r.tr({"① PD, robot", "① PD 実機モデル"}), exp1), run_row(r, r.tr({"② PID, robot", "② PID 実機モデル"}), exp2),
                run_row(r, r.tr({"① PD, ideal model", "① PD 理想モデル"}), ideal)});
  put_run(r, "exp1", exp1);
  put_run(r, "exp2", exp2);
  put_run(r, "ideal_exp1", ideal);
  r.conclusion({"① leaves a steady offset (" + mm(exp1.seen.final_error) + " in the odometry: the dead bands differ, and a PD law needs "
                "a standing error to hold the turn that balances them); ② removes it (" + mm(exp2.seen.final_error) + ") with an overshoot of " +
                mm(exp2.seen.overshoot) + "; the ideal model converges under ①, as 図 12-6 says.",
                "① は定常偏差が残る (オドメトリで " + mm(exp1.seen.final_error) + "。左右の不感帯の差を打ち消す旋回を PD 則で保つには偏差が必要)。"
                "② は行き過ぎ " + mm(exp2.seen.overshoot) + " の後に偏差を除く (" + mm(exp2.seen.final_error) + ")。理想モデルでは ① でも収束する (図 12-6)。"});
  r.conclusion({"The first pass of the program has dt = 0 (time_old is set just before loop() starts): ed = 0/0 is NaN, motorDrive "
                "sees neither v > 0 nor v < 0 and stops both motors, and count_r/count_l count nothing for that pass.",
                "プログラムの最初の周回は dt = 0 (loop() 直前に time_old を設定): ed = 0/0 が NaN になり、motorDrive は v > 0 も v < 0 も"
                "成り立たずモータを止め、その間のパルスは数えられない。"});
  r.value("ideal_motor_speed_chatter",
          {"the program on ideal motors (no lag): mean |v1 - vd| of the speed loop", "遅れのない理想モータでのプログラム: 速度ループの |v1 - vd| の平均"},
          [&] { double s = 0.0; for (double v : ideal_motor.trace.v1) s += std::abs(v - 0.1); return s / static_cast<double>(ideal_motor.trace.v1.size()); }(),
          "m/s");
  r.conclusion({"With motors that follow the command at once the PI speed loop chatters between the duty limits: see the speed-loop "
                "poles in 12-4. The motor lag is what keeps the program's speed loop stable.",
                "指令に即座に従うモータでは PI 速度ループは duty の上下限の間で振動する (12-4 の速度ループの極)。プログラムの速度ループを"
                "安定にしているのはモータの遅れである。"});
  if (r.options().plot) {
    program::Axes ax = xy_axes(r);
    add_xy(ax, "① PD", exp1.trace);
    add_xy(ax, "② PID", exp2.trace);
    add_xy(ax, r.tr({"① ideal model (fig. 12-6)", "① 理想モデル (図 12-6)"}), ideal.trace);
    ax.hlines.push_back({0.1, "y_r"});
    program::Axes err = program::time_axes(r.tr({"Lateral error y_r - y (true pose)", "横方向の偏差 y_r - y (真の位置)"}), "e [m]");
    for (const auto& [label, run] : {std::pair{"① PD", &exp1}, {"② PID", &exp2}}) {
      std::vector<double> e;
      for (double y : run->trace.y) e.push_back(0.1 - y);
      err.plot(label, to_vector(run->trace.t), to_vector(e));
    }
    program::Axes e = program::time_axes(r.tr({"Inputs of ②", "② の入力"}), "u");
    e.plot("u1 [m/s]", to_vector(exp2.trace.t), to_vector(exp2.trace.u1));
    e.plot("u2 [rad/s]", to_vector(exp2.trace.t), to_vector(exp2.trace.u2));
    r.figure(program::Figure{"fig12-4_experiments", r.tr({"Experiments ① and ② (simulated robot)", "実験 ①, ② (ロボットのシミュレーション)"}), {ax, err, e}});
  }
}

void nonlinear_section(Report& r, const RunResult& pid, const RunResult& nl, const robot::TimeAxisController& c) {
  r.section("12-5", {"Nonlinear control with x as the time axis", "非線形制御 (時間軸状態制御形)"});
  r.text({"With x as the new time axis, y' = tan θ and y'' = v2/(v1 cos³θ): the input v2 = w·v1·cos³θ makes y'' = w exactly "
          "(the exact linearization of chapter 11), and w = y_r'' + k1 e + k2 e' + k0 ∫e dx places the error poles in x "
          "(per metre) — independent of the speed. The integral runs only within 2 cm of the path.",
          "x を新しい時間軸にとると y' = tan θ、y'' = v2/(v1 cos³θ)。v2 = w·v1·cos³θ で y'' = w (第 11 章の厳密な線形化)。"
          "w = y_r'' + k1 e + k2 e' + k0 ∫e dx で誤差の極を x 軸 (1/m) 上に置く。速度によらない。積分は経路から 2 cm 以内でのみ行う。"});
  r.value("/nonlinear_gains/k0", "k0", c.k0, "1/m³");
  r.value("/nonlinear_gains/k1", "k1", c.k1, "1/m²");
  r.value("/nonlinear_gains/k2", "k2", c.k2, "1/m");
  run_table(r, {run_row(r, r.tr({"② PID", "② PID"}), pid), run_row(r, r.tr({"nonlinear", "非線形制御"}), nl)});
  put_run(r, "nonlinear", nl);
  r.conclusion({"Steady lateral variation (odometry, x >= 1.2 m): PID " + mm(pid.seen.lateral_std) + ", nonlinear " + mm(nl.seen.lateral_std) +
                "; overshoot " + mm(pid.seen.overshoot) + " against " + mm(nl.seen.overshoot) + ".",
                "定常状態での変動 (オドメトリ, x >= 1.2 m): PID " + mm(pid.seen.lateral_std) + "、非線形 " + mm(nl.seen.lateral_std) +
                "。行き過ぎ " + mm(pid.seen.overshoot) + " 対 " + mm(nl.seen.overshoot) + "。"});
  if (r.options().plot) {
    program::Axes ax = xy_axes(r);
    add_xy(ax, "② PID", pid.trace);
    add_xy(ax, r.tr({"nonlinear (12-5)", "非線形制御 (12-5)"}), nl.trace);
    ax.hlines.push_back({0.1, "y_r"});
    program::Axes e = program::Axes{r.tr({"Lateral error (odometry)", "横方向の偏差 (オドメトリ)"}), "x [m]", "y_r - y [m]", false, false, false, {}, {}, {}, {}};
    for (const auto* run : {&pid, &nl}) {
      std::vector<double> err;
      for (double y : run->trace.y_odo) err.push_back(0.1 - y);
      e.plot(run == &pid ? "PID" : r.tr({"nonlinear", "非線形"}), to_vector(run->trace.x_odo), to_vector(err));
    }
    r.figure(program::Figure{"fig12-9_nonlinear", r.tr({"PID and the nonlinear law on the robot", "PID と非線形制御"}), {ax, e}});
  }
}

void lane_section(Report& r, const robot::LaneChange& lc, const robot::LanePath& path, const RunResult& run) {
  r.section("12-5'", {"Minimum-effort lane change (Ipopt)", "最小努力のレーンチェンジ (Ipopt)"});
  r.text({"Minimise ∫ κ² ds over y: 0 → " + program::format_number(lc.offset) + " m in " + program::format_number(lc.length) +
              " m of x with θ(end) = 0, both wheels within [" + program::format_number(lc.v_min) + ", " + program::format_number(lc.v_max) +
              "] m/s at v1 = " + program::format_number(lc.v1) + " m/s (|κ| bounded); Hermite-Simpson collocation, then tracked by the nonlinear law with y_r'' as feed-forward.",
          "y: 0 → " + program::format_number(lc.offset) + " m を x 方向 " + program::format_number(lc.length) + " m で、θ(終端) = 0、左右の車輪速度を [" +
              program::format_number(lc.v_min) + ", " + program::format_number(lc.v_max) + "] m/s に保って ∫ κ² ds を最小化 (Hermite-Simpson 選点法)。"
              "y_r'' をフィードフォワードとして非線形制御で追従する。"});
  r.string("/lane_change/status", {"Ipopt", "Ipopt"},
           path.status + ", " + std::to_string(path.iterations) + " iterations");
  r.value("/lane_change/kappa_bound", {"curvature bound from the wheel speeds", "車輪速度から決まる曲率の上限"}, path.kappa_bound,
          "1/m");
  r.value("/lane_change/max_kappa", {"largest |κ| on the optimal path", "最適経路の最大 |κ|"},
          path.kappa.cwiseAbs().maxCoeff(), "1/m");
  r.value("/lane_change/cost", {"effort ∫ κ² ds, optimal", "∫ κ² ds (最適)"}, path.cost, "1/m");
  r.value("/lane_change/cubic_cost", {"effort of the cubic y = offset(3ξ² - 2ξ³)", "3 次式 y = offset(3ξ² - 2ξ³) の場合"},
          path.cubic_cost, "1/m");
  r.value("/lane_change/cubic_max_kappa",
          {"the cubic's largest |κ| (beyond the bound: the wheels could not drive it)", "3 次式の最大 |κ| (上限を超え、車輪では走れない)"},
          path.cubic_max_kappa, "1/m");
  run_table(r, {run_row(r, r.tr({"optimal path, nonlinear law", "最適経路 + 非線形制御"}), run)});
  put_run(r, "optimal", run);
  if (r.options().plot) {
    program::Axes ax = xy_axes(r);
    ax.plot(r.tr({"optimal path", "最適経路"}), path.x, path.y, "dashed");
    add_xy(ax, r.tr({"robot (true)", "ロボット (真値)"}), run.trace);
    program::Axes k = program::Axes{r.tr({"Curvature of the optimal path", "最適経路の曲率"}), "x [m]", "κ [1/m]", false, false, false, {}, {}, {}, {}};
    k.plot("κ", path.x, path.kappa);
    k.hlines.push_back({path.kappa_bound, "bound"});
    k.hlines.push_back({-path.kappa_bound, ""});
    r.figure(program::Figure{"lane_change", r.tr({"Minimum-effort lane change", "最小努力のレーンチェンジ"}), {ax, k}});
  }
}

void odometry_section(Report& r, const robot::ExperimentConfig& base, const RunResult& exp2) {
  r.section("D", {"Odometry against truth (appendix D)", "付録 D: オドメトリと真の位置"});
  struct Case {
    Text name;
    std::string key;
  };
  robot::ExperimentConfig slow = base, fast = base;
  slow.timing.serial_ms = 45.0;  // three times the printing
  fast.timing.serial = false;    // no printing: 1-3 ms passes, pulses lost
  std::vector<std::vector<std::string>> rows;
  std::vector<RunResult> runs{exp2, robot::run_experiment(slow), robot::run_experiment(fast)};
  const std::vector<Case> cases{{{"② as printed (≈ 17 ms)", "② 通常 (≈ 17 ms)"}, "printed"},
                                {{"more printing (≈ 47 ms)", "送信を増やす (≈ 47 ms)"}, "slow"},
                                {{"no printing (≈ 2 ms)", "送信なし (≈ 2 ms)"}, "fast"}};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const RunResult& run = runs[k];
    double mean_dt = 0.0;
    for (double d : run.trace.dt_ms) mean_dt += d;
    mean_dt /= static_cast<double>(run.trace.dt_ms.size());
    rows.push_back({r.tr(cases[k].name), program::format_number(sig(mean_dt, 3)), mm(run.truth.odometry_error), std::to_string(run.truth.dropped_pulses),
                    std::to_string(run.truth.miscounted_pulses), mm(run.truth.final_error)});
    const std::string key = "/odometry/" + cases[k].key + "/";
    r.json(key + "mean_dt_ms", mean_dt);
    r.json(key + "odometry_error", run.truth.odometry_error);
    r.json(key + "dropped_pulses", run.truth.dropped_pulses);
    r.json(key + "miscounted_pulses", run.truth.miscounted_pulses);
  }
  r.table({r.tr({"loop", "ループ"}), "dt [ms]", r.tr({"odometry error", "オドメトリ誤差"}), r.tr({"pulses lost", "読み飛ばし"}),
           r.tr({"counted backwards", "逆向きに数えた"}), r.tr({"true y_r - y", "真の y_r - y"})},
          rows);
  r.conclusion({"A long period coarsens (D-17), (D-18) and the control; a short one loses pulses, and the kd·Δe/dt term on 1-ms passes "
                "turns quantisation into wheel reversals that the interrupt handlers count with the commanded sign — every such pulse "
                "tilts θ (D-15) by 2a/d = " + program::format_number(sig(2 * base.geometry.distance_per_pulse() / base.geometry.track * 180.0 / kPi, 2)) + "°.",
                "周期が長いと (D-17), (D-18) と制御が粗くなり、短いとパルスを読み飛ばす。さらに 1 ms の周回では kd·Δe/dt が量子化を車輪の"
                "反転指令に変え、割り込みは指令の向きで数えるので、その 1 パルスごとに θ (D-15) が 2a/d = " +
                program::format_number(sig(2 * base.geometry.distance_per_pulse() / base.geometry.track * 180.0 / kPi, 2)) + "° ずれる。"});
  if (r.options().plot) {
    program::Axes ax = program::Axes{r.tr({"Odometry (dashed) against truth", "オドメトリ (破線) と真の位置"}), "x [m]", "y [m]", false, false, false, {}, {}, {}, {}};
    for (std::size_t k = 0; k < cases.size(); ++k) {
      ax.plot(r.tr(cases[k].name), to_vector(runs[k].trace.x), to_vector(runs[k].trace.y));
      ax.plot("", to_vector(runs[k].trace.x_odo), to_vector(runs[k].trace.y_odo), "dashed");
    }
    r.figure(program::Figure{"odometry_drift", r.tr({"Odometry and loop period", "オドメトリとループ周期"}), {ax}});
  }
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "case_wheeled_robot",
      {"Case study: the wheeled mobile robot", "事例: 車輪型移動ロボット"},
      "12-1 .. 12-5, appendices D, E",
      {{"exp1, exp2, ideal_exp1, nonlinear, optimal", "runs: final_error, overshoot, settling_distance, odometry_error [m] (true pose), "
                                                      "max_theta_deg, lateral_std, seen/... (odometry pose), passes, dropped/miscounted pulses, nan_passes"},
       {"pd_poles, pid_poles", "poles of (12-14) for kp = 30, kd = 45 (and ki = 10), v1 = 0.1"},
       {"pd_polynomial, pid_polynomial, pd_poles_kd0", "(12-14) characteristic polynomials; kd = 0 poles"},
       {"speed_loop_poles_ideal, speed_loop_poles_lag", "discrete poles of the program's speed loop"},
       {"ideal_motor_speed_chatter", "the program on motors without lag: mean |v1 - vd| of the speed loop [m/s]"},
       {"nonlinear_gains {k0, k1, k2}", "the gains of the nonlinear steering law"},
       {"linear_vs_nonlinear", "② on (12-12) and (12-3)-(12-5): max θ, overshoot"},
       {"lane_change", "status, kappa_bound, max_kappa, cost, cubic_cost"},
       {"odometry", "printed / slow / fast: mean_dt_ms, odometry_error, dropped_pulses, miscounted_pulses"},
       {"track, wheel_diameter, distance_per_pulse, km, max_duty, motor_time_constant, loop_period_ms", "the robot and its program"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("12", {"Case study: the wheeled mobile robot, simulated from the encoder counts up",
                     "事例: 車輪型移動ロボット (エンコーダのカウントからのシミュレーション)"});
    const robot::ExperimentConfig exp1 = robot::experiment(1), exp2 = robot::experiment(2);
    robot::ExperimentConfig ideal_motor = exp1;
    ideal_motor.motor.effects = false;
    robot::ExperimentConfig nonlinear = exp1;
    nonlinear.steering = robot::Steering::time_axis;
    robot_section(r, exp1);
    const RunResult run1 = robot::run_experiment(exp1), run2 = robot::run_experiment(exp2);
    const robot::Trace ideal = robot::simulate_lecture_model(30.0, 0.0, 45.0, exp1.vd, 0.1, exp1.xd, false);
    const RunResult ideal_run{ideal, robot::measure(ideal, {}, exp1.xd), robot::measure(ideal, {}, exp1.xd, true), true};
    experiment_section(r, run1, run2, ideal_run, robot::run_experiment(ideal_motor));
    robot::linear_analysis_section(r, exp1.vd, exp1.timing.mean_period_ms() / 1000.0);
    nonlinear_section(r, run2, robot::run_experiment(nonlinear), nonlinear.nonlinear);
    const robot::LaneChange lc;
    const robot::LanePath path = robot::optimal_lane_change(lc);
    robot::ExperimentConfig optimal = nonlinear;
    optimal.reference = path.reference;
    lane_section(r, lc, path, robot::run_experiment(optimal));
    odometry_section(r, exp2, run2);
  });
}
