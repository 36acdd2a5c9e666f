// Chapter 6 出力フィードバック制御 (output feedback): stabilization by feedback (6-1)-(6-3), the
// steady-state error (6-4), P, I, D control (6-5)-(6-10), Bode diagrams (6-4 節) and the gain and
// phase margins (6-5 節), with 演習6-1 .. 6-4.
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <ctl/ctl.hpp>

#include <cmath>

#include "chapter_tools.hpp"

using chapter::chop;
using chapter::sig;
using ctl::vec;
using program::Report;
using program::Text;
using ctl::TransferFunction;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

TransferFunction gain(double K) { return ctl::tf(vec({K}), vec({1})); }

// The plant of 例 6-3 and 演習6-3: the loop of 例 6-1 closed with K = 1.5, 1/(s - 0.5 + 1.5) = 1/(s + 1).
TransferFunction plant_6_3() { return ctl::feedback(ctl::tf(vec({1}), vec({1, -0.5})), gain(1.5)); }

// Unit negative feedback around C(s)P(s) (図 6-2): Y/R = CP/(1 + CP).
TransferFunction closed_loop(const TransferFunction& C, const TransferFunction& P) {
  return ctl::feedback(ctl::series(C, P), gain(1.0));
}

std::string fmt(double x, int digits = 4, const std::string& unit = "") {
  if (std::isinf(x)) return x > 0 ? "∞" : "-∞";
  if (std::isnan(x)) return "—";
  return program::format_number(sig(x, digits), digits) + unit;
}

// 例 6-1, (6-1)-(6-3), 演習6-1: u = r - K y stabilizes 1/(s - 0.5) for K > 0.5.
void example_6_1(Report& r) {
  r.section({"6-1 例6-1"}, {"Stabilisation by feedback: 1/(s - 0.5) with u = r - K y (6-1)-(6-3)",
                           "フィードバック制御による安定化 (一次系)"});
  const TransferFunction G = ctl::tf(vec({1}), vec({1, -0.5}));
  r.transfer_function("", {"(6-1) G(s)", "(6-1) G(s)"}, G);
  r.complex_vector("", {"pole", "極"}, ctl::pole(G));
  r.text({"u = r - K y (6-2) gives Y/R = 1/(s - 0.5 + K) (6-3), the pole 0.5 - K:",
          "u = r - K y (6-2) とすると Y/R = 1/(s - 0.5 + K) (6-3)、極は 0.5 - K:"});
  const VectorXd Ks = vec({0.0, 0.25, 0.5, 1.0, 1.5, 3.0});
  VectorXd poles(Ks.size());
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < Ks.size(); ++k) {
    const TransferFunction T = ctl::feedback(G, gain(Ks(k)));
    poles(k) = ctl::pole(T)(0).real();
    const bool stable = ctl::is_stable(T);
    rows.push_back({program::format_number(Ks(k)), program::format_polynomial(chapter::tidy(T.den)), program::format_number(poles(k)),
                    r.tr(stable ? Text{"stable", "安定"}
                                 : (poles(k) == 0.0 ? Text{"marginal (integrator)", "安定限界 (積分器)"}
                                                    : Text{"unstable", "不安定"}))});
  }
  r.table({"K", r.tr({"denominator", "分母"}), r.tr({"pole 0.5 - K", "極 0.5 - K"}), r.tr({"verdict", "判定"})}, rows);
  r.json("ex6_1_K", Ks);
  r.json("ex6_1_poles", poles);

  // 演習6-1: y(t) and the error r - y for a unit step r.
  const VectorXd t = ctl::time_grid(8.0, 0.01);
  std::vector<ctl::Response> runs, errors;
  std::vector<std::string> labels;
  for (double K : {1.0, 1.5, 3.0, 10.0}) {
    const ctl::Response y = ctl::step(ctl::feedback(G, gain(K)), t);
    ctl::Response e = y;
    e.y = (1.0 - y.y.array()).matrix();
    runs.push_back(y);
    errors.push_back(e);
    labels.push_back("K = " + program::format_number(K));
  }
  const double one = 1.0;
  program::Figure fig = program::response_figure("ex6-1_feedback_steps",
                                         r.tr({"Example 6-1: y(t) and r - y for u = r - Ky", "例 6-1 応答 y(t) と偏差 r - y"}),
                                         runs, labels, "y", &one);
  program::Figure err = program::response_figure("", "", errors, labels, "r - y");
  err.axes[0].hlines.push_back({0.0, ""});
  fig.axes.push_back(err.axes[0]);
  r.figure(fig);
  r.conclusion({"K > 0.5 moves the pole into the left half plane: the loop is stable; a larger K is faster",
                "K > 0.5 で極は左半平面に移り安定。K が大きいほど応答は速い"});
}

// 例 6-2, (6-4): the steady-state error (K - 1.5)/(K - 0.5)·r.
void example_6_2(Report& r) {
  r.section({"6-2 例6-2"}, {"Steady-state error of the loop of 例 6-1 (6-4)", "定常偏差 (一次系のフィードバック制御)"});
  r.text({"By the final value theorem e(∞) = lim s(R - Y) = (K - 1.5)/(K - 0.5)·r (6-4), for a step of size r = 1. "
          "Checked against 1 - G_cl(0) and a simulation to t = 40 s:",
          "最終値の定理より e(∞) = lim s(R - Y) = (K - 1.5)/(K - 0.5)·r (6-4)、r = 1 のステップ。"
          "1 - G_cl(0) および t = 40 s までのシミュレーションと比較:"});
  const TransferFunction G = ctl::tf(vec({1}), vec({1, -0.5}));
  const VectorXd Ks = vec({1.0, 1.5, 2.0, 3.0, 10.0});
  const VectorXd t = ctl::time_grid(40.0, 0.01);
  VectorXd formula(Ks.size()), final_value(Ks.size()), simulated(Ks.size());
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < Ks.size(); ++k) {
    const TransferFunction T = ctl::feedback(G, gain(Ks(k)));
    formula(k) = (Ks(k) - 1.5) / (Ks(k) - 0.5);
    final_value(k) = chop(VectorXd::Constant(1, 1.0 - ctl::dcgain(T)))(0);
    simulated(k) = chop(VectorXd::Constant(1, 1.0 - ctl::step(T, t).y(t.size() - 1, 0)), 1e-9)(0);
    rows.push_back({program::format_number(Ks(k)), fmt(formula(k), 6), fmt(final_value(k), 6), fmt(simulated(k), 6)});
  }
  r.table({"K", "(K - 1.5)/(K - 0.5)", "1 - G_cl(0)", r.tr({"simulated e(40)", "シミュレーション e(40)"})}, rows);
  r.json("ex6_2_K", Ks);
  r.json("ex6_2_error_formula", formula);
  r.json("ex6_2_error_dcgain", final_value);
  r.json("ex6_2_error_simulated", simulated);
  r.conclusion({"K = 1.5 makes the steady-state error 0, but then the pole is fixed at -1: speed and accuracy conflict",
                "K = 1.5 で定常偏差は 0 になるが、極は -1 に固定される: 速応性と定常偏差は両立しない"});
}

// 例 6-3, (6-5)-(6-10), 演習6-2: P, I and D control of 1/(s + 1).
void example_6_3(Report& r) {
  r.section({"6-3 例6-3"}, {"P, I and D control of 1/(s + 1) (6-5)-(6-10)", "過渡応答の改善 (PID 制御)"});
  const TransferFunction P = plant_6_3();
  r.transfer_function("ex6_3_plant", {"P(s) (例 6-1 with K = 1.5)", "P(s) (例 6-1 で K = 1.5)"}, P);
  struct Item {
    Text name;
    TransferFunction C;
    double error;  // the lecture's closed form for r = 1
    std::string formula;
  };
  const double Kp = 4.0, Ki = 1.0, Kd = 1.0;
  const std::vector<Item> items{
      {{"P, Kp = 1", "比例 Kp = 1"}, gain(1.0), 1.0 / (1.0 + 1.0), "1/(1 + Kp) (6-8)"},
      {{"P, Kp = 4", "比例 Kp = 4"}, gain(Kp), 1.0 / (1.0 + Kp), "1/(1 + Kp) (6-8)"},
      {{"I, Ki = 1", "積分 Ki = 1"}, ctl::tf(vec({Ki}), vec({1, 0})), 0.0, "0 (6-9)"},
      {{"D, Kd = 1", "微分 Kd = 1"}, ctl::tf(vec({Kd, 0}), vec({1})), 1.0, "r (6-10)"}};
  const VectorXd t = ctl::time_grid(40.0, 0.01);
  VectorXd formula(4), final_value(4), simulated(4);
  std::vector<ctl::Response> runs;
  std::vector<std::string> labels;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const TransferFunction T = closed_loop(items[k].C, P);
    const ctl::Response resp = ctl::step(T, t);
    formula(kk) = items[k].error;
    final_value(kk) = chop(VectorXd::Constant(1, 1.0 - ctl::dcgain(T)))(0);
    // the slowest closed-loop mode has decayed to about e^{-20} ≈ 2e-9 at t = 40 s
    simulated(kk) = chop(VectorXd::Constant(1, 1.0 - resp.y(t.size() - 1, 0)), 1e-8)(0);
    rows.push_back({r.tr(items[k].name), chapter::ratio(T.num, T.den),
                    items[k].formula + " = " + fmt(formula(kk)), fmt(final_value(kk), 6), fmt(simulated(kk), 6)});
    runs.push_back(resp);
    labels.push_back(r.tr(items[k].name));
  }
  r.table({"C(s)", "Y/R", r.tr({"e(∞) (lecture)", "e(∞) (講義)"}), "1 - G_cl(0)", r.tr({"simulated e(40)", "シミュレーション e(40)"})},
          rows);
  r.json("ex6_3_error_formula", formula);
  r.json("ex6_3_error_dcgain", final_value);
  r.json("ex6_3_error_simulated", simulated);
  const double one = 1.0;
  r.figure(program::response_figure("ex6-3_p_i_d_steps", r.tr({"Example 6-3: P, I and D control of 1/(s + 1)", "例 6-3 P, I, D 制御のステップ応答"}),
                                runs, labels, "y", &one));
  r.conclusion({"integral control removes the steady-state error whatever its gain; D alone does not track at all",
                "積分制御はゲインによらず定常偏差を 0 にする。微分制御だけでは目標値に追従しない"});
}

// 演習6-3: the PID closed loop and a tuned set of gains.
void exercise_6_3(Report& r) {
  r.section({"演習6-3"}, {"PID control C(s) = Kp + Ki/s + Kd s of 1/(s + 1)", "PID 制御の閉ループ伝達関数とゲイン調整"});
  r.text({"With P(s) = 1/(s + 1): Y/R = CP/(1 + CP) = (Kd s² + Kp s + Ki)/((1 + Kd) s² + (1 + Kp) s + Ki); "
          "e(∞) = 0 for every Ki > 0.",
          "P(s) = 1/(s + 1) のとき Y/R = CP/(1 + CP) = (Kd s² + Kp s + Ki)/((1 + Kd) s² + (1 + Kp) s + Ki)。"
          "Ki > 0 ならば e(∞) = 0。"});
  const TransferFunction P = plant_6_3();
  struct Gains {
    double Kp, Ki, Kd;
  };
  const std::vector<Gains> sets{{1, 1, 0}, {4, 4, 0}, {10, 5, 1}, {10, 10, 0}};
  std::vector<std::vector<std::string>> rows;
  std::vector<ctl::Response> runs;
  std::vector<std::string> labels;
  const VectorXd t = ctl::time_grid(8.0, 0.005);
  for (const Gains& g : sets) {
    const TransferFunction C = ctl::tf(vec({g.Kd, g.Kp, g.Ki}), vec({1, 0}));
    const TransferFunction T = closed_loop(C, P);
    const ctl::StepInfo si = ctl::stepinfo(T);
    rows.push_back({fmt(g.Kp) + ", " + fmt(g.Ki) + ", " + fmt(g.Kd),
                    chapter::format_clusters(chapter::cluster_roots(ctl::pole(T)), 4),
                    chapter::format_clusters(chapter::cluster_roots(ctl::zero(T)), 4), fmt(si.rise_time, 3) + " s",
                    fmt(si.settling_time, 3) + " s", fmt(si.overshoot, 3) + " %"});
    runs.push_back(ctl::step(T, t));
    labels.push_back("Kp, Ki, Kd = " + fmt(g.Kp) + ", " + fmt(g.Ki) + ", " + fmt(g.Kd));
  }
  r.table({"Kp, Ki, Kd", r.tr({"poles", "極"}), r.tr({"zeros", "零点"}), r.tr({"rise", "立ち上がり"}),
           r.tr({"settling", "整定"}), r.tr({"overshoot", "オーバーシュート"})},
          rows);
  // The tuned set: Kp = Ki puts the PI zero -Ki/Kp on the plant pole -1, which cancels, leaving
  // Y/R = Kp/(s + Kp): first order, no overshoot, time constant 1/Kp.
  const Gains tuned{10, 10, 0};
  const TransferFunction C = ctl::tf(vec({tuned.Kd, tuned.Kp, tuned.Ki}), vec({1, 0}));
  const TransferFunction T = closed_loop(C, P);
  r.text({"Tuned: Kp = Ki = 10, Kd = 0. The PI zero -Ki/Kp = -1 cancels the plant pole -1:",
          "調整結果: Kp = Ki = 10, Kd = 0。PI の零点 -Ki/Kp = -1 が制御対象の極 -1 と相殺する:"},
         true);
  r.json("ex6_3_pid_gains", vec({tuned.Kp, tuned.Ki, tuned.Kd}));
  r.transfer_function("ex6_3_pid_T", "Y/R", T);
  const TransferFunction Tm = ctl::minreal(T);
  r.transfer_function("ex6_3_pid_T_minreal", {"minreal(Y/R)", "minreal(Y/R) (約分後)"}, Tm);
  r.complex_vector("ex6_3_pid_poles", {"closed-loop poles", "閉ループ極"}, chop(ctl::pole(T)));
  const ctl::StepInfo si = ctl::stepinfo(T);
  r.value("ex6_3_pid_rise_time", {"rise time (10→90 %)", "立ち上がり時間 (10→90 %)"}, si.rise_time, "s");
  r.value("ex6_3_pid_settling_time", {"settling time (2 %)", "整定時間 (2 %)"}, si.settling_time, "s");
  r.value("ex6_3_pid_overshoot", {"overshoot", "オーバーシュート"}, std::abs(si.overshoot) < 1e-9 ? 0.0 : si.overshoot, "%");
  r.value("ex6_3_pid_error", {"steady-state error 1 - G_cl(0)", "定常偏差 1 - G_cl(0)"},
          chop(VectorXd::Constant(1, 1.0 - ctl::dcgain(T)))(0));
  const double one = 1.0;
  r.figure(program::response_figure("ex6-3_pid_tuning", r.tr({"Exercise 6-3: PID step responses", "演習6-3 PID 制御のステップ応答"}),
                                runs, labels, "y", &one));
  r.conclusion({"the remaining pole -10 sets the speed (settling ≈ 4/10 s); larger gains are faster but need more input, "
                "and Kd > 0 makes Y/R bi-proper (a jump at t = 0)",
                "残る極 -10 が速さを決める (整定 ≈ 4/10 s)。ゲインを大きくすると速いが入力が大きくなる。"
                "Kd > 0 では Y/R の分子と分母が同次数になり t = 0 で跳びが生じる"});
}

struct Loop {
  std::string key;
  std::string label;
  TransferFunction L;
};

std::vector<Loop> exercise_6_4_list() {
  return {{"int", "1/s", ctl::tf(vec({1}), vec({1, 0}))},
          {"diff", "s", ctl::tf(vec({1, 0}), vec({1}))},
          {"lag1", "1/(s+1)", ctl::tf(vec({1}), vec({1, 1}))},
          {"lead1", "s+1", ctl::tf(vec({1, 1}), vec({1}))},
          {"second", "1/(s^2+s+1)", ctl::tf(vec({1}), vec({1, 1, 1}))},
          {"second_zero", "(s+1)/(s^2+s+1)", ctl::tf(vec({1, 1}), vec({1, 1, 1}))},
          {"third", "1/(s^3+s^2+s+2)", ctl::tf(vec({1}), vec({1, 1, 1, 2}))}};
}

// 6-4, 演習6-4: Bode diagrams of the list.
void bode_diagrams(Report& r) {
  r.section({"6-4 演習6-4"}, {"Frequency response and Bode diagrams", "周波数応答とボード線図"});
  r.text({"Gain 20 log10 |G(jω)| [dB] and phase ∠G(jω) [deg] (continuous from the lowest frequency) at ω = 0.1, 1, 10 rad/s:",
          "ゲイン 20 log10 |G(jω)| [dB] と位相 ∠G(jω) [deg] (低周波側から連続) の ω = 0.1, 1, 10 rad/s での値:"});
  const VectorXd w = vec({0.1, 1.0, 10.0});
  std::vector<std::vector<std::string>> rows;
  for (const Loop& l : exercise_6_4_list()) {
    const ctl::BodeData b = ctl::bode(l.L, w);
    const VectorXd mag = chop(b.mag_db, 1e-9), ph = chop(b.phase_deg, 1e-9);
    std::vector<std::string> row{l.label};
    for (Eigen::Index k = 0; k < w.size(); ++k) row.push_back(fmt(mag(k), 4) + " dB, " + fmt(ph(k), 4) + "°");
    rows.push_back(row);
    r.json("ex6_4_" + l.key + "_gain_db", mag);
    r.json("ex6_4_" + l.key + "_phase_deg", ph);
    const ctl::BodeData full = ctl::bode(l.L);
    if (l.L.is_proper()) {
      const ctl::Margins m = ctl::margin(l.L);
      const bool any = std::isfinite(m.wcg) || std::isfinite(m.wcp);
      r.figure(program::bode_figure("ex6-4_bode_" + l.key, "Bode: " + l.label, {full}, {l.label}, any ? &m : nullptr));
    } else {
      r.figure(program::bode_figure("ex6-4_bode_" + l.key, "Bode: " + l.label, {full}, {l.label}));
    }
  }
  r.table({"G(s)", "ω = 0.1", "ω = 1", "ω = 10"}, rows);
  r.conclusion({"1/s: -20 dB/decade and -90°; each pole adds -20 dB/decade and -90° above its corner, each zero the opposite",
                "1/s: -20 dB/dec, -90°。極は折点より高い周波数で -20 dB/dec と -90° を加え、零点はその逆"});
}

// 6-5: margin and allmargin of each loop of 演習6-4.
void margins(Report& r) {
  r.section("6-5", {"Phase margin and gain margin (図 6-4)", "位相余裕、ゲイン余裕"});
  r.text({"Each G of 演習6-4 as the open loop L of a unit negative feedback loop (図 6-3). gm = 1/|L(jω_cg)| where the "
          "phase is -180°; pm = 180° + ∠L(jω_cp) where |L| = 1 (∞: no such crossover).",
          "演習6-4 の各 G を単位負帰還の開ループ L (図 6-3) とする。gm = 1/|L(jω_cg)| (位相が -180° となる周波数)、"
          "pm = 180° + ∠L(jω_cp) (|L| = 1 となる周波数)。∞ は交点なし。"});
  std::vector<std::vector<std::string>> rows;
  for (const Loop& l : exercise_6_4_list()) {
    const std::string key = "ex6_5_" + l.key;
    if (!l.L.is_proper()) {
      rows.push_back({l.label, "—", "—", "—", "—", "—", r.tr({"improper: no margins", "非プロパー: 余裕は定義しない"})});
      r.json(key + "_proper", false);
      continue;
    }
    const ctl::Margins m = ctl::margin(l.L);
    const ctl::AllMargins all = ctl::allmargin(l.L);
    const bool cl_stable = ctl::is_stable(ctl::feedback(l.L, gain(1.0)));
    rows.push_back({l.label, fmt(m.gm), fmt(m.gm_db(), 4, " dB"), fmt(m.pm, 4, "°"), fmt(m.wcg), fmt(m.wcp),
                    r.tr(cl_stable ? Text{"stable", "安定"} : Text{"unstable", "不安定"}) +
                        (all.stable == cl_stable ? "" : " (allmargin disagrees)")});
    r.json(key + "_proper", true);
    r.json(key + "_gm", m.gm);
    r.json(key + "_gm_db", m.gm_db());
    r.json(key + "_pm", m.pm);
    r.json(key + "_wcg", m.wcg);
    r.json(key + "_wcp", m.wcp);
    r.json(key + "_closed_loop_stable", all.stable);
    r.json(key + "_all_pm", all.phase_margins);
    r.json(key + "_all_wcp", all.pm_frequencies);
    r.json(key + "_all_gm", all.gain_margins);
    r.json(key + "_all_wcg", all.gm_frequencies);
  }
  r.table({"L(s)", "gm", "gm [dB]", "pm", "ω_cg [rad/s]", "ω_cp [rad/s]", r.tr({"closed loop", "閉ループ"})}, rows);

  // 1/(s³ + s² + s + 2): two gain crossovers.
  const TransferFunction L = ctl::tf(vec({1}), vec({1, 1, 1, 2}));
  const ctl::AllMargins all = ctl::allmargin(L);
  const ctl::Margins m = ctl::margin(L);
  r.text({"L = 1/(s³ + s² + s + 2) in detail (allmargin): every crossover.", "L = 1/(s³ + s² + s + 2) の詳細 (allmargin): 全ての交点。"},
         true);
  rows.clear();
  for (Eigen::Index k = 0; k < all.pm_frequencies.size(); ++k)
    rows.push_back({r.tr({"gain crossover |L| = 1", "ゲイン交点 |L| = 1"}), fmt(all.pm_frequencies(k), 6),
                    "pm = " + fmt(all.phase_margins(k), 5) + "°"});
  for (Eigen::Index k = 0; k < all.gm_frequencies.size(); ++k)
    rows.push_back({r.tr({"phase crossover ∠L = -180°", "位相交点 ∠L = -180°"}), fmt(all.gm_frequencies(k), 6),
                    "gm = " + fmt(all.gain_margins(k), 5)});
  if (all.gm_frequencies.size() == 0)
    rows.push_back({r.tr({"phase crossover ∠L = -180°", "位相交点 ∠L = -180°"}), r.tr({"none", "なし"}), "gm = ∞"});
  r.table({r.tr({"crossover", "交点"}), "ω [rad/s]", r.tr({"margin", "余裕"})}, rows);
  r.text({"|L(jω)| = 1 ⟺ ω⁶ - ω⁴ - 3ω² + 3 = (ω² - 1)(ω⁴ - 3) = 0: ω = 1 (L = +1, phase 0°) and ω = 3^(1/4) ≈ 1.316. "
          "L(jω) is real only at ω = 0 and ω = 1, where it is positive, so the phase never reaches -180°.",
          "|L(jω)| = 1 ⟺ ω⁶ - ω⁴ - 3ω² + 3 = (ω² - 1)(ω⁴ - 3) = 0: ω = 1 (L = +1、位相 0°) と ω = 3^(1/4) ≈ 1.316。"
          "L(jω) が実数となるのは ω = 0, 1 のみで、いずれも正なので位相は -180° に達しない。"},
         true);
  r.value("ex6_5_third_margin_pm", {"margin(): pm", "margin(): pm"}, m.pm, "deg");
  r.value("ex6_5_third_margin_wcp", {"margin(): ω_cp", "margin(): ω_cp"}, m.wcp, "rad/s");
  r.text({"margin() reports, as MATLAB does, the phase margin closest to 0° (the crossover nearest to instability) and "
          "the gain margin closest to 0 dB; allmargin lists them all. The closed loop has the characteristic "
          "polynomial s³ + s² + s + 3 (1·1 < 3: two roots in the right half plane), and the open loop itself has two "
          "unstable poles, so the Bode margins alone do not decide stability here (Nyquist's criterion counts the "
          "open-loop RHP poles).",
          "margin() は MATLAB と同様に 0° に最も近い位相余裕 (最も不安定に近い交点) と 0 dB に最も近いゲイン余裕を返す。"
          "全ての交点は allmargin が与える。閉ループの特性多項式は s³ + s² + s + 3 (1·1 < 3 なので右半平面に根 2 個)。"
          "開ループ自体が不安定な極を 2 個もつので、ここではボード線図の余裕だけでは安定性を判定できない "
          "(ナイキストの判別法では開ループの不安定極の数を数える)。"},
         true);
  const ctl::RouthTable R = ctl::routh(vec({1, 1, 1, 3}));
  r.integer("ex6_5_third_closed_loop_rhp",
            {"closed-loop poles with Re > 0 (Routh of s³ + s² + s + 3)", "閉ループの不安定極の数 (s³ + s² + s + 3 のラウス表)"},
            R.sign_changes);
  const bool unstable = R.sign_changes > 0;
  r.conclusion({"pm = " + fmt(m.pm) + "°" + (unstable ? ": the loop 1/(s³ + s² + s + 2) is unstable when closed"
                                                      : ": the closed loop is stable"),
                "位相余裕 " + fmt(m.pm) + "°" + (unstable ? ": 1/(s³ + s² + s + 2) のループを閉じると不安定"
                                                          : ": 閉ループは安定")});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch06_output_feedback",
      {"Output feedback: stabilization, steady-state error, PID, Bode, margins", "出力フィードバック制御"},
      "6-1 .. 6-5, (6-1)-(6-10), 例6-1, 6-2, 6-3, 演習6-1 .. 6-4",
      {{"ex6_1_K, ex6_1_poles", "gains K and closed-loop poles 0.5 - K of 例 6-1"},
       {"ex6_2_K", "gains of 例 6-2"},
       {"ex6_2_error_formula, ex6_2_error_dcgain, ex6_2_error_simulated",
        "steady-state error (K-1.5)/(K-0.5), 1 - G_cl(0), 1 - y(40) for a unit step"},
       {"ex6_3_plant", "1/(s+1), the loop of 例 6-1 with K = 1.5"},
       {"ex6_3_error_formula, ex6_3_error_dcgain, ex6_3_error_simulated",
        "steady-state errors for P (Kp = 1), P (Kp = 4), I (Ki = 1), D (Kd = 1)"},
       {"ex6_3_pid_gains", "tuned (Kp, Ki, Kd) of 演習6-3"},
       {"ex6_3_pid_T, ex6_3_pid_T_minreal", "its closed loop Y/R, and after minreal"},
       {"ex6_3_pid_poles, ex6_3_pid_rise_time, ex6_3_pid_settling_time, ex6_3_pid_overshoot, ex6_3_pid_error",
        "closed-loop poles, stepinfo (s, s, %) and steady-state error"},
       {"ex6_4_<L>_gain_db, ex6_4_<L>_phase_deg", "Bode values at ω = 0.1, 1, 10 for L = int (1/s), diff (s), lag1 "
                                                  "(1/(s+1)), lead1 (s+1), second, second_zero, third"},
       {"ex6_5_<L>_proper", "false for the improper s and s+1 (no margins)"},
       {"ex6_5_<L>_gm, _gm_db, _pm, _wcg, _wcp", "margin(): gm (absolute), gm in dB, pm [deg], ω_cg, ω_cp [rad/s]"},
       {"ex6_5_<L>_all_pm, _all_wcp, _all_gm, _all_wcg", "allmargin(): every crossover"},
       {"ex6_5_<L>_closed_loop_stable", "allmargin's closed-loop stability"},
       {"ex6_5_third_margin_pm, ex6_5_third_margin_wcp", "margin() of 1/(s^3+s^2+s+2)"},
       {"ex6_5_third_closed_loop_rhp", "closed-loop poles with Re > 0 of 1/(s^3+s^2+s+2)"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("6", {"Output feedback control", "出力フィードバック制御"});
    example_6_1(r);
    example_6_2(r);
    example_6_3(r);
    exercise_6_3(r);
    bode_diagrams(r);
    margins(r);
  });
}
