#include "lecture_sections.hpp"

#include <cmath>

#include "chapter_tools.hpp"
#include "lecture_model.hpp"

using chapter::sig;
using chapter::to_vector;
using chapter::tr;
using ctl::Report;

namespace robot {

std::string mm(double metres) { return std::isnan(metres) ? "-" : ctl::format_number(sig(metres * 1000.0, 3)) + " mm"; }
std::string metres(const Report& r, double x) {
  return std::isnan(x) ? tr(r, {"never", "整定しない"}) : ctl::format_number(sig(x, 3)) + " m";
}

ctl::Axes xy_axes(const Report& r) {
  return ctl::Axes{tr(r, {"Trajectories (true pose) and the target y_r", "軌道 (真の位置) と目標 y_r"}), "x [m]", "y [m]",
                   false, false, false, {}, {}, {}, {}};
}
void add_xy(ctl::Axes& ax, const std::string& label, const robot::Trace& t) {
  chapter::plot(ax, label, to_vector(t.x), to_vector(t.y));
}

void linear_analysis_section(Report& r, double v1, double h) {
  r.section("12-4", {"Linear analysis of the trajectory control", "軌道制御の理論的な考察"});
  const Eigen::VectorXd pd = robot::tracking_polynomial(30.0, 0.0, 45.0, v1);
  r.polynomial({"(12-14) characteristic polynomial, kp = 30, kd = 45, v1 = 0.1", "(12-14) 特性多項式 kp = 30, kd = 45, v1 = 0.1"}, pd, "pd_polynomial");
  r.complex_vector({"its poles", "その極"}, ctl::roots(pd), "pd_poles");
  r.conclusion({"v1 > 0: stable exactly when kp, kd > 0 (both coefficients positive).", "v1 > 0 のとき kp, kd > 0 が安定の必要十分条件。"});
  r.complex_vector({"kd = 0: poles ±j√(v1 kp) — a sustained oscillation", "kd = 0: 極 ±j√(v1 kp) — 持続振動"},
                   ctl::roots(robot::tracking_polynomial(30.0, 0.0, 0.0, v1)), "pd_poles_kd0");
  const Eigen::VectorXd pid = robot::tracking_polynomial(30.0, 10.0, 45.0, v1);
  r.polynomial({"with ki = 10 (②)", "ki = 10 (②)"}, pid, "pid_polynomial");
  r.complex_vector({"its poles", "その極"}, ctl::roots(pid), "pid_poles");
  const robot::Trace lin = robot::simulate_lecture_model(30.0, 10.0, 45.0, v1, 0.1, 2.0, true);
  const robot::Trace non = robot::simulate_lecture_model(30.0, 10.0, 45.0, v1, 0.1, 2.0, false);
  const RunMetrics ml = robot::measure(lin, {}, 2.0), mn = robot::measure(non, {}, 2.0);
  r.table({"②", tr(r, {"linear model (12-12), fig. 12-7", "線形モデル (12-12) 図 12-7"}), tr(r, {"nonlinear (12-3)-(12-5), fig. 12-8", "非線形モデル 図 12-8"})},
          {{"max |θ| [deg]", ctl::format_number(sig(ml.max_theta_deg, 3)), ctl::format_number(sig(mn.max_theta_deg, 3))},
           {tr(r, {"overshoot", "行き過ぎ"}), mm(ml.overshoot), mm(mn.overshoot)},
           {tr(r, {"settles at x", "整定距離"}), metres(r, ml.settling_distance), metres(r, mn.settling_distance)}});
  r.value("", ml.max_theta_deg, "deg", "/linear_vs_nonlinear/linear_max_theta_deg");
  r.value("", mn.max_theta_deg, "deg", "/linear_vs_nonlinear/nonlinear_max_theta_deg");
  r.value("", ml.overshoot, "m", "/linear_vs_nonlinear/linear_overshoot");
  r.value("", mn.overshoot, "m", "/linear_vs_nonlinear/nonlinear_overshoot");
  r.conclusion({"Assumption 2 (θ small) fails: θ passes " + ctl::format_number(sig(mn.max_theta_deg, 2)) + "° in the nonlinear model.",
                "仮定 2 (θ が小さい) は成り立たない: 非線形モデルで θ は " + ctl::format_number(sig(mn.max_theta_deg, 2)) + "° に達する。"});
  r.text({"The speed loop (12-7) as the program runs it, per pass of h = " + ctl::format_number(h * 1000.0, 3) +
              " ms, v1 the mean wheel speed of the previous pass:",
          "プログラムの速度ループ (12-7) を周期 h = " + ctl::format_number(h * 1000.0, 3) + " ms の離散系として (v1 は前の周回の平均速度):"});
  const Eigen::VectorXcd ideal = robot::speed_loop_poles(2.0, 8.0, h, 0.0), lag = robot::speed_loop_poles(2.0, 8.0, h, 0.05);
  r.complex_vector({"poles, ideal motor (z² + (Kp + Ki h - 1) z - Kp and 0)", "極 (理想モータ)"}, ideal, "speed_loop_poles_ideal");
  r.complex_vector({"poles, motor lag 0.05 s", "極 (モータ遅れ 0.05 s)"}, lag, "speed_loop_poles_lag");
  r.conclusion({"|z| = " + ctl::format_number(ideal.cwiseAbs().maxCoeff(), 3) + " > 1 without the lag (unstable for any h: the product of the "
                "roots is -Kp = -2); " + ctl::format_number(lag.cwiseAbs().maxCoeff(), 3) + " < 1 with it.",
                "遅れなしでは |z| = " + ctl::format_number(ideal.cwiseAbs().maxCoeff(), 3) + " > 1 (根の積が -Kp = -2 なので h によらず不安定)、"
                "遅れがあれば " + ctl::format_number(lag.cwiseAbs().maxCoeff(), 3) + " < 1。"});
  if (r.options().plot) {
    ctl::Axes ax = xy_axes(r);
    add_xy(ax, tr(r, {"linear model (fig. 12-7)", "線形モデル (図 12-7)"}), lin);
    add_xy(ax, tr(r, {"nonlinear model (fig. 12-8)", "非線形モデル (図 12-8)"}), non);
    ax.hlines.push_back({0.1, "y_r"});
    r.figure(ctl::Figure{"fig12-7_12-8_linear_vs_nonlinear", tr(r, {"② on the linear and the nonlinear model", "線形モデルと非線形モデルでの ②"}), {ax}});
  }
}

}  // namespace robot
