// Case study: the quadcopter of 「マルチコプタの運動と制御」基礎のきそ, the whole lecture simulated.
// Model (1)-(13) with the lecture's parameters and inertias computed from the geometry, hover
// equilibrium and linearization (14) onward checked against a numerical Jacobian, the four plant
// transfer functions and the mixer, rate control by P, PI (図A, 図B, the PM design table, Ipopt's
// optimal line) and PID from PM and crossover (the text's Ti tables), the cascade angle and
// altitude loops, the discrete controller at 500 Hz and dead time, and the nonlinear flight.
#include <ctl/ctl.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "attitude.hpp"
#include "chapter_tools.hpp"
#include "design.hpp"
#include "linearization.hpp"
#include "model.hpp"
#include "parameters.hpp"
#include "simulation.hpp"

using program::time_axes;
using ctl::vec;
using program::Report;
using program::Text;
using program::format_number;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

const double kPi = std::acos(-1.0);
const double kDeg = 180 / kPi;

std::string fmt(double x, int digits = 4) { return format_number(x, digits); }

struct Case {
  quad::Parameters p;
  quad::Hover hover;
  quad::Gains k;
  quad::PidDesign rate_pid;   // the PID the lecture settles on (PM 60°, ωc 30 rad/s, Ti = 0.1 s)
  quad::Controllers control;  // the cascade flown in section 8
  std::vector<std::string> corrected;
  std::string measured;  // the flights' figures for the closing note
};

void model_section(Report& r, Case& c) {
  r.section("1", {"Model and parameters (1)-(13), numerical example", "モデルと数値例 (1)-(13)、マルチコプタの数値例（ノミナルモデル）"});
  const quad::Parameters& p = c.p;
  r.text({"Thrust and torque T = C_T ω², Q = C_Q ω² (1); motor with L neglected (2), (3); rigid body (4), (5) in body axes "
          "x forward, y right, z down; attitude by quaternion (7) (Euler angles (6) for output), E from (8)/(10), back by (9)/(11), "
          "position by (13). Sign convention: thrust along -z in (4), but the roll/pitch moments of (5) as printed (as if along +z); "
          "the lecture's mixer and designs follow (5) as printed, and so does the model.",
          "推力・トルク T = C_T ω²、Q = C_Q ω² (1)、L を無視したモータ (2)(3)、機体座標 (x 前、y 右、z 下) の剛体 (4)(5)。"
          "姿勢はクオータニオン (7) で積分し (出力はオイラー角 (6))、E は (8)/(10)、逆変換は (9)/(11)、位置は (13)。"
          "符号: (4) の推力は -z 向き (下向き正)、(5) のロール・ピッチモーメントは印刷どおり (+z 向きとして) 扱う。"
          "講義のミキシングと設計は (5) の印刷どおりの符号に従うので、モデルもそれに従う。"});
  r.value("mass", {"total mass m", "全備重量 m"}, p.mass(), "kg");
  r.value("", {"C_T", "推力係数 C_T"}, p.CT, "N s²/rad²");
  r.value("", {"C_Q", "トルク係数 C_Q"}, p.CQ, "N m s²/rad²");
  r.value("", {"R", "巻線抵抗 R"}, p.R, "Ω");
  r.value("", {"K", "トルク定数 K"}, p.K, "N m/A");
  r.value("", {"J (rotor, not printed)", "J (ロータ、本文になし)"}, p.J, "kg m²");
  r.value("", {"l (motor spacing, not printed)", "l (モータ間隔、本文になし)"}, p.l, "m");
  r.value("electrical_time_constant", {"L/R (electrical time constant, neglected)", "L/R (電気的時定数、無視)"}, p.L / p.R, "s");
  const quad::Heights h = quad::part_heights(p);
  r.text({"Heights of the centers from the center of gravity (z down), solved from the spacings: motor " + fmt(h.motor) + ", frame " +
              fmt(h.frame) + ", battery " + fmt(h.battery) + ", leg " + fmt(h.leg) + " m.",
          "間隔から求めた各部品の重心高さ (z 下向き): モータ " + fmt(h.motor) + "、フレーム " + fmt(h.frame) + "、バッテリー " +
              fmt(h.battery) + "、脚 " + fmt(h.leg) + " m。"});
  const quad::PartInertias nb = quad::part_inertias(p, quad::InertiaModel::notebook);
  const quad::PartInertias cs = quad::part_inertias(p, quad::InertiaModel::consistent);
  const quad::Inertia body_cs = quad::body_inertia(p, quad::InertiaModel::consistent);
  const quad::PrintedInertias pr;
  auto row = [](const std::string& name, const quad::Inertia& a, const quad::Inertia& b) {
    return std::vector<std::string>{name, fmt(a.x, 3), fmt(a.y, 3), fmt(a.z, 3), fmt(b.x, 3), fmt(b.y, 3), fmt(b.z, 3)};
  };
  r.text({"Inertias [kg m²]: printed by the lecture, and computed from the geometry (notebook formulas; the gains use these).",
          "慣性モーメント [kg m²]: 講義の印刷値と、形状からの計算値 (ノートブックの式; ゲインはこちらを使う)。"},
         true);
  const std::string printed = r.tr({" printed", " 印刷値"}), computed = r.tr({" computed", " 計算値"});
  r.table({"", "Ix" + printed, "Iy" + printed, "Iz" + printed, "Ix" + computed, "Iy" + computed, "Iz" + computed},
          {row(r.tr({"motor+propeller", "プロペラとモータ"}), pr.motor, nb.motor), row(r.tr({"leg", "脚"}), pr.leg, nb.leg),
           row(r.tr({"battery", "バッテリー"}), pr.battery, nb.battery),
           row(r.tr({"frame (not printed)", "フレーム (印刷なし)"}), quad::Inertia{NAN, NAN, NAN}, nb.frame),
           row(r.tr({"body", "機体"}), pr.body, p.inertia)});
  r.text({"Consistent formulas (thin-plate frame Ix = Iy = Iz/2, legs as upright cylinders): frame " + fmt(cs.frame.x, 3) + ", " +
              fmt(cs.frame.z, 3) + "; leg " + fmt(cs.leg.x, 3) + ", " + fmt(cs.leg.z, 3) + "; body Ix, Iy, Iz = " + fmt(body_cs.x, 4) +
              ", " + fmt(body_cs.y, 4) + ", " + fmt(body_cs.z, 4) + " (ERRATA.md).",
          "整合した式 (薄板のフレーム Ix = Iy = Iz/2、脚は直立円柱): フレーム " + fmt(cs.frame.x, 3) + "、" + fmt(cs.frame.z, 3) + "、脚 " +
              fmt(cs.leg.x, 3) + "、" + fmt(cs.leg.z, 3) + "、機体 Ix, Iy, Iz = " + fmt(body_cs.x, 4) + "、" + fmt(body_cs.y, 4) + "、" +
              fmt(body_cs.z, 4) + " (ERRATA.md)。"});
  r.value("Ix", {"Ix (computed, used)", "Ix (計算値、使用)"}, p.inertia.x, "kg m²");
  r.value("Iy", {"Iy (computed, used)", "Iy (計算値、使用)"}, p.inertia.y, "kg m²");
  r.value("Iz", {"Iz (computed, used)", "Iz (計算値、使用)"}, p.inertia.z, "kg m²");
  r.json("Ix_printed", pr.body.x);
  r.json("Iy_printed", pr.body.y);
  r.json("Iz_printed", pr.body.z);
  r.json("battery_Iz", nb.battery.z);
  r.json("motor_Ix", nb.motor.x);
  r.json("motor_Iz", nb.motor.z);
  r.json("Ix_consistent", body_cs.x);
  r.json("Iy_consistent", body_cs.y);
  r.json("Iz_consistent", body_cs.z);
  r.conclusion({"the printed body inertias (6.10e-3, 6.53e-3, 1.16e-2) are not those of the geometry, but the printed gains "
                "(Kp = 10.3, Kq = 9.11, Kr = 2.15) follow from the geometry's inertias (section 2)",
                "印刷された機体の慣性モーメント (6.10e-3, 6.53e-3, 1.16e-2) は形状からの値ではないが、印刷されたゲイン "
                "(Kp = 10.3, Kq = 9.11, Kr = 2.15) は形状からの慣性モーメントに対応する (2 節)"});
  c.corrected.push_back("body inertias: computed " + fmt(p.inertia.x, 3) + ", " + fmt(p.inertia.y, 3) + ", " + fmt(p.inertia.z, 3) +
                        " instead of 6.10e-3, 6.53e-3, 1.16e-2");
  c.corrected.push_back("battery Iz: " + fmt(nb.battery.z, 3) + " instead of 5.24e-4");
}

void linearization_section(Report& r, Case& c) {
  r.section("2", {"Linearisation at the hover and transfer functions (14)-", "微小擾乱法による運動方程式等の線形化とマルチコプタの伝達関数"});
  const quad::Parameters& p = c.p;
  c.hover = quad::hover(p);
  c.k = quad::gains(p);
  r.value("omega0", {"hover speed ω0 = ½√(mg/C_T)", "ホバリング時のプロペラ角速度 ω0"}, c.hover.omega0, "rad/s");
  r.value("e0", {"hover voltage e0", "ホバリング時の入力電圧 e0"}, c.hover.e0, "V");
  const quad::State dx = quad::derivative(p, quad::hover_state(p), quad::Voltages::Constant(c.hover.e0));
  r.value("hover_residual", {"|ẋ| of the nonlinear model at (ω0, e0)", "平衡点での非線形モデルの |ẋ|"}, dx.norm());
  const quad::Linear lec = quad::lecture_linear_model(p), num = quad::numerical_linear_model(p);
  const double dA = (lec.A - num.A).cwiseAbs().maxCoeff() / lec.A.cwiseAbs().maxCoeff();
  const double dB = (lec.B - num.B).cwiseAbs().maxCoeff() / lec.B.cwiseAbs().maxCoeff();
  r.text({"The linearized equations of the text (並進, 回転, オイラー角, 位置, motors) as A (16×16), B (16×4), and the same from "
          "central differences of the nonlinear model at the hover (angles φ ≈ 2q1, θ ≈ 2q2, ψ ≈ 2q3).",
          "本文の線形化方程式 (並進・回転・オイラー角・位置・モータ) を A (16×16)、B (16×4) とし、非線形モデルの中心差分による"
          "ヤコビアン (φ ≈ 2q1, θ ≈ 2q2, ψ ≈ 2q3) と比べる。"});
  r.value("jacobian_error_A", {"max |A_text - A_jacobian| / max|A|", "max |A_本文 - A_ヤコビアン| / max|A|"}, dA);
  r.value("jacobian_error_B", {"max |B_text - B_jacobian| / max|B|", "max |B_本文 - B_ヤコビアン| / max|B|"}, dB);
  r.conclusion({dA < 1e-6 && dB < 1e-6 ? Text{"the closed forms and the numerical Jacobian agree", "本文の式と数値ヤコビアンは一致する"}
                                       : Text{"the closed forms and the numerical Jacobian DISAGREE", "本文の式と数値ヤコビアンが一致しない"}});
  r.value("tau", {"τ (printed 1.93e-2)", "モータ+プロペラ系の時定数 τ (印刷 1.93e-2)"}, c.k.tau, "s");
  r.value("Kw", {"Kw (printed 0.524)", "上下運動のゲイン Kw (印刷 0.524)"}, c.k.Kw);
  r.value("Kp", {"Kp (printed 10.3)", "ロール運動のゲイン Kp (印刷 10.3)"}, c.k.Kp);
  r.value("Kq", {"Kq (printed 9.11)", "ピッチ運動のゲイン Kq (印刷 9.11)"}, c.k.Kq);
  r.value("Kr", {"Kr (printed 2.15)", "ヨー運動のゲイン Kr (印刷 2.15)"}, c.k.Kr);
  r.value("inv_tau", {"1/τ", "1/τ"}, 1 / c.k.tau, "rad/s");
  r.value("inv_tau_hz", {"1/τ in Hz (the text says about 50 Hz)", "1/τ [Hz] (本文は約 50 Hz)"}, 1 / c.k.tau / (2 * kPi),
          "Hz");
  c.corrected.push_back("1/τ ≈ " + fmt(1 / c.k.tau, 3) + " rad/s = " + fmt(1 / c.k.tau / (2 * kPi), 2) + " Hz, not 50 Hz");
  const quad::Parameters pc = [&] {
    quad::Parameters q = p;
    q.inertia = quad::body_inertia(p, quad::InertiaModel::consistent);
    return q;
  }();
  const quad::Gains kc = quad::gains(pc);
  r.text({"With the consistent inertias the gains would be Kp = " + fmt(kc.Kp) + ", Kq = " + fmt(kc.Kq) + ", Kr = " + fmt(kc.Kr) + ".",
          "整合した慣性モーメントではゲインは Kp = " + fmt(kc.Kp) + "、Kq = " + fmt(kc.Kq) + "、Kr = " + fmt(kc.Kr) + " となる。"});
  r.json("Kp_consistent", kc.Kp);
  r.json("Kq_consistent", kc.Kq);
  r.transfer_function("G_w", {"Δw/δT = -Kw/(s(τs + 1))", "上下運動 Δw/δT"}, quad::rate_plant(-c.k.Kw, c.k.tau));
  r.transfer_function("G_p", {"Δp/δa = Kp/(s(τs + 1))", "ロールレート Δp/δa"}, quad::rate_plant(c.k.Kp, c.k.tau));
  r.transfer_function("G_q", {"Δq/δe = Kq/(s(τs + 1))", "ピッチレート Δq/δe"}, quad::rate_plant(c.k.Kq, c.k.tau));
  r.transfer_function("G_r", {"Δr/δr = Kr/(s(τs + 1))", "ヨーレート Δr/δr"}, quad::rate_plant(c.k.Kr, c.k.tau));
  MatrixXd M(4, 4), Minv(4, 4);
  for (int j = 0; j < 4; ++j) {
    M.col(j) = quad::controls_from_voltages(quad::Voltages::Unit(j));
    Minv.col(j) = quad::mix(Eigen::Vector4d::Unit(j));
  }
  r.matrix("mixer_M", {"(δT, δa, δe, δr) = M (Δe_FR, Δe_FL, Δe_RR, Δe_RL)", "4つの舵面 (δT, δa, δe, δr) = M Δe"}, M);
  r.matrix("mixer_Minv", {"mixing Δe = M⁻¹ δ (各舵面から各モータ入力算出)", "ミキシング Δe = M⁻¹ δ"}, Minv);
  r.value("mixer_error", {"|M·M⁻¹ - I|", "|M·M⁻¹ - I|"}, (M * Minv - MatrixXd::Identity(4, 4)).norm());
  const VectorXd w = ctl::logspace(-1, 3, 400);
  std::vector<ctl::BodeData> rates, angles;
  for (double K : {c.k.Kw, c.k.Kp, c.k.Kq, c.k.Kr}) {
    rates.push_back(ctl::bode(quad::rate_plant(K, c.k.tau), w));
    angles.push_back(ctl::bode(ctl::tf(vec({K}), vec({c.k.tau, 1, 0, 0})), w));
  }
  r.figure(program::bode_figure("bode_rates", r.tr({"Speed and rate plants K/(s(τs+1))", "速度・角速度系のボード線図"}), rates,
                            {"w/δT (-)", "p/δa", "q/δe", "r/δr"}));
  r.figure(program::bode_figure("bode_angles", r.tr({"Altitude and angle plants K/(s²(τs+1))", "上下位置と角度のボード線図"}), angles,
                            {"Z/δT (-)", "φ/δa", "θ/δe", "ψ/δr"}));
}

void p_section(Report& r, const Case& c) {
  r.section("3", {"Rate control by P only", "角速度制御：比例制御のみ"});
  const double Kq = c.k.Kq, tau = c.k.tau;
  // The lecture prints no P gain; take the one with the PID's crossover 30 rad/s (its PM is then 90° - atan(30τ)).
  const double Kqp = quad::p_gain_for_crossover(Kq, tau, 30.0);
  const quad::LoopFigures lf = quad::loop_figures(quad::p_loop(Kq, tau, Kqp));
  r.text({"L(s) = Kqp Kq/(s(τs + 1)); the P curve of 図A is PM = 90° - atan(ωc τ). Gain chosen for ωc = 30 rad/s.",
          "L(s) = Kqp Kq/(s(τs + 1))。図A の比例制御の曲線は PM = 90° - atan(ωc τ)。ゲインは ωc = 30 rad/s となるように選ぶ。"});
  r.value("p_Kqp", {"Kqp", "Kqp"}, Kqp);
  r.value("p_wc", {"crossover ωc", "ゲイン交差周波数 ωc"}, lf.wc, "rad/s");
  r.value("p_pm_deg", {"phase margin", "位相余裕"}, lf.pm_deg, "deg");
  r.value("", {"gain margin", "ゲイン余裕"}, lf.gm_db, "dB");
  r.json("/p_control", program::json({{"Kqp", Kqp}, {"wc", lf.wc}, {"pm_deg", lf.pm_deg}}));
  const ctl::TransferFunction one = ctl::tf(vec({1}), vec({1}));
  const ctl::StepInfo si = ctl::stepinfo(ctl::feedback(quad::p_loop(Kq, tau, Kqp), one));
  r.value("p_overshoot", {"closed-loop step: overshoot", "閉ループのステップ応答: オーバーシュート"}, si.overshoot, "%");
  r.value("p_settling_time", {"settling time (2 %)", "整定時間 (2 %)"}, si.settling_time, "s");
  const ctl::TransferFunction Gd = quad::pid_disturbance(Kq, tau, Kqp, 0.0, 0.0);
  const VectorXd t = VectorXd::LinSpaced(2001, 0.0, 1.0);
  const ctl::Response d = ctl::step(Gd, t);
  r.value("p_disturbance_final",
          {"disturbance step: q(∞) by the final value theorem, 1/Kqp", "定常外乱: 最終値の定理 q(∞) = 1/Kqp"}, 1 / Kqp,
          "rad/s per V");
  r.value("p_disturbance_simulated", {"q(1 s) simulated (linear)", "q(1 s) (線形シミュレーション)"}, d.y(d.y.rows() - 1, 0),
          "rad/s per V");
  r.conclusion({"P control leaves a steady error 1/Kqp to a step disturbance", "比例制御では定常外乱の影響 1/Kqp が残る"});
}

void pi_section(Report& r, const Case& c) {
  r.section("4", {"Rate control by PI, Figures A and B", "角速度制御：比例積分（PI）制御、図A・図B"});
  const double Kq = c.k.Kq, tau = c.k.tau;
  // Hurwitz: Ti τ s³ + Ti s² + K Kq Ti s + K Kq; stable iff Ti > τ.
  auto stable = [&](double Ti) { return chapter::max_real(ctl::pole(ctl::feedback(quad::pi_loop(Kq, tau, 1.5, Ti), ctl::tf(vec({1}), vec({1}))))) < 0; };
  r.flag("pi_stable_below_tau", {"Ti = 0.9τ stable", "Ti = 0.9τ で安定"}, stable(0.9 * tau), {"yes", "はい"}, {"no", "いいえ"});
  r.flag("pi_stable_above_tau", {"Ti = 1.1τ stable", "Ti = 1.1τ で安定"}, stable(1.1 * tau), {"yes", "はい"}, {"no", "いいえ"});
  r.conclusion({"stability condition Ti > τ confirmed", "安定の条件 Ti > τ を確認"});
  // Figure A / B sweeps.
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> Tis = {0.03, 0.05, 0.08, 0.12, 0.2, 0.3, 0.5};
  const VectorXd K = ctl::logspace(-1, 1.5, 400);
  program::Axes fa{r.tr({"Figure A: crossover vs phase margin", "図A ゲイン交差周波数と位相余裕"}), "ωc [rad/s]", "PM [deg]", true, false, false, {}, {}, {}, {}};
  program::Axes fb{r.tr({"Figure B: gain vs phase margin", "図B 比例ゲインと位相余裕"}), "Kqp", "PM [deg]", true, false, false, {}, {}, {}, {}};
  // The text draws the optimal line as a thick blue dotted line and P control as a thick red dotted
  // one (太い青い点線, 太い赤い点線); the Ti curves take other colours, the same Ti the same in A and B.
  const char* ti_colors[] = {"tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan"};
  std::vector<double> peak_w, peak_pm;
  double worst = 0.0;
  for (std::size_t i = 0; i < Tis.size(); ++i) {
    const double Ti = Tis[i];
    const quad::PiCurve cv = quad::pi_curve(Kq, tau, Ti, K);
    fa.add("Ti = " + fmt(Ti, 2), cv.wc, cv.pm_deg, "line", ti_colors[i]);
    fb.add("Ti = " + fmt(Ti, 2), cv.K, cv.pm_deg, "line", ti_colors[i]);
    peak_w.push_back(cv.wc(cv.peak));
    peak_pm.push_back(cv.pm_deg(cv.peak));
    const double pm_exact = (std::atan(std::sqrt(Ti / tau)) - std::atan(std::sqrt(tau / Ti))) * kDeg;
    worst = std::max(worst, std::abs(cv.pm_deg(cv.peak) - pm_exact));
  }
  const double sweep_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fa.add(r.tr({"peaks (sweep)", "ピーク (掃引)"}), chapter::to_vector(peak_w), chapter::to_vector(peak_pm), "markers", "black");
  VectorXd pw(60), pK(60), pp(60), ppw(60), ppp(60);
  for (int i = 0; i < 60; ++i) {
    const quad::PiDesign d = quad::pi_optimal(Kq, tau, 15 + i);
    pw(i) = d.wc;
    pK(i) = d.Kp;
    pp(i) = d.pm_deg;
    ppw(i) = std::pow(10.0, 0.3 + 2.2 * i / 59.0);
    ppp(i) = 90 - std::atan(ppw(i) * tau) * kDeg;
  }
  const std::string optimal_line = r.tr({"optimal line (blue dotted)", "位相余裕の最適線 (青い点線)"});
  fa.add(optimal_line, pw, pp, "dotted", "blue");
  fa.add(r.tr({"P control (red dotted)", "比例制御 (赤い点線)"}), ppw, ppp, "dotted", "red");
  fb.add(optimal_line, pK, pp, "dotted", "blue");
  r.figure(program::Figure{"figure_A_B", r.tr({"PI: Figures A and B", "PI制御: 図A・図B"}), {fa, fb}});
  r.value("pi_sweep_seconds", {"sweep time (7 Ti × 400 Kqp margins)", "掃引時間 (7 Ti × 400 Kqp)"}, sweep_seconds, "s");
  r.value("pi_sweep_peak_error", {"largest |PM peak (sweep) - closed form|", "|掃引のピーク - 解析解| の最大値"}, worst, "deg");
  // Design table.
  const double printed[4][4] = {{30, 30, 3.3, 0.058}, {40, 24.2, 2.7, 0.090}, {50, 18.9, 2.1, 0.15}, {60, 13.9, 1.5, 0.27}};
  std::vector<std::vector<std::string>> rows;
  std::size_t row = 0;
  double worst_ipopt = 0.0;
  for (const auto& pr : printed) {
    const quad::PiDesign d = quad::pi_optimal(Kq, tau, pr[0]);
    const quad::PiIpopt ip = quad::pi_optimal_ipopt(Kq, tau, pr[0]);
    worst_ipopt = std::max({worst_ipopt, std::abs(ip.design.Ti - d.Ti) / d.Ti, std::abs(ip.design.wc - d.wc) / d.wc});
    const quad::LoopFigures lf = quad::loop_figures(quad::pi_loop(Kq, tau, d.Kp, d.Ti));
    rows.push_back({fmt(pr[0], 2), fmt(d.wc), fmt(d.Kp), fmt(d.Ti), fmt(pr[1], 3) + " / " + fmt(pr[2], 2) + " / " + fmt(pr[3], 2),
                    fmt(lf.wc) + ", " + fmt(lf.pm_deg), fmt(ip.design.Ti) + " (" + std::to_string(ip.iterations) + ")"});
    r.json("/pi_table/" + std::to_string(row++), program::json({{"pm_deg", pr[0]}, {"wc", d.wc}, {"Kp", d.Kp}, {"Ti", d.Ti}, {"wc_fed_back", lf.wc}, {"pm_fed_back", lf.pm_deg},
                     {"Ti_ipopt", ip.design.Ti}, {"wc_ipopt", ip.design.wc}, {"ipopt_status", ip.status}}));
  }
  r.text({"Design table on the optimal line (printed values read from the graphs: ωc / Kqp / Ti):",
          "最適線上の設計表 (印刷値はグラフからの読み取り: ωc / 比例ゲイン / 積分時間):"},
         true);
  r.table({"PM [deg]", "ωc [rad/s]", "Kqp", "Ti [s]", r.tr({"printed", "印刷値"}), r.tr({"fed back ωc, PM", "フィードバック ωc, PM"}),
           "Ti Ipopt (iter)"},
          rows);
  r.value("pi_ipopt_error", {"largest relative |Ipopt - closed form| (Ti, ωc)", "Ipopt と解析解の相対差の最大値 (Ti, ωc)"},
          worst_ipopt);
  r.conclusion({"the optimal line is √(Ti/τ) = tan(45° + PM/2), ωc = 1/√(Ti τ); sweep, closed form and Ipopt agree",
                "最適線は √(Ti/τ) = tan(45° + PM/2)、ωc = 1/√(Ti τ)。掃引・解析解・Ipopt は一致する"});
}

// The impulse responses of the PID loops W = L/(1 + L) on one axes. L has relative degree 1, so
// each response jumps at t = 0+ to h(0+) = lim s W(s) = Kqp Kq Td/τ (initial value theorem) and
// falls from it within about τ/(1 + Kqp Kq Td): 2000 for Ti = 0.001 against responses of size 20,
// which one linear axis would flatten. The y range fits each response after its initial fall (from
// its first rise on); a response whose jump lies above it says so, with the jump's value, in its label.
void impulse_panel(const Report& r, program::Axes& ax, const std::vector<ctl::Response>& runs,
                   const std::vector<double>& jumps, const std::vector<double>& Tis) {
  double lo = 0.0, hi = 0.0;
  for (const ctl::Response& run : runs) {
    const VectorXd y = run.y.col(0);
    Eigen::Index k = 0;
    while (k + 1 < y.size() && y(k + 1) < y(k)) ++k;
    lo = std::min(lo, y.tail(y.size() - k).minCoeff());
    hi = std::max(hi, y.tail(y.size() - k).maxCoeff());
  }
  const double pad = 0.05 * (hi - lo);
  ax.ymin = lo - pad;
  ax.ymax = hi + pad;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::string label = "Ti = " + fmt(Tis[i], 3);
    if (runs[i].y(0, 0) > ax.ymax)
      label += r.tr({", h(0+) = Kqp Kq Td/τ = " + fmt(jumps[i], 4) + " off scale",
                     "、h(0+) = Kqp Kq Td/τ = " + fmt(jumps[i], 4) + " (範囲外)"});
    ax.plot(label, runs[i].t, runs[i].y.col(0));
  }
}

void pid_section(Report& r, Case& c) {
  r.section("5", {"PID from phase margin and crossover", "位相余裕とゲイン交差周波数を使ったPID制御系設計"});
  const double Kq = c.k.Kq, tau = c.k.tau;
  const ctl::TransferFunction P = quad::rate_plant(Kq, tau), one = ctl::tf(vec({1}), vec({1}));
  struct Family {
    double pm, wc;
    std::vector<double> Ti, Td_printed;
    double Kqp_printed;
  };
  const std::vector<Family> families = {{60, 30, {0.001, 0.01, 0.1, 1.0}, {1.1111, 0.1111, 0.0111, 0.0011}, 3.8043},
                                        {60, 30, {0.05, 0.1, 0.15, 0.2}, {0.0222, 0.0111, 0.0074, 0.0056}, 3.8043},
                                        {60, 30, {0.09, 0.1, 0.11}, {0.0124, 0.0111, 0.0101}, 3.8043},
                                        {40, 30, {0.04, 0.05, 0.06}, {0.0157, 0.0101, 0.0064}, 3.5752}};
  std::vector<std::vector<std::string>> rows;
  std::size_t row = 0;
  double recipe_diff = 0.0;
  int multi = 0;
  const VectorXd t = VectorXd::LinSpaced(1501, 0.0, 1.5);
  program::Axes sa = time_axes(r.tr({"Step response (PM 60°, ωc 30 rad/s)", "ステップ応答 (PM 60°, ωc 30 rad/s)"}), "q");
  program::Axes ia = time_axes(r.tr({"Impulse response (y range fitted after the jump h(0+))",
                                     "インパルス応答 (縦軸は h(0+) の跳びの後に合わせる)"}), "q");
  std::vector<ctl::Response> impulses;
  std::vector<double> jumps;
  program::Axes da = time_axes(r.tr({"Disturbance step response", "外乱ステップ応答"}), "q");
  for (std::size_t f = 0; f < families.size(); ++f) {
    const Family& fam = families[f];
    for (std::size_t i = 0; i < fam.Ti.size(); ++i) {
      const quad::PidDesign d = quad::pid_closed_form(Kq, tau, fam.pm, fam.wc, fam.Ti[i]);
      const quad::PidDesign g = quad::pid_from_plant(P, fam.pm, fam.wc, fam.Ti[i]);
      recipe_diff = std::max({recipe_diff, std::abs(g.Kqp - d.Kqp) / d.Kqp, std::abs(g.Td - d.Td) / std::abs(d.Td)});
      const ctl::TransferFunction L = quad::pid_loop(Kq, tau, d.Kqp, d.Ti, d.Td);
      const quad::LoopFigures lf = quad::loop_figures(L);
      multi += lf.crossings > 1;
      const double bound = quad::pid_td_bound(Kq, tau, d.Kqp, d.Ti);
      const ctl::StepInfo si = ctl::stepinfo(ctl::feedback(L, one));
      rows.push_back({fmt(fam.pm, 2), fmt(d.Kqp, 5) + " (" + fmt(fam.Kqp_printed, 5) + ")", fmt(d.Ti, 3), fmt(d.Td, 3) + " (" + fmt(fam.Td_printed[i], 3) + ")",
                      fmt(lf.wc) + ", " + fmt(lf.pm_deg) + (lf.crossings > 1 ? " ×" + std::to_string(lf.crossings) : ""), fmt(bound, 3),
                      fmt(si.overshoot, 3)});
      r.json("/pid_table/" + std::to_string(row++), program::json({{"pm_deg", fam.pm}, {"wc", fam.wc}, {"Kqp", d.Kqp}, {"Ti", d.Ti}, {"Td", d.Td}, {"Td_printed", fam.Td_printed[i]},
                       {"Kqp_printed", fam.Kqp_printed}, {"wc_fed_back", lf.wc}, {"pm_fed_back", lf.pm_deg}, {"crossings", lf.crossings},
                       {"Td_bound", bound}, {"overshoot", si.overshoot}, {"stable", lf.stable}}));
      if (f == 0) {
        const std::string lab = "Ti = " + fmt(d.Ti, 3);
        sa.plot(lab, t, ctl::step(ctl::feedback(L, one), t).y.col(0));
        impulses.push_back(ctl::impulse(ctl::feedback(L, one), t));
        jumps.push_back(d.Kqp * Kq * d.Td / tau);
        da.plot(lab, t, ctl::step(quad::pid_disturbance(Kq, tau, d.Kqp, 1 / d.Ti, d.Td), t).y.col(0));
      }
    }
  }
  r.text({"The text's Ti tables (printed values in parentheses); margins fed back (×n: n gain crossovers), the Hurwitz bound "
          "Td > (τ - Ti)/(Kq Kqp Ti), and the closed-loop overshoot:",
          "本文の積分時間の表 (括弧内は印刷値)。フィードバックした余裕 (×n: 0 dB 交差が n 回)、フルビッツの条件 "
          "Td > (τ - Ti)/(Kq Kqp Ti)、閉ループのオーバーシュート:"},
         true);
  r.table({"PM", "Kqp", "Ti [s]", "Td [s]", "ωc, PM", r.tr({"Td bound", "Td の下限"}), r.tr({"overshoot %", "オーバーシュート %"})}, rows);
  r.value("pid_recipe_error",
          {"largest relative difference, closed forms vs P(jωc) recipe", "本文の式と P(jωc) からの一般解の相対差の最大値"}, recipe_diff);
  r.integer("pid_multiple_crossings", {"designs whose |L| crosses 0 dB more than once", "0 dB を複数回横切る設計の数"}, multi);
  impulse_panel(r, ia, impulses, jumps, families[0].Ti);
  r.figure(program::Figure{"pid_responses", r.tr({"PID (PM 60°, ωc 30 rad/s) for Ti = 0.001..1", "PID制御の過渡応答 (微分時間変化時)"}), {sa, ia, da}});
  c.rate_pid = quad::pid_closed_form(Kq, tau, 60, 30, 0.1);
  const ctl::TransferFunction L = quad::pid_loop(Kq, tau, c.rate_pid.Kqp, c.rate_pid.Ti, c.rate_pid.Td);
  const ctl::Margins m = ctl::margin(L);
  r.figure(program::bode_figure("bode_pid_loop", r.tr({"PID loop (PM 60°, ωc 30 rad/s, Ti 0.1 s) with its margins", "PID制御の一巡伝達関数と余裕"}),
                            {ctl::bode(L, ctl::logspace(-1, 3, 400))}, {"L(jω)"}, &m));
  r.conclusion({"Kqp depends only on PM and ωc; each Ti fixes Td. The lecture's choice Ti = 0.1 s gives Td = " + fmt(c.rate_pid.Td, 4) + " s",
                "Kqp は PM と ωc だけで決まり、Ti ごとに Td が決まる。講義の選択 Ti = 0.1 s では Td = " + fmt(c.rate_pid.Td, 4) + " s"});
}

void cascade_section(Report& r, Case& c) {
  r.section("6", {"Cascade: angle and altitude loops", "姿勢角制御系とスラスト制御系 (2重ループ)"});
  const quad::Gains& k = c.k;
  const ctl::TransferFunction one = ctl::tf(vec({1}), vec({1}));
  auto axis = [&](double Kplant, bool derivative) {
    quad::AxisControl a;
    if (derivative) {
      const quad::PidDesign d = quad::pid_closed_form(Kplant, k.tau, 60, 30, 0.1);
      a.rate = {d.Kqp, 1 / d.Ti, d.Td};
    } else {
      const quad::PiDesign d = quad::pi_optimal(Kplant, k.tau, 60);
      a.rate = {d.Kp, 1 / d.Ti, 0.0};
    }
    const ctl::TransferFunction L = a.rate.Td > 0 ? quad::pid_loop(Kplant, k.tau, a.rate.K, 1 / a.rate.inv_Ti, a.rate.Td)
                                                  : quad::pi_loop(Kplant, k.tau, a.rate.K, 1 / a.rate.inv_Ti);
    a.outer = quad::outer_p_design(ctl::feedback(L, one), 60).K;
    return a;
  };
  c.control.roll = axis(k.Kp, true);
  c.control.pitch = axis(k.Kq, true);
  c.control.yaw = axis(k.Kr, false);
  c.control.altitude = axis(k.Kw, false);  // the sign of -Kw is taken by δT = -C(s)(w_ref - w)
  r.text({"Inner loops: roll and pitch rate PID (PM 60°, ωc 30 rad/s, Ti 0.1 s), yaw rate and vertical speed PI on the optimal line "
          "(PM 60°); outer P loops on the angles and on the altitude designed for PM 60° around the closed inner loops. Vertical: "
          "Δw/δT = -Kw/(s(τs + 1)), so δT = -C(s)(w_ref - w).",
          "内側ループ: ロール・ピッチレートは PID (PM 60°, ωc 30 rad/s, Ti 0.1 s)、ヨーレートと上下速度は最適線上の PI (PM 60°)。"
          "外側の角度・高度の比例ループは閉じた内側ループに対して PM 60° で設計。上下は Δw/δT = -Kw/(s(τs + 1)) なので "
          "δT = -C(s)(w_ref - w)。"});
  r.value("pitch_outer_gain", {"pitch angle gain Kθ", "ピッチ角ゲイン Kθ"}, c.control.pitch.outer, "1/s");
  r.value("roll_outer_gain", {"roll angle gain Kφ", "ロール角ゲイン Kφ"}, c.control.roll.outer, "1/s");
  r.value("yaw_outer_gain", {"yaw angle gain Kψ", "ヨー角ゲイン Kψ"}, c.control.yaw.outer, "1/s");
  r.value("altitude_outer_gain", {"altitude gain Kz", "高度ゲイン Kz"}, c.control.altitude.outer, "1/s");
  r.value("altitude_rate_K", {"vertical speed PI gain", "上下速度 PI の比例ゲイン"}, c.control.altitude.rate.K, "V s/m");
}

void discrete_section(Report& r, const Case& c) {
  r.section("7", {"Discrete controller at 500 Hz and dead time", "離散時間の制御器 (500 Hz) と無駄時間"});
  const double Kq = c.k.Kq, tau = c.k.tau, Ts = 1.0 / 500;
  const quad::PidDesign& d = c.rate_pid;
  const ctl::TransferFunction Pz = ctl::ss2tf(ctl::c2d(ctl::tf2ss(quad::rate_plant(Kq, tau)), Ts));
  // Positional PID with a rectangular integral and a backward difference:
  // C(z) = K(1 + (Ts/Ti) z/(z - 1) + (Td/Ts)(z - 1)/z) = K((z² - z) + (Ts/Ti)z² + (Td/Ts)(z - 1)²)/(z² - z).
  const double a = Ts / d.Ti, b = d.Td / Ts;
  const ctl::TransferFunction Cz = ctl::tf(d.Kqp * vec({1 + a + b, -1 - 2 * b, b}), vec({1, -1, 0}), Ts);
  const quad::LoopFigures lz = quad::loop_figures(ctl::series(Cz, Pz));
  const quad::LoopFigures lc = quad::loop_figures(quad::pid_loop(Kq, tau, d.Kqp, d.Ti, d.Td));
  r.value("continuous_pm_deg", {"continuous PM", "連続時間の位相余裕"}, lc.pm_deg, "deg");
  r.value("discrete_pm_deg", {"discrete PM (ZOH plant, PID at 500 Hz)", "離散時間の位相余裕 (ZOH、500 Hz)"}, lz.pm_deg, "deg");
  r.value("discrete_wc", {"discrete crossover", "離散時間のゲイン交差周波数"}, lz.wc, "rad/s");
  r.value("zoh_pm_loss_deg", {"the ZOH's half-sample delay alone: ωc Ts/2", "ZOH の半サンプル遅れ ωc Ts/2"},
          lc.wc * Ts / 2 * kDeg, "deg");
  // Dead time: e^{-sL} keeps |L| and lowers the phase by ωc L.
  std::vector<std::vector<std::string>> rows;
  std::size_t row = 0;
  for (double L : {0.0, 0.002, 0.005, 0.01, 0.02}) {
    const double pm = lc.pm_deg - lc.wc * L * kDeg;
    rows.push_back({fmt(L * 1000, 3), fmt(pm, 4)});
    r.json("/dead_time/" + std::to_string(row++), program::json({{"delay", L}, {"pm_deg", pm}}));
  }
  r.table({r.tr({"dead time [ms]", "無駄時間 [ms]"}), "PM [deg]"}, rows);
  r.value("dead_time_limit", {"dead time that removes the whole margin, PM/ωc", "位相余裕を使い切る無駄時間 PM/ωc"},
          lc.pm_deg / kDeg / lc.wc, "s");
  // The two PID forms on the same error sequence.
  quad::DiscretePid pos({d.Kqp, 1 / d.Ti, d.Td}, Ts, quad::PidForm::positional), inc({d.Kqp, 1 / d.Ti, d.Td}, Ts, quad::PidForm::incremental);
  double diff = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double e = std::sin(0.01 * k) + (k > 100 ? 0.5 : 0.0);
    diff = std::max(diff, std::abs(pos.update(e) - inc.update(e)));
  }
  r.value("pid_forms_difference", {"max |positional - incremental| over 1000 samples", "位置型と速度型の差の最大値 (1000 サンプル)"},
          diff, "V");
}

struct Compare {
  double max_error, settling_sim, settling_lin, overshoot_sim;
};

// The simulated output against the linear prediction y_ref·step(G)(t - t_step) on the controller samples.
Compare compare(const quad::Flight& f, const VectorXd& y, const ctl::TransferFunction& G, double t_step, double y_ref) {
  const Eigen::Index n = f.t.size();
  const Eigen::Index k0 = static_cast<Eigen::Index>(std::lround(t_step / (f.t(1) - f.t(0))));
  const VectorXd tt = f.t.tail(n - k0).array() - t_step;
  const VectorXd lin = y_ref * ctl::step(G, tt).y.col(0);
  const VectorXd sim = y.tail(n - k0);
  auto settle = [&](const VectorXd& s) { return chapter::settling_time(tt, (s.array() - y_ref).abs().matrix(), 0.02 * std::abs(y_ref)); };
  const double peak = y_ref > 0 ? sim.maxCoeff() : sim.minCoeff();
  return {(sim - lin).cwiseAbs().maxCoeff(), settle(sim), settle(lin), (peak - y_ref) / y_ref * 100};
}

void simulation_section(Report& r, Case& c) {
  r.section("8", {"Nonlinear flight: pitch step, altitude step, disturbance", "非線形シミュレーション: ピッチステップ、高度ステップ、外乱"});
  const quad::Parameters& p = c.p;
  const quad::Gains& k = c.k;
  r.text({"Quaternion attitude, motor dynamics, RK4 step 0.2 ms, controller at 500 Hz (ZOH), hover feed-forward e0, mixer, voltages "
          "clipped to [0, 11.1] V.",
          "クオータニオン姿勢、モータの動特性、RK4 (刻み 0.2 ms)、制御器 500 Hz (零次ホールド)、ホバリング電圧 e0 のフィードフォワード、"
          "ミキシング、電圧 [0, 11.1] V の飽和。"});
  const double theta_ref = 5.0 / kDeg;
  quad::FlightPlan pitch_plan;
  pitch_plan.angles << 0.0, theta_ref, 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  const quad::Flight pf = quad::fly(p, c.control, pitch_plan);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ctl::TransferFunction Gp = quad::cascade_closed_loop(
      quad::pid_loop(k.Kq, k.tau, c.control.pitch.rate.K, 1 / c.control.pitch.rate.inv_Ti, c.control.pitch.rate.Td), c.control.pitch.outer);
  const Compare cp = compare(pf, pf.euler.col(1), Gp, pitch_plan.t_step, theta_ref);
  r.value("pitch_settling_time", {"pitch step 5°: settling time (2 %), nonlinear", "ピッチ 5° ステップ: 整定時間 (2 %)、非線形"},
          cp.settling_sim, "s");
  r.value("pitch_settling_time_linear", {"settling time, linear prediction", "整定時間、線形予測"}, cp.settling_lin, "s");
  r.value("pitch_overshoot", {"overshoot, nonlinear", "オーバーシュート、非線形"}, cp.overshoot_sim, "%");
  r.value("pitch_max_error", {"max |θ_nonlinear - θ_linear| / θ_ref", "max |θ_非線形 - θ_線形| / θ_ref"},
          cp.max_error / theta_ref);
  r.integer("pitch_clipped_samples", {"controller samples with a clipped voltage", "電圧が飽和したサンプル数"}, pf.clipped_samples);
  r.value("simulation_seconds", {"simulation time for 2 s of flight", "2 s の飛行の計算時間"}, seconds, "s");
  quad::FlightPlan alt_plan;
  alt_plan.t_end = 4.0;
  alt_plan.Z = -0.1;  // 10 cm up: the vertical PI (Kw is small) saturates the motors for steps much larger
  const quad::Flight af = quad::fly(p, c.control, alt_plan);
  const ctl::TransferFunction Ga = quad::cascade_closed_loop(
      quad::pi_loop(k.Kw, k.tau, c.control.altitude.rate.K, 1 / c.control.altitude.rate.inv_Ti), c.control.altitude.outer);
  const Compare ca = compare(af, af.x.col(quad::iZ), Ga, alt_plan.t_step, alt_plan.Z);
  r.value("altitude_settling_time",
          {"altitude step 10 cm up: settling time (2 %), nonlinear", "高度 10 cm 上昇ステップ: 整定時間 (2 %)、非線形"},
          ca.settling_sim, "s");
  r.value("altitude_settling_time_linear", {"settling time, linear prediction", "整定時間、線形予測"}, ca.settling_lin, "s");
  r.value("altitude_overshoot", {"overshoot, nonlinear", "オーバーシュート、非線形"}, ca.overshoot_sim, "%");
  r.value("altitude_max_error", {"max |Z_nonlinear - Z_linear| / |Z_ref|", "max |Z_非線形 - Z_線形| / |Z_ref|"},
          ca.max_error / std::abs(alt_plan.Z));
  r.integer("altitude_clipped_samples", {"controller samples with a clipped voltage", "電圧が飽和したサンプル数"},
            af.clipped_samples);
  // Disturbance: rate loops only, 0.2 V on δe, P (gain of the PID) against the PI of the optimal line.
  quad::FlightPlan dist;
  dist.outer_loops = false;
  dist.pitch_disturbance = 0.2;
  dist.t_end = 1.5;
  quad::Controllers withP = c.control, withPI = c.control;
  withP.pitch.rate = {c.rate_pid.Kqp, 0.0, 0.0};
  const quad::PiDesign pi = quad::pi_optimal(k.Kq, k.tau, 50);
  withPI.pitch.rate = {pi.Kp, 1 / pi.Ti, 0.0};
  const quad::Flight fP = quad::fly(p, withP, dist), fPI = quad::fly(p, withPI, dist);
  const Eigen::Index last = fP.t.size() - 1;
  r.value("disturbance_q_P", {"P: q at the end", "P: 最後の q"}, fP.x(last, quad::iq), "rad/s");
  r.value("disturbance_q_P_predicted", {"0.2/Kqp (final value theorem)", "0.2/Kqp (最終値の定理)"}, 0.2 / c.rate_pid.Kqp,
          "rad/s");
  r.value("disturbance_q_PI", {"PI (PM 50°): q at the end", "PI (PM 50°): 最後の q"}, fPI.x(last, quad::iq), "rad/s");
  r.conclusion({"the disturbance is rejected by PI but not by P", "外乱は PI 制御では抑制され、比例制御では残る"});
  // Figures.
  program::Axes at = time_axes(r.tr({"attitude (pitch step)", "姿勢角 (ピッチステップ)"}), "[deg]");
  at.plot("θ", pf.t, pf.euler.col(1) * kDeg);
  at.plot("φ", pf.t, pf.euler.col(0) * kDeg);
  const Eigen::Index k0 = static_cast<Eigen::Index>(std::lround(pitch_plan.t_step * 500));
  const VectorXd tl = pf.t.tail(pf.t.size() - k0);
  at.plot(r.tr({"θ linear", "θ 線形"}), tl, theta_ref * kDeg * ctl::step(Gp, (tl.array() - pitch_plan.t_step).matrix()).y.col(0), "dashed");
  program::Axes ar = time_axes(r.tr({"rates", "角速度"}), "[rad/s]");
  ar.plot("p", pf.t, pf.x.col(quad::ip));
  ar.plot("q", pf.t, pf.x.col(quad::iq));
  ar.plot("r", pf.t, pf.x.col(quad::ir));
  program::Axes av = time_axes(r.tr({"motor voltages", "モータ電圧"}), "e [V]");
  const char* names[4] = {"FR", "FL", "RR", "RL"};
  for (int m = 0; m < 4; ++m) av.plot(names[m], pf.t, pf.volts.col(m));
  r.figure(program::Figure{"flight_pitch_step", r.tr({"Pitch step of 5° (nonlinear)", "ピッチ 5° ステップ (非線形)"}), {at, ar, av}});
  program::Axes az = time_axes(r.tr({"altitude", "高度"}), "-Z [m]");
  az.plot(r.tr({"nonlinear", "非線形"}), af.t, -af.x.col(quad::iZ));
  program::Axes top{r.tr({"trajectory seen from the side (pitch step)", "軌跡 (側面、ピッチステップ)"}), "X [m]", "-Z [m]", false, false, false, {}, {}, {}, {}};
  top.plot("X, -Z", pf.x.col(quad::iX), -pf.x.col(quad::iZ));
  program::Axes ad = time_axes(r.tr({"pitch rate under a 0.2 V disturbance", "0.2 V の外乱に対するピッチレート"}), "q [rad/s]");
  ad.plot("P", fP.t, fP.x.col(quad::iq));
  ad.plot("PI", fPI.t, fPI.x.col(quad::iq));
  r.figure(program::Figure{"flight_altitude_disturbance", r.tr({"Altitude step, trajectory, disturbance", "高度ステップ、軌跡、外乱"}), {az, top, ad}});
  c.measured = "pitch 5° settles in " + fmt(cp.settling_sim, 3) + " s (linear " + fmt(cp.settling_lin, 3) + " s), altitude 10 cm in " +
               fmt(ca.settling_sim, 3) + " s (linear " + fmt(ca.settling_lin, 3) + " s); P leaves q = " + fmt(fP.x(last, quad::iq), 3) +
               " rad/s under 0.2 V, PI " + fmt(std::abs(fPI.x(last, quad::iq)), 2) + " rad/s; 2 s of flight computed in " +
               fmt(seconds * 1000, 2) + " ms.";
  r.json("/simulation", program::json({{"pitch_settling_time", cp.settling_sim}, {"pitch_settling_time_linear", cp.settling_lin},
                                          {"altitude_settling_time", ca.settling_sim}, {"altitude_settling_time_linear", ca.settling_lin}}));
}

void closing_section(Report& r, const Case& c) {
  r.section("9", {"Closing note", "まとめ"});
  r.text({"Reproduced: ω0, e0, τ, Kw, Kp, Kq, Kr, the motor and battery Ix, Iy, the PI design table (to the graph-reading accuracy), "
          "the PID tables' Kqp and Td. Corrected (ERRATA.md):",
          "再現: ω0、e0、τ、Kw、Kp、Kq、Kr、モータとバッテリーの Ix, Iy、PI 設計表 (グラフ読み取りの精度で)、PID 表の Kqp と Td。"
          "訂正 (ERRATA.md):"},
         true);
  for (const std::string& s : c.corrected) r.text({"  - " + s, "  - " + s}, true);
  r.text({"  - (11): the q1, q2 and q4 branches of the table (derived afresh from (10)); leg inertias (axes); the PID table's shifted "
          "columns; K_d for T_d in the PID closed loop",
          "  - (11): 表の q1, q2, q4 の分岐 ((10) から導き直した)、脚の慣性モーメント (軸)、PID 表の列のずれ、PID 閉ループの K_d (T_d)"},
         true);
  r.text({"Measured: " + c.measured, "測定値: " + c.measured}, true);
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "case_quadcopter",
      {"Case study: the quadcopter", "ケーススタディ: マルチコプタの運動と制御"},
      "マルチコプタの運動と制御 (1)-(14), 伝達関数, P/PI/PID",
      {{"mass, Ix, Iy, Iz, Ix_printed, Iy_printed, Iz_printed", "total mass and the body inertias (computed, used; printed)"},
       {"Ix_consistent, Iy_consistent, Iz_consistent, Kp_consistent, Kq_consistent", "inertias of the consistent formulas, and the gains they give"},
       {"motor_Ix, motor_Iz, battery_Iz", "parts of the computed inertias [kg m²]"},
       {"electrical_time_constant", "L/R of the motor (neglected) [s]"},
       {"omega0, e0, hover_residual", "hover equilibrium and |xdot| of the nonlinear model there"},
       {"jacobian_error_A, jacobian_error_B", "closed-form linearization vs numerical Jacobian"},
       {"tau, Kw, Kp, Kq, Kr", "transfer-function parameters"},
       {"inv_tau, inv_tau_hz", "1/τ [rad/s] and [Hz]"},
       {"G_p, G_q, G_r, G_w", "the rate plants Kp/(s(τs + 1)) ... and the heave plant -Kw/(s(τs + 1))"},
       {"mixer_M, mixer_Minv, mixer_error", "the mixing matrix M, M⁻¹ and |M·M⁻¹ - I|"},
       {"p_Kqp, p_wc, p_pm_deg, p_overshoot, p_settling_time, p_disturbance_final, p_disturbance_simulated",
        "P rate control: gain, crossover [rad/s], PM [deg], step, final error under a disturbance (predicted, simulated)"},
       {"pi_ipopt_error, pi_sweep_peak_error, pi_sweep_seconds, pi_stable_above_tau, pi_stable_below_tau",
        "PI on the optimal line: Ipopt against the closed form, the margin sweep, stability of Ti = 1.1τ and 0.9τ"},
       {"pid_forms_difference, pid_multiple_crossings, pid_recipe_error", "PID: positional vs incremental form, designs with several crossovers, the recipe's error"},
       {"continuous_pm_deg, discrete_pm_deg, discrete_wc, zoh_pm_loss_deg, dead_time_limit",
        "the PID loop sampled at 500 Hz: margins continuous and with the ZOH [deg, rad/s], the ZOH's half-sample loss, the dead time that uses up the margin [s]"},
       {"roll_outer_gain, yaw_outer_gain", "outer angle gains Kφ, Kψ [1/s]"},
       {"simulation_seconds", "computing time of 2 s of flight [s]"},
       {"p_control {Kqp, wc, pm_deg}", "P rate control"},
       {"pi_table [{pm_deg, wc, Kp, Ti, ...}]", "PI designs on the optimal line, with Ipopt's"},
       {"pid_table [{pm_deg, wc, Kqp, Ti, Td, ...}]", "PID designs of the text's Ti tables"},
       {"dead_time [{delay, pm_deg}]", "phase margin of the PID loop with a dead time"},
       {"pitch_*, altitude_*, disturbance_*", "the nonlinear flights and their linear predictions"},
       {"simulation {…settling times}", "settling figures of the simulation"}}};
  const program::Options options = program::parse_options(argc, argv, info);
  try {
    Report r(info, options);
    r.chapter("quadcopter", {"The quadcopter", "マルチコプタの運動と制御"});
    Case c;
    c.p = quad::make_parameters();
    model_section(r, c);
    linearization_section(r, c);
    p_section(r, c);
    pi_section(r, c);
    pid_section(r, c);
    cascade_section(r, c);
    discrete_section(r, c);
    simulation_section(r, c);
    closing_section(r, c);
    return r.finish();
  } catch (const ctl::Error& e) {
    std::cerr << info.name << ": error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << info.name << ": internal error: " << e.what() << "\n";
  }
  return 1;
}
