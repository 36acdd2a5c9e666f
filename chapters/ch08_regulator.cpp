// Chapter 8 レギュレータ (regulator): pole placement by state feedback (8-1)-(8-11) with the
// example (8-6)-(8-11), the trade-off between convergence and input (8-12)-(8-15), the optimal
// regulator (8-16)-(8-19), and 演習8 (responses of a system with an undamped mode, pole placement
// and LQR on the 4-state system of 演習7).
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
// Signs: the library (and MATLAB's acker/place/lqr) returns K for u = -Kx; the lecture writes
// u = Kx (8-2), (8-7), so its gain is -K. Both are printed where the lecture prints a gain.
#include <ctl/collocation.hpp>
#include <ctl/ctl.hpp>
#include <ctl/optimize.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "chapter_tools.hpp"

using chapter::add_columns;
using program::time_axes;
using chapter::chop;
using chapter::settling_time;
using chapter::sig;
using chapter::tidy;
using ctl::vec;
using program::Report;
using program::Text;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

namespace {

MatrixXd zero11() { return MatrixXd::Zero(1, 1); }

// The uniform grid 0, ..., t_end with steps of at most dt and an even number of intervals (for
// Simpson's rule): ctl::time_grid with the step t_end / n, n = ⌈t_end / dt⌉ rounded up to even.
VectorXd simpson_grid(double t_end, double dt) {
  auto intervals = static_cast<Eigen::Index>(std::ceil(t_end / dt));
  if (intervals % 2) ++intervals;
  return ctl::time_grid(t_end, t_end / static_cast<double>(intervals));
}

// ∫ f dt over a uniform grid with an even number of intervals, by Simpson's rule (error O(dt⁴)).
double simpson(const VectorXd& t, const VectorXd& f) {
  const Eigen::Index n = f.size() - 1;
  double s = f(0) + f(n);
  for (Eigen::Index k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(k);
  return s * (t(1) - t(0)) / 3.0;
}

// Euclidean norm of each row of X (‖x(t)‖ for the states of a response).
VectorXd row_norms(const MatrixXd& X) { return X.rowwise().norm(); }

// The regulated system x' = (A - BK)x from x0 (the lecture's (8-3) with its K = -ours): states,
// input u = -Kx, the output y = Cx, and what the exercises compare.
struct Regulated {
  ctl::Response resp;  // resp.x: states, resp.y: output
  MatrixXd u;          // N x m input
  double peak_u = 0.0, peak_y = 0.0;
  double settling = 0.0;       // last time ‖x(t)‖ > 2 % of ‖x0‖
  double cost = 0.0;           // ∫(x'Qx + u'Ru)dt by Simpson's rule (when Q, R are given)
  double state_energy = 0.0;   // ∫x'x dt
  double input_energy = 0.0;   // ∫u'u dt
};

Regulated regulate(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& K, const VectorXd& x0,
                   const VectorXd& t, const MatrixXd& Q = {}, const MatrixXd& R = {}) {
  Regulated out;
  out.resp = ctl::initial(ctl::ss(A - B * K, B, C, MatrixXd::Zero(C.rows(), B.cols())), x0, t);
  out.u = -out.resp.x * K.transpose();
  out.peak_u = out.u.cwiseAbs().maxCoeff();
  out.peak_y = out.resp.y.cwiseAbs().maxCoeff();
  out.settling = settling_time(t, row_norms(out.resp.x), 0.02 * x0.norm());
  out.state_energy = simpson(t, out.resp.x.rowwise().squaredNorm());
  out.input_energy = simpson(t, out.u.rowwise().squaredNorm());
  if (Q.size() > 0) {
    const VectorXd integrand = ((out.resp.x * Q).cwiseProduct(out.resp.x).rowwise().sum() +
                                (out.u * R).cwiseProduct(out.u).rowwise().sum());
    out.cost = simpson(t, integrand);
  }
  return out;
}

// A grid long enough for ∫ to converge (25 time constants of the slowest pole: e^{-50} of the
// cost left) and fine enough for Simpson's rule on the fastest one (dt·|p| <= 0.005: relative
// error about (2dt|p|)⁴/180 < 1e-10).
VectorXd grid_for(const VectorXcd& poles) {
  double slow = std::numeric_limits<double>::infinity(), fast = 0.0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    slow = std::min(slow, -poles(i).real());
    fast = std::max(fast, std::abs(poles(i)));
  }
  return simpson_grid(25.0 / slow, std::min(0.01, 0.005 / fast));
}

// The gain written as a row (k₁ k₂ ...).
std::string row(const MatrixXd& K, int digits = 6) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < K.size(); ++i) s += (i ? "  " : "") + program::format_number(K(i), digits);
  return s + ")";
}

std::string clustered(const VectorXcd& p) { return chapter::format_clusters(chapter::cluster_roots(p)); }

std::string fmt(double x, int digits = 4) { return program::format_number(x, digits); }

// 8-1, (8-1)-(8-11): the example (8-6) placed at -1, -1.
void pole_placement(Report& r) {
  r.section("8-1", {"Pole placement (8-1)-(8-11)", "極配置"});
  r.text({"State feedback u = Kx (8-2) gives ẋ = (A + BK)x (8-3) with characteristic equation |sI - (A + BK)| = 0 "
          "(8-4); in the controllable canonical form (7-7) the closed loop has the coefficients a_i - k_i (8-5), so a "
          "controllable system can have any poles.",
          "状態フィードバック u = Kx (8-2) で閉ループ系は ẋ = (A + BK)x (8-3)、特性方程式は |sI - (A + BK)| = 0 (8-4)。"
          "可制御正準形 (7-7) では係数が a_i - k_i になり (8-5)、可制御なシステムの極は任意に設定できる。"});
  MatrixXd A(2, 2), b(2, 1);
  A << 0, 1, 1, 2;
  b << 0, 1;
  r.matrix("eq8_6_A", "(8-6) A", A);
  r.matrix("eq8_6_b", "b", b);
  const VectorXcd open = ctl::pole(ctl::ss(A, b, MatrixXd::Zero(1, 2), zero11()));
  r.complex_vector("eq8_6_poles", {"poles of A", "A の極"}, chop(open));
  r.text({"1 ± √2 = 2.41421, -0.414214: one pole in the right half plane, unstable.",
          "1 ± √2 = 2.41421, -0.414214: 右半平面に極があり不安定。"});

  // (8-9), (8-10), (8-5): the coefficients of |sI - A| and of the desired polynomial.
  const VectorXd a = tidy(ctl::charpoly(A));
  const VectorXcd desired = VectorXcd::Constant(2, -1.0);
  const VectorXd alpha = ctl::poly(desired);
  r.polynomial("eq8_9_charpoly_open", {"|sI - A| (8-9) with k₁ = k₂ = 0", "|sI - A| ((8-9) で k₁ = k₂ = 0)"}, a);
  r.polynomial("eq8_10_desired", {"(8-10) desired (s + 1)²", "(8-10) 目標の特性多項式 (s + 1)²"}, alpha);
  r.text({"A is already in the form (7-7) (last row 1 2 = -a₀ -a₁), so (8-9) is s² - (2 + k₂)s - (1 + k₁) and "
          "matching it with (8-10) coefficient by coefficient gives kᵢ = aᵢ - αᵢ (8-5):",
          "A はすでに可制御正準形 (7-7) (最下行 1 2 = -a₀ -a₁)。(8-9) は s² - (2 + k₂)s - (1 + k₁) で、(8-10) と係数比較すると "
          "kᵢ = aᵢ - αᵢ (8-5):"});
  const Eigen::Index n = A.rows();
  MatrixXd K_lecture(1, n);
  for (Eigen::Index i = 0; i < n; ++i) K_lecture(i) = a(n - i) - alpha(n - i);
  r.matrix("eq8_11_K_lecture", {"(8-11) u = Kx (lecture's sign): K = (k₁ k₂)", "(8-11) u = Kx (講義の符号): K = (k₁ k₂)"},
           K_lecture);
  r.matrix("eq8_8_closed_loop", {"(8-8) A + bK", "(8-8) A + bK"}, A + b * K_lecture);

  const MatrixXd K_acker = tidy(ctl::acker(A, b, desired));
  const ctl::PlaceResult placed = ctl::place_checked(A, b, desired);
  r.text({"MATLAB: K = acker(A, b, [-1 -1]) and place(A, b, [-1 -1]) return the gain for u = -Kx (\"符号に注意\"):",
          "MATLAB: K = acker(A, b, [-1 -1]), place(A, b, [-1 -1]) は u = -Kx のゲインを返す (符号に注意):"});
  r.matrix("eq8_11_K_acker", {"acker: K (u = -Kx)", "acker: K (u = -Kx)"}, K_acker);
  r.matrix("eq8_11_K_place", {"place: K (u = -Kx)", "place: K (u = -Kx)"}, tidy(placed.K));
  r.string("", {"place method", "place の方法"}, placed.method);
  const VectorXd closed = tidy(ctl::charpoly(A - b * K_acker));
  r.polynomial("eq8_11_closed_loop_charpoly", {"|sI - (A - bK)|", "|sI - (A - bK)|"}, closed);
  r.string("", {"eig(A - bK)", "eig(A - bK)"},
           clustered(ctl::pole(ctl::ss(A - b * K_acker, b, MatrixXd::Zero(1, 2), zero11()))));
  r.json("eq8_11_closed_loop_poles", chapter::expand(chapter::cluster_roots(placed.poles)));
  r.value("eq8_11_place_charpoly_error", {"place: characteristic-polynomial error", "place: 特性多項式の誤差"},
          sig(placed.charpoly_error));
  r.text({"The double pole -1 is checked through the polynomial: an eigenvalue solver returns a double root as two "
          "values about 1e-8 apart, the coefficients stay exact.",
          "重根 -1 は特性多項式で確かめる: 固有値計算では重根が約 1e-8 離れた 2 つの値になるが、係数は正確。"});

  const VectorXd t = simpson_grid(8.0, 0.01);
  const VectorXd x0 = vec({1, 0});
  const Regulated run = regulate(A, b, MatrixXd::Identity(2, 2), K_acker, x0, t);
  program::Axes xs = time_axes(r.tr({"states", "状態"}), "x"), us = time_axes(r.tr({"input u = Kx (lecture) = -Kx (MATLAB)", "入力 u"}), "u");
  add_columns(xs, t, run.resp.x, "x");
  us.plot("u", t, run.u.col(0));
  r.figure(program::Figure{"fig8-1_pole_placement",
                       r.tr({"(8-6) with u = (-2 -4)x from x(0) = (1, 0)", "(8-6) に u = (-2 -4)x、x(0) = (1, 0)"}), {xs, us}});
  r.conclusion({"u = (-2 -4)x in the lecture's sign = -(2 4)x in MATLAB's: both poles at -1, the unstable system is "
                "stabilized",
                "講義の符号で u = (-2 -4)x、MATLAB の符号で K = (2 4): 極は 2 つとも -1 になり、不安定なシステムが安定化される"});
}

// 8-2, (8-12)-(8-15): faster convergence needs a larger input.
void gain_and_input(Report& r) {
  r.section("8-2", {"Optimal regulator: input and convergence (8-12)-(8-15)", "最適レギュレータ (例: 入力と出力)"});
  r.text({"ẋ = x + u (8-12), u = -kx (8-13): ẋ = (1 - k)x (8-14), x(t) = e^{(1-k)t} x(0) (8-15), x(0) = 1. "
          "The input u = -kx is largest at t = 0: peak |u| = k|x(0)|. The cost J = ∫(x² + u²)dt (q = r = 1 in "
          "(8-16)) is integrated numerically:",
          "ẋ = x + u (8-12)、u = -kx (8-13) で ẋ = (1 - k)x (8-14)、x(t) = e^{(1-k)t} x(0) (8-15)、x(0) = 1。"
          "入力 u = -kx は t = 0 で最大: |u| の最大値 = k|x(0)|。評価関数 J = ∫(x² + u²)dt ((8-16) で q = r = 1) を数値積分:"});
  const MatrixXd A = MatrixXd::Ones(1, 1), B = MatrixXd::Ones(1, 1), Q = MatrixXd::Ones(1, 1), R = MatrixXd::Ones(1, 1);
  const VectorXd ks = vec({2, 3, 5, 10});
  const VectorXd x0 = vec({1});
  VectorXd pole(ks.size()), peak_u(ks.size()), settling(ks.size()), cost(ks.size());
  std::vector<std::vector<std::string>> rows;
  program::Axes xs = time_axes("x(t)", "x"), us = time_axes("u(t) = -k x(t)", "u");
  for (Eigen::Index i = 0; i < ks.size(); ++i) {
    const MatrixXd K = MatrixXd::Constant(1, 1, ks(i));
    pole(i) = (A - B * K)(0, 0);
    const VectorXd t = simpson_grid(25.0 / (ks(i) - 1.0), 0.0005);
    const Regulated run = regulate(A, B, MatrixXd::Ones(1, 1), K, x0, t, Q, R);
    peak_u(i) = run.peak_u;
    settling(i) = run.settling;
    cost(i) = run.cost;
    rows.push_back({fmt(ks(i)), fmt(pole(i)), fmt(settling(i)) + " s", fmt(peak_u(i)), fmt(cost(i), 6)});
    const VectorXd ts = simpson_grid(4.0, 0.01);
    const Regulated shown = regulate(A, B, MatrixXd::Ones(1, 1), K, x0, ts);
    xs.plot("k = " + fmt(ks(i)), ts, shown.resp.x.col(0));
    us.plot("k = " + fmt(ks(i)), ts, shown.u.col(0));
  }
  r.table({"k", r.tr({"pole 1 - k", "極 1 - k"}), r.tr({"2 % settling", "2 % 整定時間"}), "max |u|", "J = ∫(x² + u²)dt"}, rows);
  r.json("eq8_15_k", ks);
  r.json("eq8_15_pole", pole);
  r.json("eq8_15_settling_time", settling);
  r.json("eq8_15_peak_u", peak_u);
  r.json("eq8_15_cost", cost);
  r.figure(program::Figure{"fig8-2_gain_and_input", r.tr({"(8-15): larger k, faster x, larger u", "(8-15): k が大きいほど x は速く収束し u は大きい"}),
                       {xs, us}});
  r.conclusion({"a larger k moves the pole 1 - k left (faster: settling ln 50/(k - 1)) but needs the input k|x(0)|; "
                "J = (1 + k²)/(2(k - 1)) is smallest between k = 2 and k = 3",
                "k を大きくすると極 1 - k が左に移り速く収束する (整定時間 ln 50/(k - 1)) が、入力 k|x(0)| が必要になる。"
                "J = (1 + k²)/(2(k - 1)) は k = 2 と 3 の間で最小"});
}

// 8-2, (8-16)-(8-19): the LQR of the scalar example, in closed form and by lqr.
void lqr_summary(Report& r) {
  r.section("8-2", {"Optimal regulator (LQR) (8-16)-(8-19)", "最適レギュレータ (まとめ)"});
  r.text({"J = ∫(x'Qx + u'Ru)dt (8-16) is minimized by u = -R⁻¹B'Px (8-17), P the positive definite solution of "
          "PA + A'P - PBR⁻¹B'P + Q = 0 (8-18), and then J = x(0)'Px(0) (8-19). For ẋ = x + u with weights q, r, "
          "(8-18) reads 2P - P²/r + q = 0, so P = r + √(r² + qr) and k = P/r = 1 + √(1 + q/r):",
          "J = ∫(x'Qx + u'Ru)dt (8-16) を最小にする入力は u = -R⁻¹B'Px (8-17)、P は PA + A'P - PBR⁻¹B'P + Q = 0 (8-18) "
          "の正定解で、J = x(0)'Px(0) (8-19)。ẋ = x + u、重み q, r では (8-18) は 2P - P²/r + q = 0、よって "
          "P = r + √(r² + qr)、k = P/r = 1 + √(1 + q/r):"});
  const MatrixXd A = MatrixXd::Ones(1, 1), B = MatrixXd::Ones(1, 1);
  const VectorXd qs = vec({1, 10, 1}), rs = vec({1, 1, 10});
  const double x0 = 1.0;
  const Eigen::Index m = qs.size();
  VectorXd P_formula(m), P_lqr(m), k(m), pole(m), residual(m), J_formula(m), J_sim(m);
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index i = 0; i < m; ++i) {
    const MatrixXd Q = MatrixXd::Constant(1, 1, qs(i)), R = MatrixXd::Constant(1, 1, rs(i));
    P_formula(i) = rs(i) + std::sqrt(rs(i) * rs(i) + qs(i) * rs(i));
    const ctl::LqrResult d = ctl::lqr(A, B, Q, R);
    P_lqr(i) = d.S(0, 0);
    k(i) = d.K(0, 0);
    pole(i) = d.poles(0).real();
    residual(i) = ctl::care_checked(A, B, Q, R).residual;
    J_formula(i) = x0 * P_lqr(i) * x0;
    const Regulated run = regulate(A, B, MatrixXd::Ones(1, 1), d.K, vec({x0}), grid_for(d.poles), Q, R);
    J_sim(i) = run.cost;
    rows.push_back({fmt(qs(i)), fmt(rs(i)), program::format_number(P_formula(i), 10), program::format_number(P_lqr(i), 10),
                    fmt(k(i), 6), fmt(pole(i), 6), program::format_number(sig(residual(i)), 2), program::format_number(J_sim(i), 10)});
  }
  r.table({"q", "r", "r + √(r² + qr)", r.tr({"P = lqr S", "P (lqr の S)"}), "k = P/r", r.tr({"pole 1 - k", "極 1 - k"}),
           r.tr({"CARE residual", "Riccati 残差"}), "∫(qx² + ru²)dt"},
          rows);
  r.json("eq8_18_q", qs);
  r.json("eq8_18_r", rs);
  r.json("eq8_18_P_closed_form", P_formula);
  r.json("eq8_18_P", P_lqr);
  r.json("eq8_17_k", k);
  r.json("eq8_17_pole", pole);
  r.json("eq8_18_residual", residual);
  r.json("eq8_19_J_formula", J_formula);
  r.json("eq8_19_J_simulated", J_sim);
  r.value("eq8_19_relative_difference",
          {"max |∫(qx² + ru²)dt - x(0)Px(0)| / J (8-19)", "max |∫(qx² + ru²)dt - x(0)Px(0)| / J (8-19)"},
          sig(((J_sim - J_formula).array() / J_formula.array()).abs().maxCoeff()));
  r.conclusion({"q = r = 1 gives k = 1 + √2 = 2.414, the minimum of the table above; a larger r (input costs more) "
                "gives a smaller k, a larger q a larger k; the simulated cost equals x(0)Px(0) (8-19)",
                "q = r = 1 で k = 1 + √2 = 2.414 (上の表の最小値)。r を大きくすると (入力を重視) k は小さく、q を大きくすると k は大きい。"
                "シミュレーションの評価関数値は x(0)Px(0) (8-19) に一致"});
}

// 演習8-1: A with the poles -1, ±3j; c sees only the mode e^{-t}.
void exercise_8_1(Report& r) {
  r.section({"演習8-1"}, {"Poles and responses of a system with an undamped mode", "極と応答"});
  MatrixXd A(3, 3), b(3, 1), c(1, 3);
  A << 0, 1, 0, 0, 0, 1, -9, -9, -1;
  b << 0, 0, 1;
  c << 9, 0, 1;
  const ctl::StateSpace sys = ctl::ss(A, b, c, zero11());
  r.state_space("", {"(A, b, c)", "(A, b, c)"}, sys);
  const VectorXd p = tidy(ctl::charpoly(A));
  r.polynomial("ex8_1_charpoly", "|sI - A|", p);
  const VectorXcd poles = chapter::expand(chapter::cluster_roots(ctl::pole(sys)));
  r.complex_vector("ex8_1_poles", {"poles", "極"}, poles);
  r.text({"|sI - A| = (s + 1)(s² + 9): a decaying mode e^{-t} and an undamped oscillation at ω = 3 rad/s (poles ±3j).",
          "|sI - A| = (s + 1)(s² + 9): 減衰するモード e^{-t} と、減衰しない角周波数 3 rad/s の振動モード (極 ±3j)。"});
  const ctl::TransferFunction G = ctl::ss2tf(sys);
  r.transfer_function("", {"c(sI - A)⁻¹b", "c(sI - A)⁻¹b"}, ctl::tf(tidy(G.num), tidy(G.den)));
  const ctl::TransferFunction Gm = ctl::minreal(G);
  r.transfer_function("ex8_1_G_minreal", {"after minreal", "約分後"}, ctl::tf(tidy(Gm.num), tidy(Gm.den)));
  r.integer("ex8_1_obsv_rank", {"rank obsv(A, c)", "rank obsv(A, c)"}, ctl::rank(ctl::obsv(A, c)));
  r.matrix("ex8_1_cA", {"cA (= -c: c is a left eigenvector of A)", "cA (= -c: c は A の左固有ベクトル)"}, c * A);

  const VectorXd t = simpson_grid(20.0, 0.001);
  const std::vector<double> show{1.0, 2.0, 5.0, 10.0};
  auto at = [&](const VectorXd& y) {
    VectorXd out(static_cast<Eigen::Index>(show.size()));
    for (std::size_t k = 0; k < show.size(); ++k) out(static_cast<Eigen::Index>(k)) = y(std::lround(show[k] / (t(1) - t(0))));
    return out;
  };
  // i) free responses from two initial states.
  const VectorXd x0a = vec({1, 0, 0}), x0b = vec({0, 1, 0});
  const ctl::Response ia = ctl::initial(sys, x0a, t), ib = ctl::initial(sys, x0b, t);
  // ii) the step u = 1 and u = 5 sin t (first-order hold: exact for the piecewise-linear input,
  // second order in dt for the sine).
  const ctl::Response st = ctl::step(sys, t);
  const MatrixXd u_sin = 5.0 * t.array().sin().matrix();
  const ctl::Response sn = ctl::lsim(sys, u_sin, t, VectorXd(), ctl::Hold::FOH);

  std::vector<std::vector<std::string>> rows;
  const VectorXd ya = at(ia.y.col(0)), yb = chop(at(ib.y.col(0))), x1a = at(ia.x.col(0)), x1b = at(ib.x.col(0));
  const VectorXd ys = at(st.y.col(0)), x1s = at(st.x.col(0)), yn = at(sn.y.col(0)), x1n = at(sn.x.col(0));
  for (std::size_t k = 0; k < show.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    rows.push_back({fmt(show[k]), fmt(x1a(i), 6), fmt(ya(i), 6), fmt(x1b(i), 6), fmt(yb(i), 6), fmt(x1s(i), 6), fmt(ys(i), 6),
                    fmt(x1n(i), 6), fmt(yn(i), 6)});
  }
  r.text({"i) u = 0 from x(0) = (1, 0, 0) and (0, 1, 0); ii) u = 1 and u = 5 sin t from x(0) = 0:",
          "i) u = 0、初期値 x(0) = (1, 0, 0) と (0, 1, 0)。ii) u = 1 と u = 5 sin t、初期値 0:"},
         true);
  r.table({"t [s]", "x₁ (1,0,0)", "y (1,0,0)", "x₁ (0,1,0)", "y (0,1,0)", "x₁ (u = 1)", "y (u = 1)", "x₁ (5 sin t)", "y (5 sin t)"},
          rows);
  r.json("ex8_1_t", vec({1, 2, 5, 10}));
  r.json("ex8_1_initial_100_y", ya);
  r.json("ex8_1_initial_100_x1", x1a);
  r.json("ex8_1_initial_010_y", yb);
  r.json("ex8_1_initial_010_x1", x1b);
  r.json("ex8_1_step_y", ys);
  r.json("ex8_1_step_x1", x1s);
  r.json("ex8_1_sine_y", yn);
  r.json("ex8_1_sine_x1", x1n);
  // the oscillation left in the states after e^{-t} has died out (t >= 10 s)
  const Eigen::Index tail = std::lround(10.0 / (t(1) - t(0)));
  const double swing = st.x.col(0).tail(t.size() - tail).maxCoeff() - st.x.col(0).tail(t.size() - tail).minCoeff();
  r.value("ex8_1_step_x1_swing",
          {"ii) step: peak-to-peak of x₁ over 10 ≤ t ≤ 20 s", "ii) ステップ: 10 ≤ t ≤ 20 s での x₁ の振れ幅 (峰-峰)"},
          sig(swing, 6));

  const std::vector<std::pair<std::string, const ctl::Response*>> runs{
      {"ex8-1_initial_100", &ia}, {"ex8-1_initial_010", &ib}, {"ex8-1_step", &st}, {"ex8-1_sine", &sn}};
  const std::vector<Text> titles{{"Exercise 8-1 i) u = 0, x(0) = (1, 0, 0)", "演習8-1 i) u = 0, x(0) = (1, 0, 0)"},
                                 {"Exercise 8-1 i) u = 0, x(0) = (0, 1, 0)", "演習8-1 i) u = 0, x(0) = (0, 1, 0)"},
                                 {"Exercise 8-1 ii) u = 1", "演習8-1 ii) u = 1"},
                                 {"Exercise 8-1 ii) u = 5 sin t", "演習8-1 ii) u = 5 sin t"}};
  for (std::size_t k = 0; k < runs.size(); ++k) {
    program::Axes xs = time_axes(r.tr({"states", "状態"}), "x"), ys_ax = time_axes(r.tr({"output y = 9x₁ + x₃", "出力 y = 9x₁ + x₃"}), "y");
    add_columns(xs, t, runs[k].second->x, "x");
    ys_ax.plot("y", t, chop(VectorXd(runs[k].second->y.col(0))));
    r.figure(program::Figure{runs[k].first, r.tr(titles[k]), {xs, ys_ax}});
  }
  r.conclusion({"the states carry the undamped mode ±3j (and the input modes); the output does not: cA = -c, so "
                "ẏ = -y + u and y = e^{-t}y(0) for u = 0, G(s) = 1/(s + 1) — the oscillation is unobservable from y",
                "状態には減衰しない振動モード ±3j (と入力モード) が現れるが、出力には現れない: cA = -c なので ẏ = -y + u、"
                "u = 0 では y = e^{-t}y(0)、G(s) = 1/(s + 1) — 振動は y から不可観測"});
}

// The 4-state system of 演習7 / 演習8-2.
struct Plant4 {
  MatrixXd A, b, c;
};
Plant4 plant4() {
  Plant4 p{MatrixXd(4, 4), MatrixXd(4, 1), MatrixXd(1, 4)};
  p.A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  p.b << 0, 0, 1, 0;
  p.c << 1, 0, 0, 0;
  return p;
}

// 演習8-2, 8-3: all poles at -1 and at -3, and the regulated responses.
void exercise_8_2(Report& r) {
  r.section({"演習8-2, 8-3"}, {"Pole placement on the 4-state system and its responses", "極配置を行う状態フィードバック則と応答"});
  const Plant4 P = plant4();
  r.matrix("", "A", P.A);
  r.text({"b = (0 0 1 0)ᵀ, c = (1 0 0 0)", "b = (0 0 1 0)ᵀ, c = (1 0 0 0)"});
  r.polynomial("ex8_2_charpoly_open", "|sI - A|", tidy(ctl::charpoly(P.A)));
  r.string("", {"poles of A", "A の極"}, clustered(ctl::pole(ctl::ss(P.A, P.b, P.c, zero11()))));
  r.flag("ex8_2_controllable", {"(A, b) controllable (演習7)", "(A, b) 可制御 (演習7)"}, ctl::is_controllable(P.A, P.b),
         {"yes", "可制御"}, {"no", "不可制御"});
  const VectorXd x0 = vec({1, 0, 1, 0});
  // The unstable mode e^t: its left eigenvector w (wA = w) measures how much of it x(0) holds.
  const Eigen::RowVectorXd w = vec({0, 0, 1, -1}).transpose();
  r.text({"The unstable mode e^t has the left eigenvector w = (0 0 1 -1) (wA = w): x(0) = (1, 0, 1, 0) excites it "
          "(wx(0) = 1), x(0) = e₁ would not (we₁ = 0). The responses of 演習8-3, 8-6 and 演習9 start from this x(0).",
          "不安定なモード e^t の左固有ベクトルは w = (0 0 1 -1) (wA = w): x(0) = (1, 0, 1, 0) はこのモードを含む "
          "(wx(0) = 1) が、x(0) = e₁ は含まない (we₁ = 0)。演習8-3, 8-6 と演習9 の応答はこの x(0) から始める。"});
  r.value("ex8_2_left_eigenvector_residual", {"max |wA - w|", "max |wA - w|"}, (w * P.A - w).cwiseAbs().maxCoeff());
  r.value("ex8_2_unstable_mode_in_x0", {"w x(0)", "w x(0)"}, w.dot(x0.transpose()));
  const VectorXd t = simpson_grid(15.0, 0.005);
  std::vector<std::vector<std::string>> rows;
  std::vector<double> settle, peak;
  for (double pole : {-1.0, -3.0}) {
    const std::string d = pole == -1.0 ? "m1" : "m3";
    const std::string at = fmt(pole);
    const VectorXcd want = VectorXcd::Constant(4, pole);
    const std::string mark = pole == -1.0 ? "①" : "②";
    r.text({mark + " all poles at " + at + ":", mark + " 全ての極を " + at + " にする:"}, true);
    const MatrixXd Ka = ctl::acker(P.A, P.b, want);
    const ctl::PlaceResult pr = ctl::place_checked(P.A, P.b, want);
    const ctl::PlaceResult ea = ctl::placement_errors(P.A, P.b, Ka, want);
    r.matrix("ex8_2_" + d + "_K_acker",
             {"acker(A, b, p): K for u = -Kx (MATLAB)", "acker(A, b, p): u = -Kx の K (MATLAB)"}, tidy(Ka));
    r.matrix("ex8_2_" + d + "_K_lecture", {"lecture's sign: u = Kx with K", "講義の符号: u = Kx の K"}, tidy(MatrixXd(-Ka)));
    r.matrix("ex8_2_" + d + "_K_place", {"place(A, b, p): K (u = -Kx)", "place(A, b, p): K (u = -Kx)"}, tidy(pr.K));
    r.polynomial("ex8_2_" + d + "_charpoly", {"|sI - (A - bK)|", "|sI - (A - bK)|"},
                 tidy(ctl::charpoly(P.A - P.b * Ka)));
    r.string("", {"expected (s - p)⁴", "目標 (s - p)⁴"}, program::format_polynomial(ctl::poly(want)));
    r.value("ex8_2_" + d + "_acker_charpoly_error", {"charpoly error: acker", "特性多項式の誤差: acker"},
            sig(ea.charpoly_error));
    r.value("ex8_2_" + d + "_place_charpoly_error", {"charpoly error: place", "特性多項式の誤差: place"},
            sig(pr.charpoly_error));
    r.value("ex8_2_" + d + "_acker_place_difference", {"max |K_acker - K_place|", "max |K_acker - K_place|"},
            sig((Ka - pr.K).cwiseAbs().maxCoeff()));

    const Regulated run = regulate(P.A, P.b, P.c, Ka, x0, t);
    r.json("ex8_3_" + d + "_peak_u", run.peak_u);
    r.json("ex8_3_" + d + "_peak_y", run.peak_y);
    r.json("ex8_3_" + d + "_settling_time", run.settling);
    rows.push_back({at + " (×4)", row(tidy(MatrixXd(-Ka)), 5), fmt(run.peak_y), fmt(run.peak_u), fmt(run.settling) + " s"});
    settle.push_back(run.settling);
    peak.push_back(run.peak_u);
    program::Axes ys = time_axes(r.tr({"output y = x₁", "出力 y = x₁"}), "y"), xs = time_axes(r.tr({"states", "状態"}), "x"),
              us = time_axes(r.tr({"input u", "制御入力 u"}), "u");
    ys.plot("y", t, run.resp.y.col(0));
    add_columns(xs, t, run.resp.x, "x");
    us.plot("u", t, run.u.col(0));
    r.figure(program::Figure{"ex8-3_poles_" + d,
                         r.tr({"Exercise 8-3: all poles at " + at + ", x(0) = (1, 0, 1, 0)",
                                "演習8-3 全ての極を " + at + "、x(0) = (1, 0, 1, 0)"}),
                         {ys, xs, us}});
  }
  r.text({"演習8-3: the regulated responses from x(0) = (1, 0, 1, 0) (settling: ‖x(t)‖ stays below 2 % of ‖x(0)‖):",
          "演習8-3: x(0) = (1, 0, 1, 0) からの応答 (整定時間: ‖x(t)‖ が ‖x(0)‖ の 2 % 以下にとどまる時刻):"},
         true);
  r.table({r.tr({"poles", "極"}), r.tr({"u = Kx (lecture)", "u = Kx (講義の符号)"}), "max |y|", "max |u|", r.tr({"settling", "整定時間"})},
          rows);
  r.conclusion({"poles at -3 settle in " + fmt(settle[1], 3) + " s instead of " + fmt(settle[0], 3) + " s but need max |u| = " +
                    fmt(peak[1], 3) + " instead of " + fmt(peak[0], 3),
                "極を -3 にすると整定時間は " + fmt(settle[0], 3) + " s から " + fmt(settle[1], 3) + " s に短くなるが、入力の最大値は " +
                    fmt(peak[0], 3) + " から " + fmt(peak[1], 3) + " に増える"});
}

// 演習8-4 .. 8-6: LQR with three weightings, poles, responses.
void exercise_8_4(Report& r) {
  r.section({"演習8-4 .. 8-6"}, {"Optimal regulators with three weightings", "最適レギュレータと重みの効果"});
  const Plant4 P = plant4();
  struct Weight {
    double q, r;
    std::string key, label;
  };
  const std::vector<Weight> ws{{1, 1, "w1", "Q = I, r = 1"}, {1, 1000, "w2", "Q = I, r = 1000"}, {1000, 1, "w3", "Q = 1000 I, r = 1"}};
  const VectorXd x0 = vec({1, 0, 1, 0});
  std::vector<std::vector<std::string>> rows;
  program::Axes ys = time_axes(r.tr({"output y = x₁", "出力 y = x₁"}), "y"), us = time_axes(r.tr({"input u", "制御入力 u"}), "u"),
            ns = time_axes("‖x(t)‖", "‖x‖");
  program::Axes pz{r.tr({"closed-loop poles", "閉ループ系の極"}), "Re", "Im", false, false, true, {}, {}, {}, {}};
  const VectorXd t_show = simpson_grid(15.0, 0.005);
  std::vector<Regulated> runs;
  std::vector<VectorXcd> closed;
  for (const Weight& w : ws) {
    const MatrixXd Q = w.q * MatrixXd::Identity(4, 4), R = MatrixXd::Constant(1, 1, w.r);
    r.text({"④ " + w.label + ":", "④ " + w.label + ":"}, true);
    const ctl::LqrResult d = ctl::lqr(P.A, P.b, Q, R);
    const ctl::CareResult cr = ctl::care_checked(P.A, P.b, Q, R);
    r.matrix("ex8_4_" + w.key + "_K", {"K = lqr(A, b, Q, r) (u = -Kx)", "K = lqr(A, b, Q, r) (u = -Kx)"}, d.K);
    if (!r.options().brief) r.matrix("", {"P (8-18)", "P (8-18)"}, d.S);
    r.json("ex8_4_" + w.key + "_q_r", vec({w.q, w.r}));
    if (r.options().json) r.json("ex8_4_" + w.key + "_P", d.S);
    r.value("ex8_4_" + w.key + "_residual", {"CARE residual (care_checked)", "Riccati 方程式の残差 (care_checked)"},
            sig(cr.residual));
    r.value("ex8_4_" + w.key + "_condition", {"condition of P (care_checked)", "P の条件数 (care_checked)"},
            sig(cr.condition, 3));
    r.value("", {"max |P_lqr - X_care|", "max |P_lqr - X_care|"}, sig((d.S - cr.X).cwiseAbs().maxCoeff()));
    r.complex_vector("ex8_5_" + w.key + "_poles", {"⑤ closed-loop poles eig(A - bK)", "⑤ 閉ループ系の極 eig(A - bK)"},
                     chop(d.poles));

    const Regulated run = regulate(P.A, P.b, P.c, d.K, x0, grid_for(d.poles), Q, R);
    const double J = x0.dot(d.S * x0);
    r.json("ex8_6_" + w.key + "_peak_u", run.peak_u);
    r.json("ex8_6_" + w.key + "_peak_y", run.peak_y);
    r.json("ex8_6_" + w.key + "_settling_time", run.settling);
    r.json("ex8_6_" + w.key + "_J_formula", J);
    r.json("ex8_6_" + w.key + "_J_simulated", run.cost);
    r.json("ex8_6_" + w.key + "_state_energy", run.state_energy);
    r.json("ex8_6_" + w.key + "_input_energy", run.input_energy);
    rows.push_back({w.label, fmt(chapter::max_real(d.poles)), fmt(run.peak_u), fmt(run.settling) + " s", fmt(run.state_energy),
                    fmt(run.input_energy), program::format_number(J, 8), program::format_number(run.cost, 8)});
    const Regulated shown = regulate(P.A, P.b, P.c, d.K, x0, t_show);
    ys.plot(w.label, t_show, shown.resp.y.col(0));
    us.plot(w.label, t_show, shown.u.col(0));
    ns.plot(w.label, t_show, row_norms(shown.resp.x));
    pz.add(w.label, d.poles.real(), d.poles.imag(), "x");
    runs.push_back(run);
    closed.push_back(d.poles);
  }
  pz.hlines.push_back({0.0, ""});
  pz.vlines.push_back({0.0, ""});
  r.text({"⑥ Initial responses from x(0) = (1, 0, 1, 0); J = x(0)'Px(0) (8-19) against the cost integrated along "
          "the simulated response:",
          "⑥ x(0) = (1, 0, 1, 0) からの初期値応答。J = x(0)'Px(0) (8-19) とシミュレーションで積分した評価関数の比較:"},
         true);
  r.table({r.tr({"weights", "重み"}), r.tr({"slowest pole", "最も遅い極"}), "max |u|", r.tr({"settling", "整定時間"}), "∫x'x dt",
           "∫u² dt", "x(0)'Px(0)", "∫(x'Qx + ru²)dt"},
          rows);
  r.figure(program::Figure{"ex8-6_lqr_initial",
                       r.tr({"Exercise 8-6: LQR initial responses, x(0) = (1, 0, 1, 0)", "演習8-6 最適レギュレータの初期値応答"}),
                       {ys, us, ns}});
  r.figure(program::Figure{"ex8-5_lqr_poles", r.tr({"Exercise 8-5: closed-loop poles", "演習8-5 閉ループ系の極"}), {pz}});
  r.conclusion({"r = 1000 (input expensive): ∫u² = " + fmt(runs[1].input_energy, 3) + " instead of " + fmt(runs[0].input_energy, 3) +
                    ", but ∫x'x = " + fmt(runs[1].state_energy, 3) + " instead of " + fmt(runs[0].state_energy, 3) +
                    " (the unstable pole 1 is just mirrored to about -1); Q = 1000 I (states expensive): ∫x'x = " +
                    fmt(runs[2].state_energy, 3) + " for ∫u² = " + fmt(runs[2].input_energy, 3) + " (max |u| = " + fmt(runs[2].peak_u, 3) +
                    "); the 2 % settling does not improve: the slow pole near -0.6 hardly moves (" + fmt(chapter::max_real(closed[0]), 3) +
                    " → " + fmt(chapter::max_real(closed[2]), 3) + ")",
                "r = 1000 (入力を重視): ∫u² = " + fmt(runs[1].input_energy, 3) + " (r = 1 では " + fmt(runs[0].input_energy, 3) + ") だが ∫x'x = " +
                    fmt(runs[1].state_energy, 3) + " (同 " + fmt(runs[0].state_energy, 3) +
                    ")。不安定な極 1 はほぼ -1 に鏡映されるだけ。Q = 1000 I (状態を重視): ∫x'x = " + fmt(runs[2].state_energy, 3) +
                    "、その代わり ∫u² = " + fmt(runs[2].input_energy, 3) + " (max |u| = " + fmt(runs[2].peak_u, 3) + ")。ただし -0.6 付近の遅い極はほとんど動かず (" + fmt(chapter::max_real(closed[0]), 3) + " → " +
                    fmt(chapter::max_real(closed[2]), 3) + ")、2 % 整定時間は短くならない"});
}

// 8-2, (8-16)-(8-19) once more: the LQ problem on a finite horizon T as a nonlinear program,
// transcribed by Hermite-Simpson collocation and solved by Ipopt, against the LQR of 演習8-4 (w1).
void lq_as_nlp(Report& r) {
  r.section("8-2", {"The finite-horizon LQ problem as an NLP (Ipopt)", "有限時間 LQ 問題を非線形計画問題として解く (Ipopt)"});
  r.text({"A first check of optimization by NLP: minimize ∫₀ᵀ (x'Qx + u'Ru)dt for ẋ = Ax + Bu, x(0) = x0, x(T) free, "
          "by direct collocation (Hermite-Simpson, h = 0.025, the states and inputs at the grid points are the unknowns, "
          "the dynamics are equality constraints) and Ipopt's interior-point method. The finite-horizon optimum "
          "J_T = x0'P(0)x0 grows with T towards the infinite-horizon cost x0'Sx0 (8-19), and u(0) tends to the LQR's "
          "-Kx0 (8-17). The 4-state system of 演習8-2 with Q = I, r = 1, x(0) = (1, 0, 1, 0):",
          "NLP による最適化の最初の確認: ẋ = Ax + Bu, x(0) = x0, x(T) 自由のもとで ∫₀ᵀ (x'Qx + u'Ru)dt を最小化する。"
          "直接コロケーション (Hermite-Simpson 法、h = 0.025、格子点の状態と入力が未知数、状態方程式が等式制約) と Ipopt "
          "の内点法で解く。有限時間の最適値 J_T = x0'P(0)x0 は T とともに無限時間の評価関数値 x0'Sx0 (8-19) に近づき、"
          "u(0) は LQR の -Kx0 (8-17) に近づく。演習8-2 の 4 次系、Q = I, r = 1, x(0) = (1, 0, 1, 0):"});
  const Plant4 P = plant4();
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = MatrixXd::Ones(1, 1);
  const VectorXd x0 = vec({1, 0, 1, 0});
  const ctl::LqrResult d = ctl::lqr(P.A, P.b, Q, R);
  const double J_inf = x0.dot(d.S * x0);
  const double u_inf = -(d.K * x0)(0);
  const MatrixXd A = P.A, B = P.b;
  auto dynamics = [A, B](const auto& x, const auto& u) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    return Eigen::Matrix<S, Eigen::Dynamic, 1>(A.cast<S>() * x + B.cast<S>() * u);
  };
  auto cost = [Q, R](const auto& x, const auto& u) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    return S((x.transpose() * Q.cast<S>() * x).value() + (u.transpose() * R.cast<S>() * u).value());
  };
  const VectorXd horizons = vec({2, 5, 10});
  const Eigen::Index nh = horizons.size();
  VectorXd J(nh), gap(nh), u0(nh), iterations(nh), seconds(nh);
  bool solved = true;
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index i = 0; i < nh; ++i) {
    ctl::OcpProblem p;
    p.x0 = x0;
    p.nu = 1;
    p.T = horizons(i);
    p.N = static_cast<int>(std::lround(horizons(i) / 0.025));  // h = 0.025: the O(h⁴) cost error stays below the gap
    p.method = ctl::Collocation::hermite_simpson;
    p.exact_hessian = true;  // a QP: Newton's method on it needs a handful of iterations
    p.nlp.tolerance = 1e-10;
    const ctl::OcpResult res = ctl::solve_ocp(p, dynamics, cost);
    solved = solved && res.nlp.status == ctl::NlpStatus::solved;
    J(i) = res.cost;
    gap(i) = (J_inf - res.cost) / J_inf;
    u0(i) = res.U(0, 0);
    iterations(i) = res.nlp.iterations;
    seconds(i) = res.nlp.solve_seconds;
    rows.push_back({fmt(horizons(i)), std::to_string(p.N), program::format_number(J(i), 10), program::format_number(J_inf, 10),
                    program::format_number(sig(gap(i)), 2), program::format_number(u0(i), 8), program::format_number(u_inf, 8),
                    std::to_string(res.nlp.iterations) + " (" + ctl::status_name(res.nlp.status) + ")"});
  }
  r.table({r.tr({"horizon T", "区間 T"}), "N", r.tr({"NLP cost J_T", "NLP の評価関数値 J_T"}), "x0'Sx0 (8-19)",
           r.tr({"relative gap", "相対差"}), "u(0)", "-Kx0 (8-17)", r.tr({"Ipopt iterations", "Ipopt 反復回数"})},
          rows);
  r.json("lq_nlp_T", horizons);
  r.json("lq_nlp_cost", J);
  r.json("lq_nlp_J_lqr", J_inf);
  r.json("lq_nlp_gap", gap);
  r.json("lq_nlp_u0", u0);
  r.json("lq_nlp_minus_Kx0", u_inf);
  r.json("lq_nlp_iterations", iterations);
  r.json("lq_nlp_solved", solved);
  if (!solved)
    r.conclusion({"Ipopt did not solve every horizon: see the last column", "Ipopt がすべての T で解けたわけではない: 最後の列を参照"});
  r.conclusion({"the gap (x0'Sx0 - J_T)/x0'Sx0 falls from " + program::format_number(sig(gap(0)), 2) + " (T = 2) to " +
                    program::format_number(sig(gap(nh - 1)), 2) + " (T = 10), about as e^{2 max Re λ T} of the slowest closed-loop "
                    "pole: on a long horizon the optimal control is the LQR u = -Kx",
                "相対差 (x0'Sx0 - J_T)/x0'Sx0 は " + program::format_number(sig(gap(0)), 2) + " (T = 2) から " +
                    program::format_number(sig(gap(nh - 1)), 2) + " (T = 10) に減る (最も遅い閉ループ極で e^{2 max Re λ T} 程度): "
                    "長い区間の最適制御は LQR の u = -Kx になる"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch08_regulator",
      {"Regulators: pole placement and LQR", "レギュレータ"},
      "8-1, 8-2, (8-1)-(8-19), 演習8-1 .. 8-6",
      {{"eq8_6_A, eq8_6_b, eq8_6_poles", "the example (8-6) and the poles 1 ± sqrt 2 of A"},
       {"eq8_9_charpoly_open, eq8_10_desired", "|sI - A| and the desired (s + 1)^2 (8-10)"},
       {"eq8_11_K_lecture", "(8-11) gain for u = Kx (lecture's sign), from k_i = a_i - alpha_i (8-5)"},
       {"eq8_8_closed_loop", "A + bK with the lecture's K (8-8)"},
       {"eq8_11_K_acker, eq8_11_K_place", "acker / place gain for u = -Kx (MATLAB's sign)"},
       {"eq8_11_closed_loop_charpoly, eq8_11_closed_loop_poles, eq8_11_place_charpoly_error", "|sI - (A - bK)|, its roots, place's check"},
       {"eq8_15_k, eq8_15_pole, eq8_15_settling_time, eq8_15_peak_u, eq8_15_cost",
        "x' = x + u, u = -kx, x(0) = 1: k, 1 - k, 2 % settling, max |u|, integral of x^2 + u^2"},
       {"eq8_18_q, eq8_18_r, eq8_18_P_closed_form, eq8_18_P, eq8_18_residual", "scalar LQR: weights, r + sqrt(r^2 + qr), lqr's P, CARE residual"},
       {"eq8_17_k, eq8_17_pole", "k = P/r (8-17) and the pole 1 - k"},
       {"eq8_19_J_formula, eq8_19_J_simulated, eq8_19_relative_difference", "x(0)Px(0) (8-19) and the integrated cost"},
       {"ex8_1_charpoly, ex8_1_poles, ex8_1_G_minreal, ex8_1_obsv_rank, ex8_1_cA", "演習8-1: |sI - A|, poles, c(sI-A)^-1 b, rank obsv, cA"},
       {"ex8_1_t, ex8_1_<run>_y, ex8_1_<run>_x1", "y and x1 at t = 1, 2, 5, 10 for run = initial_100, initial_010, step, sine (u = 5 sin t)"},
       {"ex8_1_step_x1_swing", "peak-to-peak of x1 of the step response over 10 <= t <= 20"},
       {"ex8_2_charpoly_open, ex8_2_controllable", "演習8-2: |sI - A|, (A, b) controllable"},
       {"ex8_2_left_eigenvector_residual, ex8_2_unstable_mode_in_x0", "max |wA - w| for w = (0 0 1 -1), and w x(0)"},
       {"ex8_2_<d>_K_acker, ex8_2_<d>_K_lecture, ex8_2_<d>_K_place", "d = m1 (poles at -1), m3 (at -3): K for u = -Kx, -K, place's K"},
       {"ex8_2_<d>_charpoly, ex8_2_<d>_acker_charpoly_error, ex8_2_<d>_place_charpoly_error, ex8_2_<d>_acker_place_difference",
        "|sI - (A - bK)| and the placement checks"},
       {"ex8_3_<d>_peak_u, ex8_3_<d>_peak_y, ex8_3_<d>_settling_time", "演習8-3 from x(0) = (1, 0, 1, 0): max |u|, max |y|, last time ||x|| > 2 % of ||x(0)||"},
       {"ex8_4_<w>_q_r, ex8_4_<w>_K, ex8_4_<w>_P, ex8_4_<w>_residual, ex8_4_<w>_condition",
        "演習8-4, w = w1 (Q = I, r = 1), w2 (r = 1000), w3 (Q = 1000 I): weights (q, r), K, P, CARE residual and condition"},
       {"ex8_5_<w>_poles", "演習8-5 closed-loop poles"},
       {"ex8_6_<w>_peak_u, ex8_6_<w>_peak_y, ex8_6_<w>_settling_time, ex8_6_<w>_state_energy, ex8_6_<w>_input_energy",
        "演習8-6 from x(0) = (1, 0, 1, 0): max |u|, max |y|, settling, integrals of x'x and u^2"},
       {"ex8_6_<w>_J_formula, ex8_6_<w>_J_simulated", "x(0)'Px(0) (8-19) and the integrated cost"},
       {"lq_nlp_T, lq_nlp_cost, lq_nlp_J_lqr, lq_nlp_gap",
        "finite-horizon LQ as an NLP (Hermite-Simpson, h = 0.025, Ipopt), 4-state system, Q = I, r = 1: horizons T, "
        "NLP costs J_T, x0'Sx0, relative gaps (x0'Sx0 - J_T)/x0'Sx0"},
       {"lq_nlp_u0, lq_nlp_minus_Kx0, lq_nlp_iterations, lq_nlp_solved",
        "the NLP's u(0) for each T, the LQR's -Kx0, Ipopt iterations, all solved"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("8", {"Regulators", "レギュレータ"});
    pole_placement(r);
    gain_and_input(r);
    lqr_summary(r);
    exercise_8_1(r);
    exercise_8_2(r);
    exercise_8_4(r);
    lq_as_nlp(r);
  });
}
