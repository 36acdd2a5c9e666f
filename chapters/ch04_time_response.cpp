// Chapter 4 システムの時間応答 (time response): the general solution (4-2) and the matrix
// exponential (4-3)-(4-8) of the example system of 3-6, first-order step responses (図 4-1) and
// modes (4-13)-(4-18); 演習4-1 .. 4-4 (ex04) where the lecture sets them (chapter_exercise.hpp).
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <cmath>

#include "chapter_exercise.hpp"
#include "chapter_tools.hpp"

using chapter::chop;
using ctl::vec;
using program::Report;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// The example system of 3-6 (G(s) = 1/(s² + 3s + 2)), used for 4-1 and 4-3.
MatrixXd example_A() {
  MatrixXd A(2, 2);
  A << 0, 1, -2, -3;
  return A;
}

// e^{At} of A = [0 1; -2 -3] in closed form: the eigenvalues are -1 and -2, and by
// Cayley-Hamilton e^{At} = (2e^{-t} - e^{-2t}) I + (e^{-t} - e^{-2t}) A.
MatrixXd closed_form_expAt(double t) {
  return (2.0 * std::exp(-t) - std::exp(-2.0 * t)) * MatrixXd::Identity(2, 2) + (std::exp(-t) - std::exp(-2.0 * t)) * example_A();
}

// (4-2)-(4-4): e^{At}, its value at t = 0 and its closed form.
void exponential(Report& r) {
  r.section("4-1", {"General solution of the state equation (4-2) and e^{At} (4-3)", "状態方程式の一般解と指数関数行列"});
  r.text({"x(t) = e^{At} x(0) + ∫₀ᵗ e^{A(t-τ)} B u(τ) dτ (4-2), e^{At} = I + At/1! + (At)²/2! + ... (4-3). "
          "For the example of 3-6, A = [0 1; -2 -3]:",
          "x(t) = e^{At} x(0) + ∫₀ᵗ e^{A(t-τ)} B u(τ) dτ (4-2)、e^{At} = I + At/1! + (At)²/2! + ... (4-3)。"
          "3-6 の例 A = [0 1; -2 -3] では:"});
  const MatrixXd A = example_A();
  r.matrix("", "A", A);
  r.matrix("eq4_4_expm_t0", "e^{A·0} = expm(0·A)", chop(ctl::expm(0.0 * A)));
  r.text({"Closed form (eigenvalues -1, -2, Cayley-Hamilton): e^{At} = (2e^{-t} - e^{-2t}) I + (e^{-t} - e^{-2t}) A. At t = 1:",
          "解析解 (固有値 -1, -2, ケーリー・ハミルトン): e^{At} = (2e^{-t} - e^{-2t}) I + (e^{-t} - e^{-2t}) A。t = 1 では:"});
  const MatrixXd E1 = ctl::expm(A);
  r.matrix("eq4_3_expm_t1", "e^{A·1} = expm(A)", E1);
  r.value("eq4_3_closed_form_error", {"max |expm - closed form|", "max |expm - 解析解|"},
          (E1 - closed_form_expAt(1.0)).cwiseAbs().maxCoeff());
  r.conclusion({"(4-4): e^{A·0} = I; expm agrees with the closed form to rounding level",
                "(4-4): e^{A·0} = I。expm は解析解と丸め誤差の範囲で一致する"});
}

// (4-5), (4-7), (4-8): inverse, derivative and integral of e^{At} at t = 1.
void inverse_derivative_integral(Report& r) {
  r.section("4-1", {"(4-5) inverse, (4-7) derivative and (4-8) integral of e^{At} at t = 1",
                    "(4-5) 逆行列、(4-7) 微分、(4-8) 積分 (t = 1)"});
  const MatrixXd A = example_A();
  const double t = 1.0;
  const MatrixXd I = MatrixXd::Identity(2, 2);
  const MatrixXd E = ctl::expm(A * t);
  // The inverse is the object of (4-5) here, so it is formed (LU with partial pivoting).
  const MatrixXd E_inv = E.partialPivLu().solve(I);
  const MatrixXd E_minus = ctl::expm(-A * t);
  r.matrix("", "(e^{At})^-1", chop(E_inv));
  r.matrix("", "e^{-At}", chop(E_minus));
  r.value("eq4_5_error", {"(4-5) max difference", "(4-5) 最大差"}, (E_inv - E_minus).cwiseAbs().maxCoeff());

  // Central difference of e^{At}: truncation error h²/6·‖A³e^{At}‖ ≈ 1e-10 for h = 1e-5.
  const double h = 1e-5;
  const MatrixXd dE = (ctl::expm(A * (t + h)) - ctl::expm(A * (t - h))) / (2.0 * h);
  r.matrix("", {"(e^{A(t+h)} - e^{A(t-h)})/2h, h = 1e-5", "(e^{A(t+h)} - e^{A(t-h)})/2h, h = 1e-5"}, chop(dE, 1e-9));
  r.matrix("", "A e^{At}", chop(A * E));
  r.value("eq4_7_error",
          {"(4-7) max difference (the truncation error of the difference quotient)", "(4-7) 最大差 (差分商の打ち切り誤差)"},
          (dE - A * E).cwiseAbs().maxCoeff());

  // ∫₀ᵗ e^{Aτ}dτ is the upper-right block of exp([A I; 0 0]t) (Van Loan 1978).
  MatrixXd M = MatrixXd::Zero(4, 4);
  M.topLeftCorner(2, 2) = A;
  M.topRightCorner(2, 2) = I;
  const MatrixXd integral = ctl::expm(M * t).topRightCorner(2, 2);
  r.matrix("", {"A ∫₀ᵗ e^{Aτ} dτ (from expm([A I; 0 0] t))", "A ∫₀ᵗ e^{Aτ} dτ (expm([A I; 0 0] t) から)"},
           chop(A * integral));
  r.matrix("", "e^{At} - I", chop(E - I));
  r.value("eq4_8_error", {"(4-8) max difference", "(4-8) 最大差"}, (A * integral - (E - I)).cwiseAbs().maxCoeff());
  r.conclusion({"(4-5), (4-7), (4-8) hold to rounding level (4-7: to the accuracy of the difference quotient)",
                "(4-5), (4-7), (4-8) は丸め誤差の範囲で成り立つ ((4-7) は差分商の精度で)"});
}

// (4-6), (4-14), (4-16): e^{At} = L⁻¹((sI - A)⁻¹), entry by entry through residue.
void laplace_of_resolvent(Report& r) {
  r.section("4-1", {"(4-6): e^{At} = L⁻¹((sI - A)⁻¹), each entry by partial fractions",
                    "(4-6): e^{At} = L⁻¹((sI - A)⁻¹) (各要素を部分分数展開)"});
  const MatrixXd A = example_A();
  const MatrixXd I = MatrixXd::Identity(2, 2);
  const VectorXd t = vec({0.5, 1.0, 2.0});
  MatrixXd at_one(2, 2);
  double worst = 0.0;
  std::vector<std::vector<std::string>> rows;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      // Entry (i, j) of (sI - A)⁻¹ = e_iᵀ (sI - A)⁻¹ e_j: the transfer function of (A, e_j, e_iᵀ).
      const ctl::TransferFunction Gij = ctl::ss2tf(ctl::ss(A, I.col(j), I.row(i), MatrixXd::Zero(1, 1)));
      const ctl::Residue res = ctl::residue(Gij.num, Gij.den);
      const VectorXd f = ctl::impulse_from_residues(res, t);
      for (Eigen::Index k = 0; k < t.size(); ++k)
        worst = std::max(worst, std::abs(f(k) - ctl::expm(A * t(k))(i, j)));
      at_one(i, j) = f(1);
      std::string terms;
      for (Eigen::Index k = 0; k < res.residues.size(); ++k)
        terms += (k ? ",  " : "") + program::format_complex(chop(res.residues)(k), 4) + " @ " +
                 program::format_complex(chop(res.poles)(k), 4);
      rows.push_back({"(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")",
                      chapter::ratio(Gij.num, Gij.den), terms,
                      program::format_number(f(1), 6), program::format_number(ctl::expm(A)(i, j), 6)});
    }
  r.text({"adj(sI - A)/|sI - A| (4-14) with |sI - A| = s² + 3s + 2; residue r @ pole p means r/(s - p) ⟷ r e^{pt}:",
          "adj(sI - A)/|sI - A| (4-14)、|sI - A| = s² + 3s + 2。「留数 r @ 極 p」は r/(s - p) ⟷ r e^{pt}:"});
  r.table({r.tr({"entry", "要素"}), "(sI - A)^-1", r.tr({"residue @ pole", "留数 @ 極"}), "L^-1 at t = 1",
           "e^{A}"},
          rows);
  r.matrix("eq4_6_laplace_t1", {"L⁻¹((sI - A)⁻¹) at t = 1", "L⁻¹((sI - A)⁻¹) (t = 1)"}, at_one);
  r.value("eq4_6_error", {"max |L⁻¹ - expm| at t = 0.5, 1, 2", "max |L⁻¹ - expm| (t = 0.5, 1, 2)"}, worst);
  r.conclusion({"(4-6) holds: every entry of e^{At} is a sum of the modes e^{-t}, e^{-2t} of the poles of (sI - A)⁻¹",
                "(4-6) が成り立つ: e^{At} の各要素は (sI - A)⁻¹ の極のモード e^{-t}, e^{-2t} の和"});
}

// 4-2, 図 4-1: step responses of a/(s + a), a = 1, 5 (the lecture writes 1/(s + a); see ERRATA.md).
void first_order_step(Report& r) {
  r.section("4-2", {"Poles and the time response: first-order step responses (図 4-1)", "システムの極と時間応答 (一次系のステップ応答)"});
  r.text({"G(s) = a/(s + a) has the pole s = -a and the step response y(t) = 1 - e^{-at}. (The lecture writes "
          "1/(s + a), whose step response is (1 - e^{-at})/a; the gain a gives the steady value 1 of 図 4-1, see ERRATA.md.)",
          "G(s) = a/(s + a) の極は s = -a、ステップ応答は y(t) = 1 - e^{-at}。(講義の 1/(s + a) のステップ応答は "
          "(1 - e^{-at})/a。図 4-1 の定常値 1 となるのはゲイン a をかけた a/(s + a): ERRATA.md)"});
  const VectorXd a = vec({1.0, 5.0});
  const VectorXd t = ctl::time_grid(5.0, 0.01);
  std::vector<ctl::Response> runs;
  std::vector<std::string> labels;
  VectorXd poles(2), settling(2);
  double worst = 0.0;
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    const ctl::TransferFunction G = ctl::tf(vec({a(k)}), vec({1, a(k)}));
    const ctl::Response resp = ctl::step(G, t);
    const VectorXd exact = (1.0 - (-a(k) * t.array()).exp()).matrix();
    worst = std::max(worst, (resp.y.col(0) - exact).cwiseAbs().maxCoeff());
    poles(k) = ctl::pole(G)(0).real();
    settling(k) = ctl::stepinfo(resp.y.col(0), t, 1.0).settling_time;
    rows.push_back({program::format_number(a(k)), program::format_number(poles(k)), program::format_number(1.0 / a(k), 4) + " s",
                    program::format_number(settling(k), 4) + " s"});
    runs.push_back(resp);
    labels.push_back("a = " + program::format_number(a(k)));
  }
  r.table({"a", r.tr({"pole", "極"}), r.tr({"time constant 1/a", "時定数 1/a"}),
           r.tr({"2 % settling time", "2 % 整定時間"})},
          rows);
  r.json("fig4_1_pole", poles);
  r.json("fig4_1_settling_time", settling);
  r.value("fig4_1_max_error", {"max |step - (1 - e^{-at})|", "max |step - (1 - e^{-at})|"}, worst);
  const double one = 1.0;
  r.figure(program::response_figure("fig4-1_first_order_step",
                                r.tr({"Fig. 4-1 step responses of a/(s + a)", "図 4-1 一次系のステップ応答"}), runs, labels,
                                "y", &one));
  r.conclusion({"the pole -5 lies further left than -1: that response reaches the steady value 1 five times faster",
                "極 -5 は -1 より左にあり、定常値 1 に 5 倍速く収束する"});
}

// 4-3, (4-13)-(4-18): the response as a sum of modes e^{p t}.
void modes(Report& r) {
  r.section("4-3", {"Characteristic equation, poles and modes (4-13)-(4-18)", "特性方程式と極とモード"});
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -2, -3;
  B << 0, 1;
  C << 1, 0;
  const VectorXd x0 = vec({1, 0});
  r.text({"ẋ = Ax + Bu, y = Cx with A = [0 1; -2 -3], B = (0, 1)ᵀ, C = (1 0) (the example of 3-6), x(0) = (1, 0)ᵀ. "
          "Free response (4-13): Y(s) = C (sI - A)⁻¹ x(0), whose partial fractions (4-16) are the modes:",
          "ẋ = Ax + Bu, y = Cx、A = [0 1; -2 -3], B = (0, 1)ᵀ, C = (1 0) (3-6 の例)、x(0) = (1, 0)ᵀ。"
          "初期値応答 (4-13): Y(s) = C (sI - A)⁻¹ x(0)、その部分分数 (4-16) がモード:"});
  r.polynomial("eq4_15_charpoly", "|sI - A|", ctl::charpoly(A));
  const Eigen::VectorXcd p = ctl::pole(ctl::ss(A, B, C, MatrixXd::Zero(1, 1)));
  r.complex_vector("eq4_16_poles", {"poles p₁, p₂ (eigenvalues of A)", "極 p₁, p₂ (A の固有値)"}, chop(p));
  const ctl::TransferFunction Y0 = ctl::ss2tf(ctl::ss(A, x0, C, MatrixXd::Zero(1, 1)));
  r.transfer_function("", "Y(s)", ctl::tf(chapter::tidy(Y0.num), chapter::tidy(Y0.den)));
  const ctl::Residue free = ctl::residue(Y0.num, Y0.den);
  r.complex_vector("eq4_16_residues", {"coefficients c of the modes e^{p t} (residues)", "モード e^{p t} の係数 c (留数)"},
                   chop(free.residues));
  r.complex_vector("", {"at the poles", "対応する極"}, chop(free.poles));
  const VectorXd t = ctl::time_grid(6.0, 0.01);
  const ctl::Response resp = ctl::initial(ctl::ss(A, B, C, MatrixXd::Zero(1, 1)), x0, t);
  const VectorXd sum = ctl::impulse_from_residues(free, t);
  r.value("eq4_16_max_error", {"max |initial() - Σ c e^{p t}|", "max |initial() - Σ c e^{p t}|"},
          (resp.y.col(0) - sum).cwiseAbs().maxCoeff());
  const std::string y_free = chapter::sum_of_modes(chop(free.residues), chop(free.poles));
  r.conclusion({"y(t) = " + y_free + ": the slow mode e^{-t} (the pole nearer the origin) dominates the tail",
                "y(t) = " + y_free + ": 原点に近い極の遅いモード e^{-t} が応答の収束を支配する"});

  r.text({"Step input U(s) = 1/s, i.e. q(s) = s in (4-17): the partial fractions (4-18) hold the system modes and the "
          "input mode d/q(s) = 1/(2s):",
          "ステップ入力 U(s) = 1/s、(4-17) で q(s) = s。部分分数 (4-18) はシステム固有のモードと入力モード d/q(s) = 1/(2s):"});
  const ctl::TransferFunction G = ctl::ss2tf(ctl::ss(A, B, C, MatrixXd::Zero(1, 1)));
  const ctl::Residue forced = ctl::residue(G.num, ctl::conv(G.den, vec({1, 0})));
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < forced.poles.size(); ++k) {
    const bool input_mode = std::abs(forced.poles(k)) < 1e-12;
    rows.push_back({program::format_complex(chop(forced.poles)(k)), program::format_complex(chop(forced.residues)(k)),
                    input_mode ? r.tr({"input mode (pole of q(s))", "入力モード (q(s) の根)"})
                               : r.tr({"system mode", "システム固有のモード"})});
  }
  r.table({r.tr({"pole", "極"}), r.tr({"residue", "留数"}), r.tr({"kind", "種類"})}, rows);
  r.json("eq4_18_residues", chop(forced.residues));
  r.json("eq4_18_poles", chop(forced.poles));
  const std::string y_step = chapter::sum_of_modes(chop(forced.residues), chop(forced.poles));
  r.conclusion({"y(t) = " + y_step + ": the system modes decay and the input mode remains",
                "y(t) = " + y_step + ": システム固有のモードは減衰し、入力モードが残る"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch04_time_response",
      {"Time response: e^{At}, poles and modes", "システムの時間応答"},
      "4-1 .. 4-3, (4-2)-(4-18), 図 4-1, 演習4 (ex04)",
      {{"eq4_4_expm_t0", "e^{A·0} for the example A = [0 1; -2 -3] of 3-6 (the identity, (4-4))"},
       {"eq4_3_expm_t1", "e^{A·1} by expm"},
       {"eq4_3_closed_form_error", "max |expm(A) - (2e^{-1} - e^{-2}) I - (e^{-1} - e^{-2}) A|"},
       {"eq4_5_error, eq4_7_error, eq4_8_error", "max differences in (4-5), (4-7) (difference quotient), (4-8), t = 1"},
       {"eq4_6_laplace_t1", "L^-1((sI-A)^-1) at t = 1 by residue"},
       {"eq4_6_error", "max |L^-1((sI-A)^-1) - expm(At)| at t = 0.5, 1, 2"},
       {"fig4_1_pole, fig4_1_settling_time", "the pole -a and the 2 % settling time of a/(s+a), for a = 1, 5"},
       {"fig4_1_max_error", "max |step - (1 - e^{-at})|"},
       {"eq4_15_charpoly", "|sI - A| for A = [0 1; -2 -3]"},
       {"eq4_16_poles, eq4_16_residues", "poles and mode coefficients of the free response from x(0) = (1, 0)"},
       {"eq4_16_max_error", "max |initial() - sum of modes|"},
       {"eq4_18_poles, eq4_18_residues", "partial fractions of the step response (system and input modes)"},
       {"exercise", "演習4 with solutions/ built: program (ex04_solution) and items {1 .. 5} as ex04_solution --json "
                    "writes them; otherwise program (ex04) and reference: absent"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("4", {"Time response", "システムの時間応答"});
    exponential(r);
    inverse_derivative_integral(r);
    laplace_of_resolvent(r);
    chapter::exercise_items(r, {"1", "2", "3"});
    first_order_step(r);
    modes(r);
    chapter::exercise_items(r, {"4", "5"});
  });
}
