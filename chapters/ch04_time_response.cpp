// Chapter 4 システムの時間応答 (time response): the matrix exponential (4-2)-(4-8), first-order
// step responses (図 4-1), modes (4-13)-(4-18) and 演習4-1, 4-2, 4-3.
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <cmath>

#include "chapter_tools.hpp"

using chapter::chop;
using chapter::sig;
using ctl::vec;
using program::Report;
using program::Text;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// The matrix of 演習4-1 (and the state equation of 演習4-2): ÿ + ẏ + y = u.
MatrixXd exercise_A() {
  MatrixXd A(2, 2);
  A << 0, 1, -1, -1;
  return A;
}

// e^{At} of A = [0 1; -1 -1] in closed form: the eigenvalues are -1/2 ± jω with ω = √3/2, and by
// Cayley-Hamilton e^{At} = e^{-t/2} (cos ωt·I + (sin ωt/ω)(A + I/2)).
MatrixXd closed_form_expAt(double t) {
  const double w = std::sqrt(3.0) / 2.0;
  const MatrixXd I = MatrixXd::Identity(2, 2);
  return std::exp(-t / 2.0) * (std::cos(w * t) * I + std::sin(w * t) / w * (exercise_A() + 0.5 * I));
}

// 演習4-1 1), (4-3), (4-4): e^{At}, and its value at t = 0.
void exponential_at_zero(Report& r) {
  r.section("4-1", {"General solution of the state equation (4-2) and e^{At} (4-3), 演習4-1 1)",
                    "状態方程式の一般解と指数関数行列 (演習4-1 1)"});
  r.text({"x(t) = e^{At} x(0) + ∫₀ᵗ e^{A(t-τ)} B u(τ) dτ (4-2), e^{At} = I + At/1! + (At)²/2! + ... (4-3). "
          "演習4-1 uses A = [0 1; -1 -1]:",
          "x(t) = e^{At} x(0) + ∫₀ᵗ e^{A(t-τ)} B u(τ) dτ (4-2)、e^{At} = I + At/1! + (At)²/2! + ... (4-3)。"
          "演習4-1 では A = [0 1; -1 -1]:"});
  const MatrixXd A = exercise_A();
  r.matrix("", "A", A);
  r.matrix("ex4_1_expm_t0", "e^{A·0} = expm(0·A)", chop(ctl::expm(0.0 * A)));
  r.text({"Closed form (eigenvalues -1/2 ± j√3/2, Cayley-Hamilton): "
          "e^{At} = e^{-t/2} (cos(√3 t/2) I + (2/√3) sin(√3 t/2) (A + I/2)). At t = 1:",
          "解析解 (固有値 -1/2 ± j√3/2, ケーリー・ハミルトン): "
          "e^{At} = e^{-t/2} (cos(√3 t/2) I + (2/√3) sin(√3 t/2) (A + I/2))。t = 1 では:"});
  const MatrixXd E1 = ctl::expm(A);
  r.matrix("ex4_1_expm_t1", "e^{A·1} = expm(A)", chop(E1));
  r.value("ex4_1_closed_form_error", {"max |expm - closed form|", "max |expm - 解析解|"},
          sig((E1 - closed_form_expAt(1.0)).cwiseAbs().maxCoeff()));
  r.conclusion({"(4-4): e^{A·0} = I; expm agrees with the closed form to rounding level",
                "(4-4): e^{A·0} = I。expm は解析解と丸め誤差の範囲で一致する"});
}

// 演習4-1 2): the truncated series (4-3) against expm at t = 0.1.
void taylor_series(Report& r) {
  r.section({"演習4-1 2)"}, {"The Taylor series (4-3) against expm at t = 0.1", "テイラー級数 (4-3) と expm の比較 (t = 0.1)"});
  const double t = 0.1;
  const MatrixXd At = exercise_A() * t;
  const MatrixXd E = ctl::expm(At);
  const int n_max = 6;
  VectorXd norm_err(n_max + 1), entry_err(n_max + 1);
  int n_norm = -1, n_entry = -1;
  std::vector<std::vector<std::string>> rows;
  for (int n = 0; n <= n_max; ++n) {
    const MatrixXd Tn = ctl::expm_taylor(At, n);
    norm_err(n) = (Tn - E).norm() / E.norm();  // Frobenius norm, relative
    entry_err(n) = ((Tn - E).cwiseAbs().array() / E.cwiseAbs().array()).maxCoeff();  // no entry of E is 0 here
    if (n_norm < 0 && norm_err(n) < 0.05) n_norm = n;
    if (n_entry < 0 && entry_err(n) < 0.05) n_entry = n;
    rows.push_back({std::to_string(n), program::format_number(100.0 * norm_err(n), 3) + " %",
                    program::format_number(100.0 * entry_err(n), 3) + " %"});
  }
  r.text({"Relative error of I + At + ... + (At)ⁿ/n! against expm(At): in the Frobenius norm, and in the worst entry.",
          "I + At + ... + (At)ⁿ/n! の expm(At) に対する相対誤差: フロベニウスノルムと、最も悪い要素の誤差。"});
  r.table({"n", r.tr({"‖error‖/‖e^{At}‖", "‖誤差‖/‖e^{At}‖"}), r.tr({"worst entry", "要素ごとの最大"})}, rows);
  r.json("ex4_1_taylor_errors", norm_err);
  r.json("ex4_1_taylor_entry_errors", entry_err);
  r.integer("ex4_1_taylor_n", {"smallest n with norm error < 5 %", "ノルム誤差が 5 % 未満となる最小の n"}, n_norm);
  r.integer("ex4_1_taylor_n_entrywise", {"smallest n with every entry within 5 %", "全要素の誤差が 5 % 未満となる最小の n"}, n_entry);
  r.conclusion({"n = " + std::to_string(n_norm) + " already gives < 5 % in norm; the small entry (1,2) ≈ 0.095 needs n = " +
                    std::to_string(n_entry) + " (the series converges fast because ‖At‖ is small)",
                "ノルムでは n = " + std::to_string(n_norm) + " で 5 % 未満。小さい要素 (1,2) ≈ 0.095 まで含めると n = " +
                    std::to_string(n_entry) + " (‖At‖ が小さいので級数は速く収束する)"});
}

// 演習4-1 3), 4) and (4-8): inverse, derivative and integral of e^{At} at t = 1.
void inverse_derivative_integral(Report& r) {
  r.section({"演習4-1 3) 4)"}, {"(4-5) inverse, (4-7) derivative and (4-8) integral of e^{At} at t = 1",
                               "(4-5) 逆行列、(4-7) 微分、(4-8) 積分 (t = 1)"});
  const MatrixXd A = exercise_A();
  const double t = 1.0;
  const MatrixXd I = MatrixXd::Identity(2, 2);
  const MatrixXd E = ctl::expm(A * t);
  // The inverse is the object of the exercise here, so it is formed (LU with partial pivoting).
  const MatrixXd E_inv = E.partialPivLu().solve(I);
  const MatrixXd E_minus = ctl::expm(-A * t);
  r.matrix("", "(e^{At})^-1", chop(E_inv));
  r.matrix("", "e^{-At}", chop(E_minus));
  r.value("eq4_5_error", {"(4-5) max difference", "(4-5) 最大差"}, sig((E_inv - E_minus).cwiseAbs().maxCoeff()));

  // Central difference of e^{At}: truncation error h²/6·‖A³e^{At}‖ ≈ 1e-11 for h = 1e-5.
  const double h = 1e-5;
  const MatrixXd dE = (ctl::expm(A * (t + h)) - ctl::expm(A * (t - h))) / (2.0 * h);
  r.matrix("", {"(e^{A(t+h)} - e^{A(t-h)})/2h, h = 1e-5", "(e^{A(t+h)} - e^{A(t-h)})/2h, h = 1e-5"}, chop(dE, 1e-9));
  r.matrix("", "A e^{At}", chop(A * E));
  r.value("eq4_7_error",
          {"(4-7) max difference (the truncation error of the difference quotient)", "(4-7) 最大差 (差分商の打ち切り誤差)"},
          sig((dE - A * E).cwiseAbs().maxCoeff()));

  // ∫₀ᵗ e^{Aτ}dτ is the upper-right block of exp([A I; 0 0]t) (Van Loan 1978).
  MatrixXd M = MatrixXd::Zero(4, 4);
  M.topLeftCorner(2, 2) = A;
  M.topRightCorner(2, 2) = I;
  const MatrixXd integral = ctl::expm(M * t).topRightCorner(2, 2);
  r.matrix("", {"A ∫₀ᵗ e^{Aτ} dτ (from expm([A I; 0 0] t))", "A ∫₀ᵗ e^{Aτ} dτ (expm([A I; 0 0] t) から)"},
           chop(A * integral));
  r.matrix("", "e^{At} - I", chop(E - I));
  r.value("eq4_8_error", {"(4-8) max difference", "(4-8) 最大差"}, sig((A * integral - (E - I)).cwiseAbs().maxCoeff()));
  r.conclusion({"(4-5), (4-7), (4-8) hold to rounding level (4-7: to the accuracy of the difference quotient)",
                "(4-5), (4-7), (4-8) は丸め誤差の範囲で成り立つ ((4-7) は差分商の精度で)"});
}

// 演習4-1 5), (4-6), (4-14), (4-16): e^{At} = L⁻¹((sI - A)⁻¹), entry by entry through residue.
void laplace_of_resolvent(Report& r) {
  r.section({"演習4-1 5)"}, {"(4-6): e^{At} = L⁻¹((sI - A)⁻¹), each entry by partial fractions",
                            "(4-6): e^{At} = L⁻¹((sI - A)⁻¹) (各要素を部分分数展開)"});
  const MatrixXd A = exercise_A();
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
  r.text({"adj(sI - A)/|sI - A| (4-14) with |sI - A| = s² + s + 1; residue r @ pole p means r/(s - p) ⟷ r e^{pt}:",
          "adj(sI - A)/|sI - A| (4-14)、|sI - A| = s² + s + 1。「留数 r @ 極 p」は r/(s - p) ⟷ r e^{pt}:"});
  r.table({r.tr({"entry", "要素"}), "(sI - A)^-1", r.tr({"residue @ pole", "留数 @ 極"}), "L^-1 at t = 1",
           "e^{A}"},
          rows);
  r.matrix("eq4_6_laplace_t1", {"L⁻¹((sI - A)⁻¹) at t = 1", "L⁻¹((sI - A)⁻¹) (t = 1)"}, chop(at_one));
  r.value("eq4_6_error", {"max |L⁻¹ - expm| at t = 0.5, 1, 2", "max |L⁻¹ - expm| (t = 0.5, 1, 2)"}, sig(worst));
  r.conclusion({"(4-6) holds: every entry of e^{At} is a sum of the modes e^{pt} of the poles of (sI - A)⁻¹",
                "(4-6) が成り立つ: e^{At} の各要素は (sI - A)⁻¹ の極のモード e^{pt} の和"});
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
  r.json("fig4_1_poles", poles);
  r.json("fig4_1_settling_time", settling);
  r.value("fig4_1_max_error", {"max |step - (1 - e^{-at})|", "max |step - (1 - e^{-at})|"}, sig(worst));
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
  r.text({"ẋ = Ax + Bu, y = Cx with A = [0 1; -2 -3], B = (0, 1)ᵀ, C = (1 0) (the example of 3-4), x(0) = (1, 0)ᵀ. "
          "Free response (4-13): Y(s) = C (sI - A)⁻¹ x(0), whose partial fractions (4-16) are the modes:",
          "ẋ = Ax + Bu, y = Cx、A = [0 1; -2 -3], B = (0, 1)ᵀ, C = (1 0) (3-4 の例)、x(0) = (1, 0)ᵀ。"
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
          sig((resp.y.col(0) - sum).cwiseAbs().maxCoeff()));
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

// 演習4-2: ÿ + ẏ + y = u, u = 1, y(0) = ẏ(0) = 0, three ways.
void exercise_4_2(Report& r) {
  r.section({"演習4-2"}, {"The response of ÿ + ẏ + y = u to u = 1, three ways", "ÿ + ẏ + y = u の応答を 3 種類の方法で"});
  const double w = std::sqrt(3.0) / 2.0;
  const VectorXd t = ctl::time_grid(12.0, 0.01);
  // i) the differential equation: homogeneous solution + particular solution 1, fitted to y(0) = ẏ(0) = 0.
  const VectorXd y_ode =
      (1.0 - (-t.array() / 2.0).exp() * ((w * t.array()).cos() + (w * t.array()).sin() / std::sqrt(3.0))).matrix();
  r.text({"i) Solving the ODE: y = 1 - e^{-t/2} (cos(√3 t/2) + sin(√3 t/2)/√3).",
          "i) 微分方程式を解く: y = 1 - e^{-t/2} (cos(√3 t/2) + sin(√3 t/2)/√3)。"});
  // ii) G(s) = 1/(s² + s + 1), Y(s) = G(s)/s, inverse Laplace by partial fractions; also step(G).
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 1, 1}));
  r.transfer_function("ex4_2_G", {"ii) G(s) = Y(s)/U(s)", "ii) 伝達関数 G(s) = Y(s)/U(s)"}, G);
  const ctl::Residue res = ctl::residue(G.num, ctl::conv(G.den, vec({1, 0})));
  std::string terms;
  for (Eigen::Index k = 0; k < res.residues.size(); ++k)
    terms += (k ? ",  " : "") + program::format_complex(chop(res.residues)(k), 4) + " @ " +
             program::format_complex(chop(res.poles)(k), 4);
  r.string("", {"    Y(s) = G(s)/s: residue @ pole", "    Y(s) = G(s)/s の留数 @ 極"}, terms);
  const VectorXd y_laplace = ctl::impulse_from_residues(res, t);
  const VectorXd y_step = ctl::step(G, t).y.col(0);
  // iii) the state equation (x = (y, ẏ)ᵀ) with u = 1 through (4-2): lsim.
  MatrixXd B(2, 1), C(1, 2);
  B << 0, 1;
  C << 1, 0;
  const ctl::StateSpace sys = ctl::ss(exercise_A(), B, C, MatrixXd::Zero(1, 1));
  r.state_space("", {"iii) state equation, x = (y, ẏ)ᵀ", "iii) 状態方程式、x = (y, ẏ)ᵀ"}, sys);
  const VectorXd y_state = ctl::lsim(sys, MatrixXd::Ones(t.size(), 1), t).y.col(0);

  const std::vector<double> show{1.0, 2.0, 5.0, 10.0};
  std::vector<std::vector<std::string>> rows;
  VectorXd at_ode(4), at_laplace(4), at_step(4), at_state(4);
  for (std::size_t k = 0; k < show.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(std::lround(show[k] / 0.01));
    const auto kk = static_cast<Eigen::Index>(k);
    at_ode(kk) = y_ode(i);
    at_laplace(kk) = y_laplace(i);
    at_step(kk) = y_step(i);
    at_state(kk) = y_state(i);
    rows.push_back({program::format_number(show[k]), program::format_number(y_ode(i), 8), program::format_number(y_laplace(i), 8),
                    program::format_number(y_step(i), 8), program::format_number(y_state(i), 8)});
  }
  r.table({"t [s]", r.tr({"i) ODE", "i) 微分方程式"}), r.tr({"ii) L⁻¹", "ii) 逆ラプラス"}), "ii) step(G)",
           r.tr({"iii) state eq.", "iii) 状態方程式"})},
          rows);
  r.json("ex4_2_t", vec({1, 2, 5, 10}));
  r.json("ex4_2_ode", at_ode);
  r.json("ex4_2_laplace", at_laplace);
  r.json("ex4_2_step", at_step);
  r.json("ex4_2_state_equation", at_state);
  const double diff = std::max({(y_laplace - y_ode).cwiseAbs().maxCoeff(), (y_step - y_ode).cwiseAbs().maxCoeff(),
                                (y_state - y_ode).cwiseAbs().maxCoeff()});
  r.value("ex4_2_max_difference",
          {"max difference of ii), iii) from i) over 0 ≤ t ≤ 12 s", "0 ≤ t ≤ 12 s での ii), iii) と i) の最大差"}, sig(diff));

  program::Axes ax{"", "t [s]", "y", false, false, false, {}, {}, {}, {}};
  ax.add(r.tr({"i) ODE", "i) 微分方程式"}), t, y_ode);
  ax.add(r.tr({"ii) inverse Laplace", "ii) 逆ラプラス変換"}), t, y_laplace, "dashed");
  const Eigen::Index stride = 40;
  const Eigen::Index m = (t.size() - 1) / stride + 1;
  VectorXd ts(m), ys(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    ts(k) = t(k * stride);
    ys(k) = y_state(k * stride);
  }
  ax.add(r.tr({"iii) state equation", "iii) 状態方程式"}), ts, ys, "markers");
  ax.hlines.push_back({1.0, r.tr({"steady state", "定常値"})});
  r.figure(program::Figure{"ex4-2_three_ways", r.tr({"Exercise 4-2: y'' + y' + y = 1", "演習4-2 ÿ + ẏ + y = 1 の応答"}), {ax}});
  r.conclusion({"the three methods give the same y(t) (to rounding level)", "3 つの方法は同じ y(t) を与える (丸め誤差の範囲)"});
}

// 演習4-3: poles and step responses of 1/(s² + a s + b).
void exercise_4_3(Report& r) {
  r.section({"演習4-3"}, {"Poles and step responses of 1/(s² + a s + b) (図 4-2)", "極とステップ応答 (二次系)"});
  struct Case {
    double a, b;
    Text kind;
  };
  const std::vector<Case> cases{{4, 1, {"distinct real poles", "異なる 2 つの実数解"}},
                                {2, 1, {"double pole", "重解"}},
                                {1, 1, {"complex conjugate poles", "共役複素解"}}};
  const VectorXd t = ctl::time_grid(15.0, 0.01);
  std::vector<ctl::Response> runs;
  std::vector<std::string> labels;
  Eigen::VectorXcd all_poles(6);
  VectorXd disc(3), rise(3), settling(3), overshoot(3), peak(3), peak_time(3);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    const auto kk = static_cast<Eigen::Index>(k);
    const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, c.a, c.b}));
    const Eigen::VectorXcd p = ctl::pole(G);
    const auto clusters = chapter::cluster_roots(p);
    all_poles.segment(2 * kk, 2) = chapter::expand(clusters);
    disc(kk) = c.a * c.a - 4.0 * c.b;
    const ctl::StepInfo info = ctl::stepinfo(G);
    rise(kk) = info.rise_time;
    settling(kk) = info.settling_time;
    overshoot(kk) = info.overshoot;
    peak(kk) = info.peak;
    peak_time(kk) = info.peak_time;
    rows.push_back({program::format_number(c.a) + ", " + program::format_number(c.b), program::format_number(disc(kk)),
                    chapter::format_clusters(clusters, 4), r.tr(c.kind), program::format_number(info.rise_time, 3) + " s",
                    program::format_number(info.settling_time, 3) + " s", program::format_number(info.overshoot, 3) + " %"});
    runs.push_back(ctl::step(G, t));
    labels.push_back("a = " + program::format_number(c.a) + ", b = " + program::format_number(c.b));
  }
  r.text({"a² - 4b decides the kind of poles; rise time 10→90 %, settling time to 2 %, overshoot above the final value "
          "1/b = 1 (stepinfo):",
          "a² - 4b で極の種類が決まる。立ち上がり時間 10→90 %、整定時間 2 %、最終値 1/b = 1 に対するオーバーシュート (stepinfo):"});
  r.table({"a, b", "a² - 4b", r.tr({"poles", "極"}), r.tr({"kind", "種類"}), r.tr({"rise", "立ち上がり"}),
           r.tr({"settling", "整定"}), r.tr({"overshoot", "オーバーシュート"})},
          rows);
  r.text({"The double pole is computed by the eigenvalue solver as two values about 1e-8 apart (a double root is "
          "ill-conditioned, eps^(1/2)); their mean, printed here, is exact to rounding.",
          "重解は固有値計算では約 1e-8 離れた 2 つの値になる (重根の条件数、eps^(1/2))。ここではその平均 (丸め誤差の精度) を示す。"});
  r.json("ex4_3_discriminant", disc);
  r.json("ex4_3_poles", chop(all_poles));
  r.json("ex4_3_rise_time", rise);
  r.json("ex4_3_settling_time", settling);
  r.json("ex4_3_overshoot", overshoot);
  r.json("ex4_3_peak", peak);
  r.json("ex4_3_peak_time", peak_time);
  const double one = 1.0;
  r.figure(program::response_figure("ex4-3_second_order_step",
                                r.tr({"Exercise 4-3: step responses of 1/(s² + as + b)", "演習4-3 二次系のステップ応答"}),
                                runs, labels, "y", &one));
  r.figure(program::pole_zero_figure("fig4-2_poles", r.tr({"Fig. 4-2 poles of the three systems", "図 4-2 複素平面での極の配置"}),
                                 all_poles));
  r.conclusion({"real poles: no overshoot (the double pole is the fastest of those without overshoot); complex poles: "
                "oscillation and 16 % overshoot",
                "実数の極: オーバーシュートなし (重解はその中で最速)。共役複素の極: 振動的で 16 % のオーバーシュート"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch04_time_response",
      {"Time response: e^{At}, poles and modes", "システムの時間応答"},
      "4-1 .. 4-3, (4-2)-(4-18), 図 4-1, 4-2, 演習4-1, 4-2, 4-3",
      {{"ex4_1_expm_t0", "e^{A·0} for A = [0 1; -1 -1] (the identity, (4-4))"},
       {"ex4_1_expm_t1", "e^{A·1} by expm"},
       {"ex4_1_closed_form_error", "max |expm(A) - closed form|"},
       {"ex4_1_taylor_errors", "relative Frobenius error of the Taylor series of order n = 0..6 at t = 0.1"},
       {"ex4_1_taylor_entry_errors", "worst relative entry error, n = 0..6"},
       {"ex4_1_taylor_n", "smallest n with norm error < 5 %"},
       {"ex4_1_taylor_n_entrywise", "smallest n with every entry within 5 %"},
       {"eq4_5_error, eq4_7_error, eq4_8_error", "max differences in (4-5), (4-7) (difference quotient), (4-8), t = 1"},
       {"eq4_6_laplace_t1", "L^-1((sI-A)^-1) at t = 1 by residue"},
       {"eq4_6_error", "max |L^-1((sI-A)^-1) - expm(At)| at t = 0.5, 1, 2"},
       {"fig4_1_poles, fig4_1_settling_time", "poles and 2 % settling times of a/(s+a), a = 1, 5"},
       {"fig4_1_max_error", "max |step - (1 - e^{-at})|"},
       {"eq4_15_charpoly", "|sI - A| for A = [0 1; -2 -3]"},
       {"eq4_16_poles, eq4_16_residues", "poles and mode coefficients of the free response from x(0) = (1, 0)"},
       {"eq4_16_max_error", "max |initial() - sum of modes|"},
       {"eq4_18_poles, eq4_18_residues", "partial fractions of the step response (system and input modes)"},
       {"ex4_2_G", "1/(s^2+s+1)"},
       {"ex4_2_t, ex4_2_ode, ex4_2_laplace, ex4_2_step, ex4_2_state_equation",
        "y(t) of 演習4-2 at t = 1, 2, 5, 10 by the four computations"},
       {"ex4_2_max_difference", "max difference of the methods over 0..12 s"},
       {"ex4_3_discriminant", "a^2 - 4b for (a, b) = (4, 1), (2, 1), (1, 1)"},
       {"ex4_3_poles", "their poles, two per case, [[re, im], ...] (double pole as its mean)"},
       {"ex4_3_rise_time, ex4_3_settling_time, ex4_3_overshoot, ex4_3_peak, ex4_3_peak_time",
        "stepinfo of each case (s, s, %, value, s)"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("4", {"Time response", "システムの時間応答"});
    exponential_at_zero(r);
    taylor_series(r);
    inverse_derivative_integral(r);
    laplace_of_resolvent(r);
    first_order_step(r);
    modes(r);
    exercise_4_2(r);
    exercise_4_3(r);
  });
}
