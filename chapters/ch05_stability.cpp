// Chapter 5 システムの安定性 (stability): poles and stability (5-1), poles as the eigenvalues of A
// (5-2), the Routh criterion (5-3), and 演習5-1, 5-2, 5-3.
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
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

enum class Verdict { Stable, Marginal, Unstable };

// Stable: every pole has Re < 0 (ctl::is_stable). Marginal (安定限界): no pole to the right of the
// imaginary axis and the poles on it are simple. Unstable otherwise. Poles are compared after
// grouping repeated roots (a double pole on the axis makes the response grow like t).
Verdict verdict(const ctl::TransferFunction& G) {
  if (ctl::is_stable(G)) return Verdict::Stable;
  for (const auto& c : chapter::cluster_roots(ctl::pole(G))) {
    const double on_axis = 1e-9 * std::max(1.0, std::abs(c.value));
    if (c.value.real() > on_axis) return Verdict::Unstable;
    if (c.value.real() >= -on_axis && c.multiplicity > 1) return Verdict::Unstable;
  }
  return Verdict::Marginal;
}

std::string verdict_key(Verdict x) {
  return x == Verdict::Stable ? "stable" : x == Verdict::Marginal ? "marginal" : "unstable";
}

Text verdict_text(Verdict x) {
  if (x == Verdict::Stable) return {"stable", "安定"};
  if (x == Verdict::Marginal) return {"marginally stable (poles on the imaginary axis)", "安定限界 (虚軸上の極)"};
  return {"unstable", "不安定"};
}

// Number of computed roots with positive real part (beyond rounding).
int rhp_count(const Eigen::VectorXcd& p) {
  int n = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (p(i).real() > 1e-9 * std::max(1.0, std::abs(p(i)))) ++n;
  return n;
}

// Prints the Routh array of p row by row (s^n ... s^0) and what it says.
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
  r.polynomial(key.empty() ? "" : key + "_polynomial", {"characteristic polynomial", "特性多項式"}, p);
  r.table(header, rows);
  if (R.epsilon_used)
    r.text({"A zero first element was replaced by a small ε > 0 (ε = " + program::format_number(R.epsilon, 2) + ").",
            "第 1 列の 0 を小さな ε > 0 で置き換えた (ε = " + program::format_number(R.epsilon, 2) + ")。"},
           true);
  if (R.zero_row)
    r.text({"An all-zero row: replaced by the derivative of the auxiliary polynomial A(s) = " +
                program::format_polynomial(R.auxiliary) + " (a factor of p).",
            "全て 0 の行: 補助多項式 A(s) = " + program::format_polynomial(R.auxiliary) + " (p の因数) の微分で置き換えた。"},
           true);
  VectorXd first(static_cast<Eigen::Index>(R.first_column.size()));
  for (std::size_t k = 0; k < R.first_column.size(); ++k) first(static_cast<Eigen::Index>(k)) = R.first_column[k];
  r.json(key + "_first_column", first);
  r.integer(key + "_sign_changes",
            {"sign changes in the first column (= roots with Re > 0)", "第 1 列の符号変化の回数 (= 実部が正の根の数)"}, R.sign_changes);
  if (R.zero_row)
    r.integer(key + "_imaginary_axis_roots", {"roots on the imaginary axis (from A(s))", "虚軸上の根の数 (A(s) より)"},
              R.imaginary_axis_roots);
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
                    program::format_number(y_end(k), 4), r.tr(verdict_text(verdict(G)))});
    runs.push_back(resp);
    labels.push_back("a = " + program::format_number(a(k)));
  }
  r.table({"a", r.tr({"pole", "極"}), "y(3)", r.tr({"verdict", "判定"})}, rows);
  r.json("eq5_1_y_at_3", y_end);
  r.value("eq5_1_max_error", {"max relative |impulse() - b e^{-at}|", "max 相対誤差 |impulse() - b e^{-at}|"}, sig(worst));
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
  r.value("eq5_2_max_difference", {"max difference", "最大差"}, sig((eig - rts).cwiseAbs().maxCoeff()));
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

// 演習5-1: poles of the lecture's list, and of 1/(s + a), 1/(s² + a s + b) over a few (a, b).
void exercise_5_1(Report& r) {
  r.section({"演習5-1"}, {"Poles of the given transfer functions", "システムの極を求める"});
  const std::vector<VectorXd> dens{vec({1, 2}), vec({1, 0, 2}), vec({1, 1, 2}), vec({1, 1, 1, 2}), vec({1, 1, 1, 1, 2}),
                                   vec({1, 1, 1, 1, 1, 2})};
  std::vector<std::vector<std::string>> rows;
  VectorXd rhp(static_cast<Eigen::Index>(dens.size()));
  for (std::size_t k = 0; k < dens.size(); ++k) {
    const ctl::TransferFunction G = ctl::tf(vec({1}), dens[k]);
    const Eigen::VectorXcd p = ctl::pole(G);
    const Verdict x = verdict(G);
    rhp(static_cast<Eigen::Index>(k)) = rhp_count(p);
    rows.push_back({"1/(" + program::format_polynomial(dens[k]) + ")", chapter::format_clusters(chapter::cluster_roots(p), 4),
                    std::to_string(rhp_count(p)), r.tr(verdict_text(x))});
    const std::string key = "ex5_1_" + std::to_string(k + 1);
    r.json(key + "_poles", chop(p));
    r.json(key + "_verdict", verdict_key(x));
  }
  r.table({"G(s)", r.tr({"poles", "極"}), "Re > 0", r.tr({"verdict", "判定"})}, rows);
  r.json("ex5_1_rhp", rhp);
  r.conclusion({"only 1/(s+2) and 1/(s²+s+2) are stable; 1/(s²+2) oscillates for ever; the higher orders have two "
                "poles in the right half plane",
                "安定なのは 1/(s+2) と 1/(s²+s+2) のみ。1/(s²+2) は振動し続ける (安定限界)。高次の 3 つは右半平面に極を 2 個もつ"});

  r.text({"1/(s + a): the pole is -a, stable ⇔ a > 0.", "1/(s + a): 極は -a、安定 ⇔ a > 0。"});
  rows.clear();
  const VectorXd a1 = vec({2, 0, -2});
  for (Eigen::Index k = 0; k < a1.size(); ++k) {
    const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, a1(k)}));
    const Verdict x = verdict(G);
    rows.push_back({program::format_number(a1(k)), chapter::format_clusters(chapter::cluster_roots(ctl::pole(G))),
                    r.tr(verdict_text(x))});
    r.json("ex5_1_first_order_" + std::to_string(k + 1) + "_verdict", verdict_key(x));
  }
  r.table({"a", r.tr({"pole", "極"}), r.tr({"verdict", "判定"})}, rows);

  r.text({"1/(s² + a s + b): poles (-a ± √(a² - 4b))/2, stable ⇔ a > 0 and b > 0.",
          "1/(s² + a s + b): 極は (-a ± √(a² - 4b))/2、安定 ⇔ a > 0 かつ b > 0。"});
  rows.clear();
  const std::vector<std::pair<double, double>> ab{{3, 2}, {2, 1}, {1, 1}, {0, 1}, {-1, 1}, {1, -2}};
  for (std::size_t k = 0; k < ab.size(); ++k) {
    const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, ab[k].first, ab[k].second}));
    const Verdict x = verdict(G);
    const bool rule = ab[k].first > 0 && ab[k].second > 0;
    rows.push_back({program::format_number(ab[k].first) + ", " + program::format_number(ab[k].second),
                    chapter::format_clusters(chapter::cluster_roots(ctl::pole(G)), 4), r.tr(verdict_text(x)),
                    rule ? "a > 0, b > 0" : r.tr({"violated", "満たさない"})});
    r.json("ex5_1_second_order_" + std::to_string(k + 1) + "_verdict", verdict_key(x));
  }
  r.table({"a, b", r.tr({"poles", "極"}), r.tr({"verdict", "判定"}), r.tr({"rule", "条件"})}, rows);
  r.conclusion({"the verdicts follow the coefficient rules; a = 0 puts the poles on the imaginary axis",
                "判定は係数の条件どおり。a = 0 では極が虚軸上にある (安定限界)"});
}

// 演習5-2: two characteristic equations, by Routh and by their roots.
void exercise_5_2(Report& r) {
  r.section({"演習5-2"}, {"Stability of s³ + s² + s - 1 = 0 and s⁵ + s⁴ + s³ + s² + s + 1 = 0", "安定判別"});
  const std::vector<VectorXd> ps{vec({1, 1, 1, -1}), vec({1, 1, 1, 1, 1, 1})};
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const std::string key = "ex5_2_" + std::to_string(k + 1);
    r.text({std::to_string(k + 1) + ")", std::to_string(k + 1) + ")"}, true);
    const ctl::RouthTable R = print_routh(r, ps[k], key);
    const Eigen::VectorXcd z = ctl::roots(ps[k]);
    const auto clusters = chapter::cluster_roots(z);
    r.string("", {"roots", "根"}, chapter::format_clusters(clusters));
    r.json(key + "_roots", chop(chapter::expand(clusters)));
    r.integer(key + "_rhp_roots", {"roots with Re > 0", "実部が正の根の数"}, rhp_count(z));
    const bool stable = ctl::is_stable(ctl::tf(vec({1}), ps[k]));
    r.json(key + "_stable", stable);
    const bool agree = R.sign_changes == rhp_count(z);
    r.conclusion({std::string(stable ? "stable" : "unstable") + (agree ? ": Routh and the roots agree" : ": Routh and the roots DISAGREE"),
                  std::string(stable ? "安定" : "不安定") + (agree ? ": ラウス表と根の計算は一致" : ": ラウス表と根の計算が一致しない")});
  }
  r.text({"2) factors as (s + 1)(s⁴ + s² + 1): the roots ±1/2 ± j√3/2 of the auxiliary polynomial are symmetric about "
          "the origin, so two of them lie in the right half plane.",
          "2) は (s + 1)(s⁴ + s² + 1) と因数分解でき、補助多項式の根 ±1/2 ± j√3/2 は原点対称なので 2 個が右半平面にある。"});
}

// 演習5-3: the poles of ẋ = Ax from |sI - A| = 0.
void exercise_5_3(Report& r) {
  r.section({"演習5-3"}, {"Poles of ẋ = Ax from |sI - A| = 0", "|sI - A| = 0 を解いて極を求める"});
  MatrixXd A(4, 4);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  r.matrix("", "A", A);
  const VectorXd p = ctl::charpoly(A);
  r.polynomial("ex5_3_charpoly", "|sI - A|", chapter::tidy(p));
  const Eigen::VectorXcd z = ctl::roots(p);
  const auto clusters = chapter::cluster_roots(z);
  r.string("", {"roots of |sI - A| = 0", "|sI - A| = 0 の根"}, chapter::format_clusters(clusters));
  double spread = 0.0;
  int repeated = 0;
  for (const auto& c : clusters)
    if (c.multiplicity > 1) {
      spread = std::max(spread, c.spread);
      repeated += 1;
    }
  if (repeated > 0)
    r.text({"A repeated root: the computed roots of such a cluster differ by about " + program::format_number(sig(2 * spread, 1)) +
                " (a k-fold root is sensitive like eps^(1/k)); their mean is accurate to rounding and is printed, "
                "with the multiplicity.",
            "重根: 計算された根は約 " + program::format_number(sig(2 * spread, 1)) +
                " ずれる (k 重根の感度は eps^(1/k))。平均値は丸め誤差の精度をもつので、重複度とともにそれを示す。"},
           true);
  const Eigen::VectorXcd poles = chapter::expand(clusters);
  r.json("ex5_3_poles", poles);
  VectorXd mult(static_cast<Eigen::Index>(clusters.size()));
  for (std::size_t k = 0; k < clusters.size(); ++k) mult(static_cast<Eigen::Index>(k)) = clusters[k].multiplicity;
  r.json("ex5_3_multiplicities", mult);
  const auto eig = chapter::cluster_roots(ctl::pole(ctl::ss(A, MatrixXd::Zero(4, 1), MatrixXd::Zero(1, 4), MatrixXd::Zero(1, 1))));
  r.string("", {"eigenvalues of A (eig, clustered the same way)", "A の固有値 (eig、同様にまとめたもの)"},
           chapter::format_clusters(eig));
  r.integer("ex5_3_rhp", {"poles with Re > 0", "実部が正の極の数"}, rhp_count(poles));
  const bool stable = chapter::max_real(poles) < 0;
  r.json("ex5_3_stable", stable);
  r.figure(program::pole_zero_figure("ex5-3_poles", r.tr({"Exercise 5-3: poles of A", "演習5-3 A の極"}), poles));
  const std::string f = chapter::factored(clusters);
  r.conclusion({"|sI - A| = " + f + (stable ? ": all poles in the left half plane, stable" : ": a pole with Re > 0 makes ẋ = Ax unstable"),
                "|sI - A| = " + f + (stable ? ": 全ての極が左半平面にあり安定" : ": 実部が正の極があるので ẋ = Ax は不安定")});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch05_stability",
      {"Stability: poles, eigenvalues and the Routh criterion", "システムの安定性"},
      "5-1 .. 5-3, 演習5-1, 5-2, 5-3",
      {{"eq5_1_y_at_3", "impulse responses of 1/(s+a) at t = 3 for a = 1, -1"},
       {"eq5_1_max_error", "max relative |impulse() - e^{-at}|"},
       {"eq5_2_eigenvalues, eq5_2_roots", "eig(A) of tf2ss(1/(s^3+s^2+s+2)) and the roots of its denominator"},
       {"eq5_2_max_difference, eq5_2_stable", "their max difference; stability"},
       {"routh_stable_*, routh_unstable_*", "Routh arrays of s^3+2s^2+3s+1 and s^3+s^2+s+2: _polynomial, "
                                             "_first_column, _sign_changes"},
       {"ex5_1_<k>_poles, ex5_1_<k>_verdict", "poles and verdict (stable | marginal | unstable) of the k-th transfer "
                                               "function of 演習5-1, k = 1..6"},
       {"ex5_1_rhp", "number of poles with Re > 0, k = 1..6"},
       {"ex5_1_first_order_<k>_verdict", "1/(s+a), a = 2, 0, -2"},
       {"ex5_1_second_order_<k>_verdict", "1/(s^2+as+b), (a,b) = (3,2), (2,1), (1,1), (0,1), (-1,1), (1,-2)"},
       {"ex5_2_<k>_*", "演習5-2 k = 1 (s^3+s^2+s-1), 2 (s^5+...+1): _polynomial, _first_column, _sign_changes, "
                       "_imaginary_axis_roots, _roots, _rhp_roots, _stable"},
       {"ex5_3_charpoly", "|sI - A| of the 4x4 A"},
       {"ex5_3_poles, ex5_3_multiplicities", "its roots (a repeated root as its cluster mean, repeated) and the "
                                              "multiplicities of the distinct roots"},
       {"ex5_3_rhp, ex5_3_stable", "poles with Re > 0; stability"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("5", {"Stability", "システムの安定性"});
    first_order(r);
    poles_are_eigenvalues(r);
    routh_criterion(r);
    exercise_5_1(r);
    exercise_5_2(r);
    exercise_5_3(r);
  });
}
