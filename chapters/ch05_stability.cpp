// Chapter 5 システムの安定性 (stability): poles and stability (5-1), poles as the eigenvalues of A
// (5-2), the Routh criterion (5-3); 演習5 (ex05) after them (chapter_exercise.hpp).
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <ctl/ctl.hpp>

#include <cmath>

#include "chapter_exercise.hpp"
#include "chapter_tools.hpp"

using chapter::chop;
using chapter::sig;
using ctl::vec;
using program::Report;
using program::Text;
using Eigen::VectorXd;

namespace {

Text verdict_text(bool stable) { return stable ? Text{"stable", "安定"} : Text{"unstable", "不安定"}; }

// Prints the Routh array of p row by row (s^n ... s^0) and its sign changes, under the JSON key
// prefix `key`.
ctl::RouthTable print_routh(Report& r, const VectorXd& p, const std::string& key) {
  const ctl::RouthTable R = ctl::routh(p);
  std::vector<std::vector<std::string>> rows;
  std::size_t width = 0;
  for (const auto& row : R.rows) width = std::max(width, row.size());
  const int n = static_cast<int>(R.rows.size()) - 1;
  for (std::size_t k = 0; k < R.rows.size(); ++k) {
    std::vector<std::string> cells{"s^" + std::to_string(n - static_cast<int>(k))};
    for (double x : R.rows[k]) cells.push_back(program::format_number(sig(x, 6)));
    rows.push_back(cells);
  }
  std::vector<std::string> header{r.tr({"row", "行"})};
  for (std::size_t j = 0; j < width; ++j) header.push_back(r.tr({"col ", "列 "}) + std::to_string(j + 1));
  r.polynomial(key + "_polynomial", {"characteristic polynomial", "特性多項式"}, p);
  r.table(header, rows);
  VectorXd first(static_cast<Eigen::Index>(R.first_column.size()));
  for (std::size_t k = 0; k < R.first_column.size(); ++k) first(static_cast<Eigen::Index>(k)) = R.first_column[k];
  r.json(key + "_first_column", first);
  r.integer(key + "_sign_changes",
            {"sign changes in the first column (= roots with Re > 0)", "第 1 列の符号変化の回数 (= 実部が正の根の数)"}, R.sign_changes);
  return R;
}

// 5-1: the impulse response b e^{-at} of b/(s + a).
void first_order(Report& r) {
  r.section("5-1", {"Poles and stability: the impulse response of b/(s + a)", "極と安定性 (一次系のインパルス応答)"});
  r.text({"U(s) = 1 gives y(t) = b e^{-at}: it tends to 0 for a > 0 and diverges for a < 0. The pole is s = -a.",
          "U(s) = 1 を代入して逆ラプラス変換すると y(t) = b e^{-at}。a > 0 なら 0 に収束し、a < 0 なら発散する。極は s = -a。"});
  const double b = 1.0;
  const VectorXd a = vec({1.0, -1.0});
  const VectorXd t = VectorXd::LinSpaced(301, 0.0, 3.0);
  std::vector<ctl::Response> runs;
  std::vector<std::string> labels;
  std::vector<std::vector<std::string>> rows;
  double worst = 0.0;
  VectorXd y_end(2);
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    const ctl::TransferFunction G = ctl::tf(vec({b}), vec({1, a(k)}));
    const ctl::Response resp = ctl::impulse(G, t);
    const VectorXd exact = (b * (-a(k) * t.array()).exp()).matrix();
    worst = std::max(worst, ((resp.y.col(0) - exact).array().abs() / exact.array().abs().max(1.0)).maxCoeff());
    y_end(k) = resp.y(t.size() - 1, 0);
    rows.push_back({program::format_number(a(k)), program::format_number(ctl::pole(G)(0).real()),
                    program::format_number(y_end(k), 4), r.tr(verdict_text(ctl::is_stable(G)))});
    runs.push_back(resp);
    labels.push_back("a = " + program::format_number(a(k)));
  }
  r.table({"a", r.tr({"pole", "極"}), "y(3)", r.tr({"verdict", "判定"})}, rows);
  r.json("eq5_1_y_at_3", y_end);
  r.value("eq5_1_max_error", {"max relative |impulse() - b e^{-at}|", "max 相対誤差 |impulse() - b e^{-at}|"}, worst);
  r.figure(program::response_figure("fig5-1_first_order_impulse",
                                r.tr({"Impulse responses of 1/(s + a)", "一次系のインパルス応答"}), runs, labels));
  r.conclusion({"stable ⇔ the pole -a is negative; in general: stable ⇔ every pole has negative real part",
                "安定 ⇔ 極 -a が負。一般に: システムが安定 ⇔ 全ての極の実部が負"});
}

// 5-2: the poles of (3-18) are the eigenvalues of A, the roots of |sI - A| (4-15).
void poles_are_eigenvalues(Report& r) {
  r.section("5-2", {"Stability in the state space: poles = eigenvalues of A", "状態空間表現における安定性"});
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 1, 1, 2}));
  const ctl::StateSpace sys = ctl::tf2ss(G);
  r.transfer_function("", "G(s)", G);
  r.matrix("", {"A of tf2ss(G) (7-7)", "tf2ss(G) の A (7-7)"}, sys.A);
  const Eigen::VectorXcd eig = ctl::pole(sys), rts = ctl::pole(G);
  r.complex_vector("eq5_2_eigenvalues", {"eigenvalues of A", "A の固有値"}, chop(eig));
  r.complex_vector("eq5_2_roots", {"roots of the denominator", "分母多項式の根"}, chop(rts));
  r.value("eq5_2_max_difference", {"max difference", "最大差"}, (eig - rts).cwiseAbs().maxCoeff());
  r.flag("eq5_2_stable", {"stable", "安定"}, ctl::is_stable(sys), {"yes", "はい"}, {"no", "いいえ"});
  r.conclusion({"the same numbers: a pair of eigenvalues with Re > 0 makes the system unstable",
                "同じ値: 実部が正の固有値の対があるので不安定"});
}

// 5-3: the Routh criterion (the lecture leaves it to the textbooks).
void routh_criterion(Report& r) {
  r.section("5-3", {"Stability criterion: the Routh array", "安定判別法 (ラウスの安定判別法)"});
  r.text({"The number of sign changes in the first column of the Routh array is the number of roots with positive real "
          "part, found without solving the equation. A stable example and the unstable one of 5-2:",
          "ラウス表の第 1 列の符号変化の回数は、方程式を解かずに求まる実部が正の根の数。安定な例と 5-2 の不安定な例:"});
  const ctl::RouthTable stable = print_routh(r, vec({1, 2, 3, 1}), "routh_stable");
  r.conclusion({stable.stable ? "no sign change: stable (2·3 > 1·1)" : "sign changes: not stable",
                stable.stable ? "符号変化なし: 安定 (2·3 > 1·1)" : "符号変化あり: 安定でない"});
  const ctl::RouthTable unstable = print_routh(r, vec({1, 1, 1, 2}), "routh_unstable");
  r.conclusion({std::to_string(unstable.sign_changes) + " sign changes: " + std::to_string(unstable.sign_changes) +
                    " roots in the right half plane (1·1 < 1·2), as the eigenvalues of 5-2 show",
                "符号変化 " + std::to_string(unstable.sign_changes) + " 回: 右半平面の根が " +
                    std::to_string(unstable.sign_changes) + " 個 (1·1 < 1·2)、5-2 の固有値と一致"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch05_stability",
      {"Stability: poles, eigenvalues and the Routh criterion", "システムの安定性"},
      "5-1 .. 5-3, 演習5 (ex05)",
      {{"eq5_1_y_at_3", "impulse responses of 1/(s+a) at t = 3 for a = 1, -1"},
       {"eq5_1_max_error", "max relative |impulse() - e^{-at}|"},
       {"eq5_2_eigenvalues, eq5_2_roots", "eig(A) of tf2ss(1/(s^3+s^2+s+2)) and the roots of its denominator"},
       {"eq5_2_max_difference, eq5_2_stable", "their max difference; stability"},
       {"routh_stable_*, routh_unstable_*", "Routh arrays of s^3+2s^2+3s+1 and s^3+s^2+s+2: _polynomial, "
                                             "_first_column, _sign_changes"},
       {"exercise", "演習5 with solutions/ built: program (ex05_solution) and items {1, 2, 3} as ex05_solution --json "
                    "writes them; otherwise program (ex05) and reference: absent"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("5", {"Stability", "システムの安定性"});
    first_order(r);
    poles_are_eigenvalues(r);
    routh_criterion(r);
    chapter::exercise_items(r, {"1", "2", "3"});
  });
}
