// Chapter 8 レギュレータ (regulator): pole placement by state feedback (8-1)-(8-11) with the
// example (8-6)-(8-11), the trade-off between convergence and input (8-12)-(8-15), the optimal
// regulator (8-16)-(8-19) and the finite-horizon LQ problem of the example (8-12) as an NLP; 演習8
// is walked through at the end, with the reference solution when solutions/ is built
// (chapter_exercise.hpp).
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

#include "chapter_exercise.hpp"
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
// input u = -Kx, the output y = Cx, and what the examples compare.
struct Regulated {
  ctl::Response resp;  // resp.x: states, resp.y: output
  MatrixXd u;          // N x m input
  double peak_u = 0.0;
  double settling = 0.0;  // last time ‖x(t)‖ > 2 % of ‖x0‖
  double cost = 0.0;      // ∫(x'Qx + u'Ru)dt by Simpson's rule (when Q, R are given)
};

Regulated regulate(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& K, const VectorXd& x0,
                   const VectorXd& t, const MatrixXd& Q = {}, const MatrixXd& R = {}) {
  Regulated out;
  out.resp = ctl::initial(ctl::ss(A - B * K, B, C, MatrixXd::Zero(C.rows(), B.cols())), x0, t);
  out.u = -out.resp.x * K.transpose();
  out.peak_u = out.u.cwiseAbs().maxCoeff();
  out.settling = settling_time(t, row_norms(out.resp.x), 0.02 * x0.norm());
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
          placed.charpoly_error);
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
          ((J_sim - J_formula).array() / J_formula.array()).abs().maxCoeff());
  r.conclusion({"q = r = 1 gives k = 1 + √2 = 2.414, the minimum of the table above; a larger r (input costs more) "
                "gives a smaller k, a larger q a larger k; the simulated cost equals x(0)Px(0) (8-19)",
                "q = r = 1 で k = 1 + √2 = 2.414 (上の表の最小値)。r を大きくすると (入力を重視) k は小さく、q を大きくすると k は大きい。"
                "シミュレーションの評価関数値は x(0)Px(0) (8-19) に一致"});
}

// 8-2, (8-16)-(8-19) once more: the LQ problem on a finite horizon T as a nonlinear program,
// transcribed by Hermite-Simpson collocation and solved by Ipopt, against the LQR of the example
// (8-12) with q = r = 1.
void lq_as_nlp(Report& r) {
  r.section("8-2", {"The finite-horizon LQ problem as an NLP (Ipopt)", "有限時間 LQ 問題を非線形計画問題として解く (Ipopt)"});
  r.text({"A first check of optimization by NLP: minimize ∫₀ᵀ (x'Qx + u'Ru)dt for ẋ = Ax + Bu, x(0) = x0, x(T) free, "
          "by direct collocation (Hermite-Simpson, h = 0.025, the states and inputs at the grid points are the unknowns, "
          "the dynamics are equality constraints) and Ipopt's interior-point method. The finite-horizon optimum "
          "J_T = x0'P(0)x0 grows with T towards the infinite-horizon cost x0'Sx0 (8-19), and u(0) tends to the LQR's "
          "-Kx0 (8-17). The example ẋ = x + u (8-12) with q = r = 1, x(0) = 1 (S = k = 1 + √2):",
          "NLP による最適化の最初の確認: ẋ = Ax + Bu, x(0) = x0, x(T) 自由のもとで ∫₀ᵀ (x'Qx + u'Ru)dt を最小化する。"
          "直接コロケーション (Hermite-Simpson 法、h = 0.025、格子点の状態と入力が未知数、状態方程式が等式制約) と Ipopt "
          "の内点法で解く。有限時間の最適値 J_T = x0'P(0)x0 は T とともに無限時間の評価関数値 x0'Sx0 (8-19) に近づき、"
          "u(0) は LQR の -Kx0 (8-17) に近づく。例 ẋ = x + u (8-12)、q = r = 1、x(0) = 1 (S = k = 1 + √2):"});
  const MatrixXd A = MatrixXd::Ones(1, 1), B = MatrixXd::Ones(1, 1), Q = MatrixXd::Ones(1, 1), R = MatrixXd::Ones(1, 1);
  const VectorXd x0 = vec({1});
  const ctl::LqrResult d = ctl::lqr(A, B, Q, R);
  const double J_inf = x0.dot(d.S * x0);
  const double u_inf = -(d.K * x0)(0);
  auto dynamics = [A, B](const auto& x, const auto& u) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    return Eigen::Matrix<S, Eigen::Dynamic, 1>(A.cast<S>() * x + B.cast<S>() * u);
  };
  auto cost = [Q, R](const auto& x, const auto& u) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    return S((x.transpose() * Q.cast<S>() * x).value() + (u.transpose() * R.cast<S>() * u).value());
  };
  const VectorXd horizons = vec({0.5, 1, 2, 5});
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
  r.conclusion({"the gap (x0'Sx0 - J_T)/x0'Sx0 falls from " + program::format_number(gap(0), 2) + " (T = 0.5) to " +
                    program::format_number(gap(nh - 1), 2) + " (T = 5), about as e^{-2√2 T} (the closed-loop pole -√2, twice): "
                    "on a long horizon the optimal control is the LQR u = -Kx",
                "相対差 (x0'Sx0 - J_T)/x0'Sx0 は " + program::format_number(gap(0), 2) + " (T = 0.5) から " +
                    program::format_number(gap(nh - 1), 2) + " (T = 5) に減る (閉ループ極 -√2 の 2 倍で e^{-2√2 T} 程度): "
                    "長い区間の最適制御は LQR の u = -Kx になる"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch08_regulator",
      {"Regulators: pole placement and LQR", "レギュレータ"},
      "8-1, 8-2, (8-1)-(8-19), 演習8-1 .. 8-6 (with solutions/)",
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
       {"lq_nlp_T, lq_nlp_cost, lq_nlp_J_lqr, lq_nlp_gap",
        "finite-horizon LQ as an NLP (Hermite-Simpson, h = 0.025, Ipopt), x' = x + u (8-12), q = r = 1, x(0) = 1: "
        "horizons T, NLP costs J_T, x0'Sx0, relative gaps (x0'Sx0 - J_T)/x0'Sx0"},
       {"lq_nlp_u0, lq_nlp_minus_Kx0, lq_nlp_iterations, lq_nlp_solved",
        "the NLP's u(0) for each T, the LQR's -Kx0, Ipopt iterations, all solved"},
       {"exercise", "演習8 walked through: {program, items {K: the items of ex08_solution}} with solutions/, "
                    "otherwise {program: ex08, reference: absent}"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("8", {"Regulators", "レギュレータ"});
    pole_placement(r);
    gain_and_input(r);
    lqr_summary(r);
    lq_as_nlp(r);
    chapter::exercise_items(r, {"1", "2", "3", "4", "5", "6"});
  });
}
