// Chapter 6 出力フィードバック制御 (output feedback): stabilization by feedback (6-1)-(6-3), the
// steady-state error (6-4), P, I, D control (6-5)-(6-10), the Bode diagram (6-4 節) and the gain and
// phase margins (6-5 節) of the loop of 例 6-1. 演習6-1 .. 6-4 are walked through where the lecture
// places them, with the reference solution when solutions/ is built (chapter_exercise.hpp).
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <ctl/ctl.hpp>

#include <cmath>

#include "chapter_exercise.hpp"
#include "chapter_tools.hpp"

using ctl::vec;
using program::Report;
using program::Text;
using ctl::TransferFunction;
using Eigen::VectorXd;

namespace {

TransferFunction gain(double K) { return ctl::tf(vec({K}), vec({1})); }

// The gain K = 1.5 of 例 6-2 and 例 6-3 (zero steady-state error, (6-4)).
constexpr double kGain = 1.5;

// The plant of 例 6-1 (6-1): 1/(s - 0.5).
TransferFunction plant_6_1() { return ctl::tf(vec({1}), vec({1, -0.5})); }

// The plant of 例 6-3: the loop of 例 6-1 closed with K = 1.5, 1/(s - 0.5 + 1.5) = 1/(s + 1).
TransferFunction plant_6_3() { return ctl::feedback(plant_6_1(), gain(kGain)); }

// Unit negative feedback around C(s)P(s) (図 6-2): Y/R = CP/(1 + CP).
TransferFunction closed_loop(const TransferFunction& C, const TransferFunction& P) {
  return ctl::feedback(ctl::series(C, P), gain(1.0));
}

std::string fmt(double x, int digits = 4, const std::string& unit = "") {
  if (std::isinf(x)) return x > 0 ? "∞" : "-∞";
  if (std::isnan(x)) return "—";
  return program::format_number(x, digits) + unit;
}

// 例 6-1, (6-1)-(6-3): u = r - K y stabilizes 1/(s - 0.5) for K > 0.5; the K = 1.5 of 例 6-2, 6-3.
void example_6_1(Report& r) {
  r.section({"6-1 例6-1"}, {"Stabilisation by feedback: 1/(s - 0.5) with u = r - K y (6-1)-(6-3)",
                           "フィードバック制御による安定化 (一次系)"});
  const TransferFunction G = plant_6_1();
  r.transfer_function("eq6_1_G", {"(6-1) G(s)", "(6-1) G(s)"}, G);
  r.complex_vector("eq6_1_poles", {"pole", "極"}, ctl::pole(G));
  r.text({"u = r - K y (6-2) gives Y/R = 1/(s - 0.5 + K) (6-3), the pole 0.5 - K: the loop is stable for K > 0.5. "
          "With the K = " + program::format_number(kGain) + " of 例 6-2 and 例 6-3:",
          "u = r - K y (6-2) とすると Y/R = 1/(s - 0.5 + K) (6-3)、極は 0.5 - K: K > 0.5 で安定。"
          "例 6-2, 例 6-3 の K = " + program::format_number(kGain) + " では:"});
  const TransferFunction T = ctl::feedback(G, gain(kGain));
  r.value("eq6_2_K", {"K of (6-2)", "(6-2) の K"}, kGain);
  r.transfer_function("eq6_3_T", {"(6-3) Y/R", "(6-3) Y/R"}, T);
  r.complex_vector("eq6_3_poles", {"closed-loop pole 0.5 - K", "閉ループ極 0.5 - K"}, ctl::pole(T));
  r.conclusion({"K > 0.5 moves the pole 0.5 - K into the left half plane: the unstable plant is stabilized",
                "K > 0.5 で極 0.5 - K は左半平面に移り、不安定な制御対象が安定化される"});
  chapter::exercise_items(r, {"1"});
}

// 例 6-2, (6-4): the steady-state error (K - 1.5)/(K - 0.5)·r, 0 for the lecture's K = 1.5.
void example_6_2(Report& r) {
  r.section({"6-2 例6-2"}, {"Steady-state error of the loop of 例 6-1 (6-4)", "定常偏差 (一次系のフィードバック制御)"});
  r.text({"By the final value theorem e(∞) = lim s(R - Y) = (K - 1.5)/(K - 0.5)·r (6-4) for a step of size r; K = 1.5 "
          "makes it 0. Checked for r = 1 against 1 - G_cl(0) and a simulation to t = 40 s:",
          "最終値の定理より e(∞) = lim s(R - Y) = (K - 1.5)/(K - 0.5)·r (6-4) (大きさ r のステップ)。K = 1.5 で 0 になる。"
          "r = 1 で 1 - G_cl(0) および t = 40 s までのシミュレーションと比較:"});
  const TransferFunction T = ctl::feedback(plant_6_1(), gain(kGain));
  const VectorXd t = ctl::time_grid(40.0, 0.01);
  r.value("eq6_4_K", "K", kGain);
  r.value("eq6_4_error_formula", {"(K - 1.5)/(K - 0.5)", "(K - 1.5)/(K - 0.5)"}, (kGain - 1.5) / (kGain - 0.5));
  r.value("eq6_4_error_dcgain", {"1 - G_cl(0)", "1 - G_cl(0)"}, 1.0 - ctl::dcgain(T));
  r.value("eq6_4_error_simulated", {"simulated 1 - y(40)", "シミュレーション 1 - y(40)"}, 1.0 - ctl::step(T, t).y(t.size() - 1, 0));
  r.conclusion({"K = 1.5 makes the steady-state error 0, but then the pole is fixed at -1: speed and accuracy conflict",
                "K = 1.5 で定常偏差は 0 になるが、極は -1 に固定される: 速応性と定常偏差は両立しない"});
}

// 例 6-3, (6-5)-(6-10): P, I and D control of 1/(s + 1), each with the gain 1.
void example_6_3(Report& r) {
  r.section({"6-3 例6-3"}, {"P, I and D control of 1/(s + 1) (6-5)-(6-10)", "過渡応答の改善 (PID 制御)"});
  const TransferFunction P = plant_6_3();
  r.transfer_function("eq6_3_plant", {"P(s) (例 6-1 with K = 1.5)", "P(s) (例 6-1 で K = 1.5)"}, P);
  r.text({"The errors (6-8)-(6-10) for r = 1 with unit gains K_P = K_I = K_D = 1, each against 1 - G_cl(0) and a "
          "simulation to t = 40 s:",
          "単位ゲイン K_P = K_I = K_D = 1、r = 1 での定常偏差 (6-8)-(6-10) を 1 - G_cl(0) および t = 40 s までの"
          "シミュレーションと比較:"});
  struct Control {
    Text name;
    TransferFunction C;
    double error;  // the lecture's closed form for r = 1
    std::string formula;
  };
  const std::vector<Control> controls{{{"P (6-5)", "比例 (6-5)"}, gain(1.0), 1.0 / (1.0 + 1.0), "1/(1 + K_P) (6-8)"},
                                      {{"I (6-6)", "積分 (6-6)"}, ctl::tf(vec({1}), vec({1, 0})), 0.0, "0 (6-9)"},
                                      {{"D (6-7)", "微分 (6-7)"}, ctl::tf(vec({1, 0}), vec({1})), 1.0, "r (6-10)"}};
  const VectorXd t = ctl::time_grid(40.0, 0.01);
  VectorXd formula(3), final_value(3), simulated(3);
  std::vector<ctl::Response> runs;
  std::vector<std::string> labels;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < controls.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const TransferFunction T = closed_loop(controls[k].C, P);
    const ctl::Response resp = ctl::step(T, t);
    formula(kk) = controls[k].error;
    final_value(kk) = 1.0 - ctl::dcgain(T);
    // the slowest closed-loop mode has decayed to about e^{-20} ≈ 2e-9 at t = 40 s
    simulated(kk) = 1.0 - resp.y(t.size() - 1, 0);
    rows.push_back({r.tr(controls[k].name), chapter::ratio(T.num, T.den), controls[k].formula + " = " + fmt(formula(kk)),
                    fmt(final_value(kk), 6), fmt(simulated(kk), 6)});
    runs.push_back(resp);
    labels.push_back(r.tr(controls[k].name));
  }
  r.table({"C(s)", "Y/R", r.tr({"e(∞) (lecture)", "e(∞) (講義)"}), "1 - G_cl(0)", r.tr({"simulated e(40)", "シミュレーション e(40)"})},
          rows);
  r.json("eq6_5_7_gains", vec({1, 1, 1}));
  r.json("eq6_8_10_error_formula", formula);
  r.json("eq6_8_10_error_dcgain", final_value);
  r.json("eq6_8_10_error_simulated", simulated);
  const double one = 1.0;
  r.figure(program::response_figure("fig6-3_p_i_d_steps", r.tr({"Example 6-3: P, I and D control of 1/(s + 1)", "例 6-3 P, I, D 制御のステップ応答"}),
                                runs, labels, "y", &one));
  r.conclusion({"integral control removes the steady-state error whatever its gain; D alone does not track at all",
                "積分制御はゲインによらず定常偏差を 0 にする。微分制御だけでは目標値に追従しない"});
  chapter::exercise_items(r, {"2", "3"});
}

// The open loop of 例 6-1 with K = 2, L = K·G = 2/(s - 0.5) (図 6-3), for 6-4 and 6-5.
constexpr double kLoopGain = 2.0;
TransferFunction loop_6_1() { return ctl::series(gain(kLoopGain), plant_6_1()); }

// 6-4: the Bode diagram of the loop of 例 6-1.
void bode_diagram(Report& r) {
  r.section("6-4", {"Frequency response and the Bode diagram", "周波数応答とボード線図"});
  const TransferFunction L = loop_6_1();
  r.transfer_function("bode_L", {"L(s) = K G(s) of 例 6-1, K = 2", "例 6-1 の L(s) = K G(s)、K = 2"}, L);
  r.text({"Gain 20 log10 |L(jω)| [dB] and phase ∠L(jω) [deg] (continuous from the lowest frequency):",
          "ゲイン 20 log10 |L(jω)| [dB] と位相 ∠L(jω) [deg] (低周波側から連続):"});
  const VectorXd w = vec({0.1, 1.0, 10.0});
  const ctl::BodeData b = ctl::bode(L, w);
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < w.size(); ++k) rows.push_back({fmt(w(k)), fmt(b.mag_db(k), 4) + " dB", fmt(b.phase_deg(k), 4) + "°"});
  r.table({"ω [rad/s]", r.tr({"gain", "ゲイン"}), r.tr({"phase", "位相"})}, rows);
  r.json("bode_w", w);
  r.json("bode_gain_db", b.mag_db);
  r.json("bode_phase_deg", b.phase_deg);
  const ctl::Margins m = ctl::margin(L);
  r.figure(program::bode_figure("fig6-4_bode_loop_6_1", "Bode: 2/(s - 0.5)", {ctl::bode(L)}, {"2/(s - 0.5)"}, &m));
  r.conclusion({"the unstable pole 0.5 starts the phase at -180° and lifts it by +90° above its corner 0.5 rad/s; the gain "
                "falls by 20 dB/decade there",
                "不安定な極 0.5 のため位相は -180° から始まり、折点 0.5 rad/s より上で +90° 上がる。ゲインはそこから -20 dB/dec で下がる"});
}

// 6-5: the margins of the same loop: a gain margin below 1 although the closed loop is stable.
void margins(Report& r) {
  r.section("6-5", {"Phase margin and gain margin (図 6-4)", "位相余裕、ゲイン余裕"});
  r.text({"L(s) = 2/(s - 0.5) as the open loop of a unit negative feedback loop (図 6-3): gm = 1/|L(jω_cg)| where the "
          "phase is -180°, pm = 180° + ∠L(jω_cp) where |L| = 1 (margin, as MATLAB; allmargin lists every crossover):",
          "L(s) = 2/(s - 0.5) を単位負帰還の開ループ (図 6-3) とする。gm = 1/|L(jω_cg)| (位相が -180° となる周波数)、"
          "pm = 180° + ∠L(jω_cp) (|L| = 1 となる周波数)。margin は MATLAB と同じ、allmargin は全ての交点:"});
  const TransferFunction L = loop_6_1();
  const ctl::Margins m = ctl::margin(L);
  const ctl::AllMargins all = ctl::allmargin(L);
  r.value("margin_gm", {"gain margin gm", "ゲイン余裕 gm"}, m.gm);
  r.value("margin_gm_db", {"gain margin [dB]", "ゲイン余裕 [dB]"}, m.gm_db(), "dB");
  r.value("margin_wcg", {"phase crossover ω_cg (L(0) = -4)", "位相交点 ω_cg (L(0) = -4)"}, m.wcg, "rad/s");
  r.value("margin_pm", {"phase margin pm", "位相余裕 pm"}, m.pm, "deg");
  r.value("margin_wcp", {"gain crossover ω_cp", "ゲイン交点 ω_cp"}, m.wcp, "rad/s");
  r.json("margin_all_gm", all.gain_margins);
  r.json("margin_all_wcg", all.gm_frequencies);
  r.json("margin_all_pm", all.phase_margins);
  r.json("margin_all_wcp", all.pm_frequencies);
  r.flag("margin_closed_loop_stable", {"closed loop L/(1 + L)", "閉ループ L/(1 + L)"}, all.stable, {"stable", "安定"},
         {"unstable", "不安定"});
  r.integer("margin_open_loop_rhp_poles", {"open-loop poles with Re > 0", "開ループの不安定極の数"},
            (ctl::pole(L).real().array() > 0.0).count());
  r.text({"|L(jω)| = 1 at ω = √3.75 with ∠L = -180° + atan(2√3.75), so pm = atan(2√3.75) ≈ 75.5°; the phase is -180° at "
          "ω = 0, where |L(0)| = 4: gm = 1/4 (-12 dB). The usual reading (gm < 1: unstable) fails, because the open loop has "
          "an unstable pole (Nyquist's criterion counts it): here gm = 1/4 says the gain may be lowered by the factor 4, to "
          "the stability limit K = 0.5 of 例 6-1.",
          "|L(jω)| = 1 となるのは ω = √3.75、そこで ∠L = -180° + atan(2√3.75) なので pm = atan(2√3.75) ≈ 75.5°。位相が -180° "
          "となるのは ω = 0 で |L(0)| = 4: gm = 1/4 (-12 dB)。「gm < 1 なら不安定」という読み方はここでは成り立たない: 開ループが"
          "不安定な極をもつ (ナイキストの判別法ではその数を数える)。gm = 1/4 はゲインを 1/4 倍、すなわち例 6-1 の安定限界 K = 0.5 まで"
          "下げられることを表す。"},
         true);
  r.conclusion({"with an unstable open loop the margins must be read with Nyquist's criterion; here the closed loop is "
                "stable for every gain above K = 0.5",
                "開ループが不安定なときは余裕をナイキストの判別法とあわせて読む必要がある。ここでは K = 0.5 より大きい全てのゲインで"
                "閉ループは安定"});
  chapter::exercise_items(r, {"4"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch06_output_feedback",
      {"Output feedback: stabilization, steady-state error, PID, Bode, margins", "出力フィードバック制御"},
      "6-1 .. 6-5, (6-1)-(6-10), 例6-1, 6-2, 6-3, 演習6-1 .. 6-4 (with solutions/)",
      {{"eq6_1_G, eq6_1_poles", "the plant 1/(s - 0.5) of 例 6-1 (6-1) and its pole"},
       {"eq6_2_K, eq6_3_T, eq6_3_poles", "the gain K = 1.5 of u = r - Ky (6-2), the closed loop (6-3) and its pole 0.5 - K"},
       {"eq6_4_K, eq6_4_error_formula, eq6_4_error_dcgain, eq6_4_error_simulated",
        "例 6-2: steady-state error (K-1.5)/(K-0.5), 1 - G_cl(0), 1 - y(40) for a unit step, K = 1.5"},
       {"eq6_3_plant", "1/(s+1), the loop of 例 6-1 with K = 1.5"},
       {"eq6_5_7_gains", "例 6-3: the gains (K_P, K_I, K_D) = (1, 1, 1) of P (6-5), I (6-6), D (6-7) control"},
       {"eq6_8_10_error_formula, eq6_8_10_error_dcgain, eq6_8_10_error_simulated",
        "steady-state errors [P, I, D] (6-8)-(6-10): closed form, 1 - G_cl(0), 1 - y(40)"},
       {"bode_L, bode_w, bode_gain_db, bode_phase_deg", "6-4: the loop 2/(s - 0.5) of 例 6-1 and its Bode data at ω = 0.1, 1, 10"},
       {"margin_gm, margin_gm_db, margin_wcg, margin_pm, margin_wcp", "6-5: margin() of that loop (gm absolute and in dB, pm [deg], ω [rad/s])"},
       {"margin_all_gm, margin_all_wcg, margin_all_pm, margin_all_wcp", "allmargin(): every crossover"},
       {"margin_closed_loop_stable, margin_open_loop_rhp_poles", "the closed loop's stability and the open loop's unstable poles"},
       {"exercise", "演習6 walked through: {program, items {K: the items of ex06_solution}} with solutions/, "
                    "otherwise {program: ex06, reference: absent}"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("6", {"Output feedback control", "出力フィードバック制御"});
    example_6_1(r);
    example_6_2(r);
    example_6_3(r);
    bode_diagram(r);
    margins(r);
  });
}
