#include "lecture_sections.hpp"

#include <cmath>

#include "chapter_tools.hpp"
#include "lecture_model.hpp"

using chapter::sig;
using chapter::to_vector;
using program::Report;

namespace robot {

std::string mm(double metres) { return std::isnan(metres) ? "-" : program::format_number(sig(metres * 1000.0, 3)) + " mm"; }
std::string metres(const Report& r, double x) {
  return std::isnan(x) ? r.tr({"never", "整定しない"}) : program::format_number(sig(x, 3)) + " m";
}

program::Axes xy_axes(const Report& r) {
  return program::Axes{r.tr({"Trajectories (true pose) and the target y_r", "軌道 (真の位置) と目標 y_r"}), "x [m]", "y [m]",
                   false, false, false, {}, {}, {}, {}};
}
void add_xy(program::Axes& ax, const std::string& label, const robot::Trace& t) {
  ax.plot(label, to_vector(t.x), to_vector(t.y));
}

void linear_analysis_section(Report& r, double v1, double h) {
  r.section("12-4", {"Linear analysis of the trajectory control", "軌道制御の理論的な考察"});
  const Eigen::VectorXd pd = robot::tracking_polynomial(30.0, 0.0, 45.0, v1);
  r.polynomial("pd_polynomial",
               {"(12-14) characteristic polynomial, kp = 30, kd = 45, v1 = 0.1", "(12-14) 特性多項式 kp = 30, kd = 45, v1 = 0.1"},
               pd);
  r.complex_vector("pd_poles", {"its poles", "その極"}, ctl::roots(pd));
  r.conclusion({"v1 > 0: stable exactly when kp, kd > 0 (both coefficients positive).", "v1 > 0 のとき kp, kd > 0 が安定の必要十分条件。"});
  r.complex_vector("pd_poles_kd0",
                   {"kd = 0: poles ±j√(v1 kp) — a sustained oscillation", "kd = 0: 極 ±j√(v1 kp) — 持続振動"},
                   ctl::roots(robot::tracking_polynomial(30.0, 0.0, 0.0, v1)));
  const Eigen::VectorXd pid = robot::tracking_polynomial(30.0, 10.0, 45.0, v1);
  r.polynomial("pid_polynomial", {"with ki = 10 (②)", "ki = 10 (②)"}, pid);
  r.complex_vector("pid_poles", {"its poles", "その極"}, ctl::roots(pid));
  const robot::Trace lin = robot::simulate_lecture_model(30.0, 10.0, 45.0, v1, 0.1, 2.0, true);
  const robot::Trace non = robot::simulate_lecture_model(30.0, 10.0, 45.0, v1, 0.1, 2.0, false);
  const RunMetrics ml = robot::measure(lin, {}, 2.0), mn = robot::measure(non, {}, 2.0);
  r.table({"②", r.tr({"linear model (12-12), fig. 12-7", "線形モデル (12-12) 図 12-7"}), r.tr({"nonlinear (12-3)-(12-5), fig. 12-8", "非線形モデル 図 12-8"})},
          {{"max |θ| [deg]", program::format_number(sig(ml.max_theta_deg, 3)), program::format_number(sig(mn.max_theta_deg, 3))},
           {r.tr({"overshoot", "行き過ぎ"}), mm(ml.overshoot), mm(mn.overshoot)},
           {r.tr({"settles at x", "整定距離"}), metres(r, ml.settling_distance), metres(r, mn.settling_distance)}});
  r.json("/linear_vs_nonlinear/linear_max_theta_deg", ml.max_theta_deg);
  r.json("/linear_vs_nonlinear/nonlinear_max_theta_deg", mn.max_theta_deg);
  r.json("/linear_vs_nonlinear/linear_overshoot", ml.overshoot);
  r.json("/linear_vs_nonlinear/nonlinear_overshoot", mn.overshoot);
  r.conclusion({"Assumption 2 (θ small) fails: θ passes " + program::format_number(sig(mn.max_theta_deg, 2)) + "° in the nonlinear model.",
                "仮定 2 (θ が小さい) は成り立たない: 非線形モデルで θ は " + program::format_number(sig(mn.max_theta_deg, 2)) + "° に達する。"});
  r.text({"The speed loop (12-7) as the program runs it, per pass of h = " + program::format_number(h * 1000.0, 3) +
              " ms, v1 the mean wheel speed of the previous pass:",
          "プログラムの速度ループ (12-7) を周期 h = " + program::format_number(h * 1000.0, 3) + " ms の離散系として (v1 は前の周回の平均速度):"});
  const Eigen::VectorXcd ideal = robot::speed_loop_poles(2.0, 8.0, h, 0.0), lag = robot::speed_loop_poles(2.0, 8.0, h, 0.05);
  r.complex_vector("speed_loop_poles_ideal", {"poles, ideal motor (z² + (Kp + Ki h - 1) z - Kp and 0)", "極 (理想モータ)"},
                   ideal);
  r.complex_vector("speed_loop_poles_lag", {"poles, motor lag 0.05 s", "極 (モータ遅れ 0.05 s)"}, lag);
  r.conclusion({"|z| = " + program::format_number(ideal.cwiseAbs().maxCoeff(), 3) + " > 1 without the lag (unstable for any h: the product of the "
                "roots is -Kp = -2); " + program::format_number(lag.cwiseAbs().maxCoeff(), 3) + " < 1 with it.",
                "遅れなしでは |z| = " + program::format_number(ideal.cwiseAbs().maxCoeff(), 3) + " > 1 (根の積が -Kp = -2 なので h によらず不安定)、"
                "遅れがあれば " + program::format_number(lag.cwiseAbs().maxCoeff(), 3) + " < 1。"});
  if (r.options().plot) {
    program::Axes ax = xy_axes(r);
    add_xy(ax, r.tr({"linear model (fig. 12-7)", "線形モデル (図 12-7)"}), lin);
    add_xy(ax, r.tr({"nonlinear model (fig. 12-8)", "非線形モデル (図 12-8)"}), non);
    ax.hlines.push_back({0.1, "y_r"});
    r.figure(program::Figure{"fig12-7_12-8_linear_vs_nonlinear", r.tr({"② on the linear and the nonlinear model", "線形モデルと非線形モデルでの ②"}), {ax}});
  }
}

}  // namespace robot
