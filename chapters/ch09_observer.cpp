// Chapter 9 オブザーバ (observer): the full-order observer (9-1)-(9-5), the minimal-order observer
// (9-6)-(9-13), the observer-based regulator and the separation of its poles (9-14)-(9-16), on the
// example (8-6) of chapter 8 measured by y = x₁, and the steady-state Kalman filter (9-17)-(9-20)
// with a seeded sampled-plant run. 演習9 is walked through after 9-1, 9-3 and 9-4, with the
// reference solution when solutions/ is built (chapter_exercise.hpp).
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
// Signs: the library (MATLAB's place(A', C', p)') gives L for x̂' = Ax̂ + Bu + L(y - Cx̂),
// e' = (A - LC)e, and K for u = -Kx̂. The lecture writes -L(y - Cx̂) (9-4), e' = (A + LC)e (9-5) and
// u = Kx̂ (9-14): its L and K are the negatives. Both are printed where the lecture has a gain.
#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

std::string fmt(double x, int digits = 4) { return program::format_number(x, digits); }

// Roots of a k-fold pole scatter by about eps^(1/k) relative (1e-4 for k = 4): grouped with a
// tolerance of 1e-2, printed as the mean with its multiplicity and the largest spread.
std::string clustered(const VectorXcd& p) {
  const auto cs = chapter::cluster_roots(p, 1e-2);
  double spread = 0.0;
  for (const auto& c : cs) spread = std::max(spread, c.spread);
  return chapter::format_clusters(cs) + (spread > 1e-12 ? "   (computed values within " + program::format_number(sig(spread), 2) + ")" : "");
}

// The example (8-6) of chapter 8 (poles 1 ± √2), with the measured output y = x₁.
ctl::StateSpace example_8_6() {
  MatrixXd A(2, 2), b(2, 1), c(1, 2);
  A << 0, 1, 1, 2;
  b << 0, 1;
  c << 1, 0;
  return ctl::ss(A, b, c, zero11());
}

// The initial state of the runs (the estimate starts at x̂(0) = 0) and the observer poles of this chapter.
VectorXd initial_state() { return vec({1, 1}); }
constexpr double kObserverPole = -4.0;

// Plant and observer run together: the observer model has inputs [u; y] (full_order_observer,
// MinimalObserver::system()), its state ξ and output x̂. The connection has state [x; ξ], input u
// and outputs [y; x̂].
ctl::StateSpace with_observer(const ctl::StateSpace& plant, const ctl::StateSpace& obs) {
  const Eigen::Index n = plant.states(), q = obs.states(), m = plant.inputs(), p = plant.outputs();
  const MatrixXd Bu = obs.B.leftCols(m), By = obs.B.rightCols(p), Du = obs.D.leftCols(m), Dy = obs.D.rightCols(p);
  MatrixXd A(n + q, n + q), B(n + q, m), C(p + n, n + q), D(p + n, m);
  A << plant.A, MatrixXd::Zero(n, q), By * plant.C, obs.A;
  B << plant.B, Bu + By * plant.D;
  C << plant.C, MatrixXd::Zero(p, q), Dy * plant.C, obs.C;
  D << plant.D, Du + Dy * plant.D;
  return ctl::ss(A, B, C, D);
}

// The connection of with_observer driven by the known input u = -Kx (the true state): the plant
// stays bounded, and the estimation error does not depend on u.
ctl::StateSpace driven_by(const ctl::StateSpace& sys, const MatrixXd& K) {
  MatrixXd F = MatrixXd::Zero(K.rows(), sys.states());
  F.leftCols(K.cols()) = K;
  return ctl::ss(sys.A - sys.B * F, sys.B, sys.C - sys.D * F, sys.D);
}

// The state feedback of (8-11), u = -(2 4)x (both poles at -1), the known input of the observer runs.
MatrixXd regulator_gain(const ctl::StateSpace& plant) {
  return ctl::acker(plant.A, plant.B, VectorXcd::Constant(plant.states(), -1.0));
}

// x - x̂ along a run of with_observer (states x in the first n columns, x̂ in the outputs after y).
MatrixXd estimation_error(const ctl::Response& run, Eigen::Index n, Eigen::Index p) {
  return run.x.leftCols(n) - run.y.middleCols(p, n);
}

// ‖e(t)‖ at t = 1, 2, 5, 10 s of a run on a uniform grid from 0.
VectorXd norms_at(const VectorXd& t, const MatrixXd& e) {
  const std::vector<double> show{1.0, 2.0, 5.0, 10.0};
  VectorXd out(4);
  for (std::size_t k = 0; k < show.size(); ++k)
    out(static_cast<Eigen::Index>(k)) = e.row(std::lround(show[k] / (t(1) - t(0)))).norm();
  return out;
}

// max over a few times of |e(t) - e^{Ft}e(0)| / ‖e(0)‖: the simulated error obeys e' = Fe.
double error_law_gap(const VectorXd& t, const MatrixXd& e, const MatrixXd& F, const VectorXd& e0) {
  double gap = 0.0;
  for (double at : {0.5, 1.0, 2.0, 5.0}) {
    const Eigen::Index k = std::lround(at / (t(1) - t(0)));
    gap = std::max(gap, (e.row(k).transpose() - ctl::expm(F * t(k)) * e0).cwiseAbs().maxCoeff() / e0.norm());
  }
  return gap;
}

// 9-1, (9-1)-(9-5): the full-order observer on the example (8-6), observer poles -4.
void full_order(Report& r) {
  r.section("9-1", {"Full-order observer (9-1)-(9-5)", "同次元オブザーバ"});
  const ctl::StateSpace plant = example_8_6();
  const Eigen::Index n = plant.states(), p = plant.outputs();
  r.text({"The example (8-6) of chapter 8 (x' = Ax + bu, poles 1 ± √2) with the measured output y = x₁ (c = (1 0)):",
          "第 8 章の例 (8-6) (ẋ = Ax + bu、極 1 ± √2) で、測定できる出力を y = x₁ (c = (1 0)) とする:"});
  r.matrix("", "A", plant.A);
  r.flag("eq9_1_observable", {"(c, A) observable (7-12)", "(c, A) 可観測 (7-12)"}, ctl::is_observable(plant.A, plant.C),
         {"yes", "可観測"}, {"no", "不可観測"});
  const VectorXd x0 = initial_state(), xhat0 = VectorXd::Zero(n);
  const VectorXd t = ctl::time_grid(10.0, 0.005);
  VectorXd z0(2 * n);
  z0 << x0, xhat0;

  // (9-2), (9-3): the model run open loop, x̂' = Ax̂ + Bu; the error obeys e' = Ae.
  const MatrixXd K = regulator_gain(plant);
  r.text({"The plant is driven by the known input u = -(2 4)x of (8-11), which keeps x bounded; the observer gets the "
          "same u (the error e = x - x̂ does not depend on u).",
          "制御対象には既知の入力として (8-11) の u = -(2 4)x を加え、x を有界に保つ。オブザーバにも同じ u を入れる "
          "(誤差 e = x - x̂ は u によらない)。"});
  const ctl::Response open =
      ctl::initial(driven_by(with_observer(plant, ctl::full_order_observer(plant, MatrixXd::Zero(n, p))), K), z0, t);
  const MatrixXd e_open = estimation_error(open, n, p);
  const VectorXd open_at = norms_at(t, e_open);
  r.text({"(9-2) without correction (L = 0), x(0) = (1, 1), x̂(0) = 0: e' = Ae and A has the unstable pole 1 + √2:",
          "(9-2) 修正なし (L = 0)、x(0) = (1, 1)、x̂(0) = 0: e' = Ae、A は不安定な極 1 + √2 をもつ:"});
  r.vector("eq9_2_error_norm", {"‖e(t)‖ at t = 1, 2, 5, 10 s", "t = 1, 2, 5, 10 s での ‖e(t)‖"}, open_at);

  const VectorXcd want = VectorXcd::Constant(n, kObserverPole);
  r.text({"With the correction L(y - cx̂) (9-4), both observer poles at -4:", "修正項 L(y - cx̂) (9-4) を加え、オブザーバの極を 2 つとも -4 にする:"},
         true);
  const MatrixXd L = ctl::observer_gain(plant.A, plant.C, want);
  const MatrixXd La = ctl::observer_gain_acker(plant.A, plant.C, want);
  r.matrix("eq9_4_L", {"L = place(A', c', p)' (x̂' = Ax̂ + Bu + L(y - cx̂))", "L = place(A', c', p)' (x̂' = Ax̂ + Bu + L(y - cx̂))"}, L);
  r.matrix("eq9_4_L_lecture",
           {"lecture's sign (9-4): x̂' = Ax̂ + Bu - L(y - cx̂) with L", "講義の符号 (9-4): x̂' = Ax̂ + Bu - L(y - cx̂) の L"},
           MatrixXd(-L));
  r.matrix("eq9_4_L_acker", {"acker(A', c', p)'", "acker(A', c', p)'"}, La);
  r.polynomial("eq9_5_charpoly", {"(9-5) |sI - (A - Lc)|", "(9-5) |sI - (A - Lc)| (講義: |sI - (A + Lc)|)"},
               ctl::charpoly(plant.A - L * plant.C));
  const ctl::Response run = ctl::initial(driven_by(with_observer(plant, ctl::full_order_observer(plant, L)), K), z0, t);
  const MatrixXd e = estimation_error(run, n, p);
  const double settle = settling_time(t, e.rowwise().norm(), 0.02 * (x0 - xhat0).norm());
  r.vector("eq9_5_error_norm", {"‖e(t)‖ at t = 1, 2, 5, 10 s", "t = 1, 2, 5, 10 s での ‖e(t)‖"}, norms_at(t, e));
  r.value("eq9_5_settling_time", {"2 % settling of ‖e‖", "‖e‖ の 2 % 整定時間"}, settle, "s");
  r.value("eq9_5_error_law_gap",
          {"max |e(t) - e^{(A - Lc)t}e(0)| / ‖e(0)‖ (9-5)", "max |e(t) - e^{(A - Lc)t}e(0)| / ‖e(0)‖ (9-5)"},
          error_law_gap(t, e, plant.A - L * plant.C, x0 - xhat0));
  program::Axes norm_ax{r.tr({"‖x - x̂‖ (log scale)", "‖x - x̂‖ (対数)"}), "t [s]", "‖e‖", false, true, false, {}, {}, {}, {}};
  norm_ax.plot(r.tr({"L = 0 (9-2)", "L = 0 (9-2)"}), t, e_open.rowwise().norm());
  norm_ax.plot(r.tr({"observer poles -4 (9-4)", "オブザーバの極 -4 (9-4)"}), t, e.rowwise().norm());
  program::Axes ax = time_axes(r.tr({"e = x - x̂, observer poles -4", "e = x - x̂、オブザーバの極 -4"}), "e");
  add_columns(ax, t, e, "e");
  r.figure(program::Figure{"fig9-1_estimation_error",
                       r.tr({"9-1 estimation error x - x̂ of (8-6), x(0) = (1, 1), x̂(0) = 0",
                              "9-1 (8-6) の推定誤差 x - x̂、x(0) = (1, 1)、x̂(0) = 0"}),
                       {norm_ax, ax}});
  r.conclusion({"with L the error obeys e' = (A - Lc)e (the lecture's A + Lc) and is below 2 % after " + fmt(settle, 3) +
                    " s; without correction it grows like e^{(1 + √2)t}",
                "L を用いると誤差は e' = (A - Lc)e (講義の A + Lc) に従い、" + fmt(settle, 3) +
                    " s 後には 2 % 以下になる。修正なしでは誤差が e^{(1 + √2)t} のように増大する"});
  chapter::exercise_items(r, {"1", "2"});
}

// 9-2, (9-6)-(9-13): the minimal-order observer for the same plant, its pole -4.
void minimal_order(Report& r) {
  r.section("9-2", {"Minimal-order observer (9-6)-(9-13)", "最小次元オブザーバ"});
  const ctl::StateSpace plant = example_8_6();
  const Eigen::Index n = plant.states(), p = plant.outputs();
  r.text({"y = x₁ is measured, so only n - p = 1 quantity z = Vx is estimated: ẑ' = Tẑ + VLy + VBu (9-10), "
          "x̂ = [C; V]⁻¹[y; ẑ] (9-9), with V(A - LC) = TV (9-8). T = -4, the pole of 9-1:",
          "y = x₁ は測定できるので、推定するのは n - p = 1 個の z = Vx だけ: ẑ' = Tẑ + VLy + VBu (9-10)、"
          "x̂ = [C; V]⁻¹[y; ẑ] (9-9)、V(A - LC) = TV (9-8)。T = -4 (9-1 の極):"});
  const ctl::MinimalObserver mo = ctl::minimal_observer(plant.A, plant.B, plant.C, VectorXcd::Constant(n - p, kObserverPole));
  r.matrix("eq9_8_T", "T", mo.T);
  r.matrix("eq9_6_V", "V", mo.V);
  r.matrix("eq9_8_L", "L", mo.L);
  r.matrix("eq9_10_VL", "VL (9-10)", mo.VL);
  r.matrix("eq9_10_VB", "VB (9-10)", mo.VB);
  if (!r.options().brief) {
    r.matrix("", {"[C; V]⁻¹ = (Ψ Θ): x̂ = Ψy + Θẑ (9-9)", "[C; V]⁻¹ = (Ψ Θ): x̂ = Ψy + Θẑ (9-9)"},
             [&] { MatrixXd M(n, n); M << mo.Psi, mo.Theta; return MatrixXd(chop(M)); }());
  }
  if (r.options().json) {
    r.json("eq9_9_Psi", mo.Psi);
    r.json("eq9_9_Theta", mo.Theta);
  }
  MatrixXd CV(n, n);
  CV << plant.C, mo.V;
  r.integer("eq9_6_rank", {"rank [C; V] (9-6)", "rank [C; V] (9-6)"}, ctl::rank(CV));
  r.value("eq9_6_cond", {"cond [C; V]", "[C; V] の条件数"}, mo.cond_CV);
  const double res = (mo.V * (plant.A - mo.L * plant.C) - mo.T * mo.V).cwiseAbs().maxCoeff();
  r.value("eq9_8_residual", {"max |V(A - LC) - TV| (9-8)", "max |V(A - LC) - TV| (9-8)"}, res);
  r.polynomial("eq9_13_charpoly_T", {"|sI - T|", "|sI - T|"}, ctl::charpoly(mo.T));

  const VectorXd x0 = initial_state();
  const VectorXd t = ctl::time_grid(10.0, 0.005);
  VectorXd z0 = VectorXd::Zero(n + (n - p));
  z0.head(n) = x0;
  const ctl::Response run = ctl::initial(driven_by(with_observer(plant, mo.system()), regulator_gain(plant)), z0, t);
  const MatrixXd e = estimation_error(run, n, p);
  // (9-13): e_z = z - ẑ = Vx - ẑ obeys e_z' = T e_z.
  const MatrixXd ez = run.x.leftCols(n) * mo.V.transpose() - run.x.rightCols(n - p);
  const double gap = error_law_gap(t, ez, mo.T, mo.V * x0);
  const VectorXd at_t = norms_at(t, e);
  const double settle = settling_time(t, e.rowwise().norm(), 0.02 * e.row(0).norm());
  r.text({"From x(0) = (1, 1), ẑ(0) = 0, u = -Kx as in 9-1:", "x(0) = (1, 1)、ẑ(0) = 0 から、u = -Kx は 9-1 と同じ:"}, true);
  r.value("eq9_9_initial_error",
          {"‖x(0) - x̂(0)‖ (the measured y = x₁ is exact at once)", "‖x(0) - x̂(0)‖ (測定される y = x₁ は最初から正確)"},
          e.row(0).norm());
  r.vector("eq9_13_error_norm", {"‖x - x̂‖ at t = 1, 2, 5, 10 s", "t = 1, 2, 5, 10 s での ‖x - x̂‖"}, at_t);
  r.value("eq9_13_error_law_gap",
          {"max |e_z(t) - e^{Tt}e_z(0)| / ‖e_z(0)‖ (9-13)", "max |e_z(t) - e^{Tt}e_z(0)| / ‖e_z(0)‖ (9-13)"}, gap);
  r.value("eq9_13_settling_time", {"2 % settling of ‖x - x̂‖", "‖x - x̂‖ の 2 % 整定時間"}, settle, "s");
  program::Axes ax = time_axes(r.tr({"x - x̂ (minimal-order observer, pole -4)", "x - x̂ (最小次元オブザーバ、極 -4)"}), "e");
  add_columns(ax, t, e, "e");
  program::Axes zx = time_axes(r.tr({"x₂ and its estimate", "x₂ とその推定値"}), "x₂");
  zx.plot("x₂", t, run.x.col(1));
  zx.plot("x̂₂", t, run.y.col(p + 1), "dashed");
  r.figure(program::Figure{"fig9-2_minimal_observer",
                       r.tr({"9-2 minimal-order observer, x(0) = (1, 1), ẑ(0) = 0", "9-2 最小次元オブザーバ"}), {ax, zx}});
  r.conclusion({"a first-order observer suffices: V(A - LC) = TV holds to rounding, e_z' = Te_z (9-13) and x̂ → x",
                "1 次のオブザーバで十分: V(A - LC) = TV が丸め誤差の範囲で成り立ち、e_z' = Te_z (9-13)、x̂ → x"});
}

// 9-3, (9-14)-(9-16): the regulator (8-11) with the observer of 9-1, and the separation of the poles.
void observer_regulator(Report& r) {
  r.section("9-3", {"Regulator with an observer (9-14)-(9-16)", "オブザーバを用いたレギュレータ"});
  const ctl::StateSpace plant = example_8_6();
  const Eigen::Index n = plant.states();
  const MatrixXd K1 = regulator_gain(plant), K4 = ctl::acker(plant.A, plant.B, VectorXcd::Constant(n, kObserverPole));
  const MatrixXd L1 = ctl::observer_gain(plant.A, plant.C, VectorXcd::Constant(n, -1.0));
  const MatrixXd L4 = ctl::observer_gain(plant.A, plant.C, VectorXcd::Constant(n, kObserverPole));
  r.text({"u = Kx̂ (9-14) with the gain (8-11) (poles -1) and the observer of 9-1 (poles -4). The lecture's matrix (9-15) "
          "[A, BK; -LC, A + BK + LC] with its K = -K_MATLAB, L = -L_MATLAB is the model of observer_regulator:",
          "u = Kx̂ (9-14)、(8-11) のゲイン (極 -1) と 9-1 のオブザーバ (極 -4)。講義の (9-15) の行列 [A, BK; -LC, A + BK + LC] "
          "(K = -K_MATLAB、L = -L_MATLAB) は observer_regulator のモデルと一致する:"});
  const ctl::StateSpace cl = ctl::observer_regulator(plant, K1, L4);
  const MatrixXd Kl = -K1, Ll = -L4;
  MatrixXd lecture(2 * n, 2 * n);
  lecture << plant.A, plant.B * Kl, -Ll * plant.C, plant.A + plant.B * Kl + Ll * plant.C;
  r.matrix("eq9_15_A", {"(9-15)", "(9-15)"}, cl.A);
  r.json("eq9_15_K", K1);
  r.json("eq9_15_L", L4);
  r.value("eq9_15_difference",
          {"max |(9-15) in the lecture's signs - observer_regulator|", "max |講義の符号の (9-15) - observer_regulator|"},
          (lecture - cl.A).cwiseAbs().maxCoeff());
  const VectorXd whole = ctl::charpoly(cl.A);
  const VectorXd sep = ctl::conv(ctl::charpoly(plant.A - plant.B * K1), ctl::charpoly(plant.A - L4 * plant.C));
  r.polynomial("eq9_16_charpoly", {"|sI - (9-15)|", "|sI - (9-15)|"}, whole);
  r.polynomial("eq9_16_charpoly_product",
               {"|sI - (A - bK)| · |sI - (A - Lc)| (9-16)", "|sI - (A - bK)| · |sI - (A - Lc)| (9-16)"}, sep);
  VectorXd rel(whole.size());
  for (Eigen::Index k = 0; k < whole.size(); ++k) rel(k) = std::abs(whole(k) - sep(k)) / std::max(1.0, std::abs(sep(k)));
  r.value("eq9_16_difference", {"max relative coefficient difference", "係数の最大相対差"}, rel.maxCoeff());
  r.string("", {"poles of (9-15)", "(9-15) の極"}, clustered(ctl::pole(cl)));

  // The loop from x(0) = (1, 1), x̂(0) = 0 against the state feedback u = -Kx of (8-11).
  const VectorXd x0 = initial_state(), t = ctl::time_grid(10.0, 0.005);
  VectorXd z0 = VectorXd::Zero(2 * n);
  z0.head(n) = x0;
  const ctl::Response sf = ctl::initial(ctl::ss(plant.A - plant.B * K1, plant.B, plant.C, zero11()), x0, t);
  const ctl::Response ob = ctl::initial(cl, z0, t);
  r.value("eq9_15_peak_y_state_feedback", {"max |y| with u = -Kx (8-11)", "u = -Kx (8-11) での max |y|"}, sf.y.cwiseAbs().maxCoeff());
  r.value("eq9_15_peak_y_observer", {"max |y| with u = -Kx̂, x̂(0) = 0", "u = -Kx̂、x̂(0) = 0 での max |y|"}, ob.y.cwiseAbs().maxCoeff());
  program::Axes ya = time_axes(r.tr({"output y = x₁", "出力 y = x₁"}), "y");
  ya.plot(r.tr({"state feedback u = -Kx", "状態フィードバック u = -Kx"}), t, sf.y.col(0));
  ya.plot(r.tr({"observer, u = -Kx̂", "オブザーバ、u = -Kx̂"}), t, ob.y.col(0), "dashed");
  r.figure(program::Figure{"fig9-3_observer_regulator",
                       r.tr({"9-3 (8-6) with u = -(2 4)x̂, observer poles -4, x(0) = (1, 1), x̂(0) = 0",
                              "9-3 (8-6) に u = -(2 4)x̂、オブザーバの極 -4、x(0) = (1, 1)、x̂(0) = 0"}),
                       {ya}});
  // With x̂(0) = 0 the loop is the output feedback u = -C(s)y, C(s) = K(sI - A + bK + Lc)⁻¹L.
  r.text({"With x̂(0) = 0 the observer and gain act as the output feedback u = -C(s)y, C(s) = K(sI - A + bK + Lc)⁻¹L "
          "(9-14), (9-4). For one input and one output, C(s) = m(s)/d(s) solves |sI - A|·d + c adj(sI - A)b·m = "
          "|sI - (A - bK)|·|sI - (A - Lc)|, which only sees the product: swapping the regulator and observer poles gives "
          "the same controller:",
          "x̂(0) = 0 ならオブザーバとゲインは出力フィードバック u = -C(s)y、C(s) = K(sI - A + bK + Lc)⁻¹L と同じ (9-14), (9-4)。"
          "1 入力 1 出力では C(s) = m(s)/d(s) は |sI - A|·d + c adj(sI - A)b·m = |sI - (A - bK)|·|sI - (A - Lc)| の解で、"
          "積しか見ない: レギュレータとオブザーバの極を入れ替えても同じコントローラになる:"});
  const auto controller = [&](const MatrixXd& K, const MatrixXd& L) {
    return ctl::ss2tf(ctl::ss(plant.A - plant.B * K - L * plant.C, L, K, zero11()));
  };
  r.transfer_function("eq9_14_controller_K1_L4", {"C(s), K poles -1, L poles -4", "C(s)、K の極 -1、L の極 -4"},
                      controller(K1, L4));
  r.transfer_function("eq9_14_controller_K4_L1", {"C(s), K poles -4, L poles -1", "C(s)、K の極 -4、L の極 -1"},
                      controller(K4, L1));
  r.conclusion({"the 4 poles are those of A - bK and of A - Lc (9-16): K and L are designed separately; the estimate's "
                "wrong start x̂(0) = 0 shows in the response until the observer has converged",
                "4 個の極は A - bK と A - Lc の極 (9-16): K と L は独立に設計できる。推定値の誤った初期値 x̂(0) = 0 の影響は、"
                "オブザーバが収束するまで応答に現れる"});
  chapter::exercise_items(r, {"3"});
}

// 9-4, (9-17)-(9-20): the steady-state Kalman filter, and a seeded run of its sampled version.
void kalman(Report& r) {
  r.section("9-4", {"Kalman filter (9-17)-(9-20)", "カルマンフィルタ"});
  r.text({"ẋ = Ax + Bu + v, y = Cx + w (9-17), white noises with covariances Q, R. L = PC'R⁻¹ (9-19), "
          "PA' + AP - PC'R⁻¹CP + Q = 0 (9-20) minimize E[e'e] (9-18). Example: the double integrator "
          "(position x₁ of a mass pushed by noise, measured position) with Q = qI, R = r. With P = [p₁ p₂; p₂ p₃] "
          "(9-20) gives p₂ = √(qr), p₁ = √(r(q + 2p₂)), p₃ = p₁p₂/r:",
          "ẋ = Ax + Bu + v, y = Cx + w (9-17)、白色雑音の共分散 Q, R。L = PC'R⁻¹ (9-19)、"
          "PA' + AP - PC'R⁻¹CP + Q = 0 (9-20) が E[e'e] (9-18) を最小にする。例: 二重積分器 (雑音で押される質点の位置 x₁ を測定)、"
          "Q = qI、R = r。P = [p₁ p₂; p₂ p₃] とすると (9-20) から p₂ = √(qr)、p₁ = √(r(q + 2p₂))、p₃ = p₁p₂/r:"});
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, 0, 0;
  B << 0, 1;
  C << 1, 0;
  const double q = 1.0, rr = 1.0;
  const MatrixXd G = MatrixXd::Identity(2, 2), Q = q * MatrixXd::Identity(2, 2), R = MatrixXd::Constant(1, 1, rr);
  r.json("eq9_17_q_r", vec({q, rr}));
  r.text({"q = 1, r = 1:", "q = 1, r = 1:"});
  const ctl::LqeResult kf = ctl::lqe(A, G, C, Q, R);
  r.matrix("eq9_20_P", {"P (9-20)", "P (9-20)"}, kf.P);
  const double p2 = std::sqrt(q * rr), p1 = std::sqrt(rr * (q + 2.0 * p2));
  MatrixXd P_formula(2, 2);
  P_formula << p1, p2, p2, p1 * p2 / rr;
  r.value("eq9_20_closed_form_difference", {"max |P - closed form|", "max |P - 解析解|"},
          (kf.P - P_formula).cwiseAbs().maxCoeff());
  r.matrix("eq9_19_L", {"L = lqe(A, G, C, Q, R) (9-19)", "L = lqe(A, G, C, Q, R) (9-19)"}, kf.L);
  r.value("eq9_19_L_difference", {"max |L - PC'R⁻¹|", "max |L - PC'R⁻¹|"},
          (kf.L - kf.P * C.transpose() / rr).cwiseAbs().maxCoeff());
  r.value("eq9_20_residual", {"relative residual of (9-20)", "(9-20) の相対残差"},
          ctl::care_residual(A.transpose(), C.transpose(), G * Q * G.transpose(), R, kf.P));
  r.complex_vector("eq9_19_poles", {"eig(A - LC) (the lecture's A + LC)", "eig(A - LC) (講義の A + LC)"}, chop(kf.poles));
  // The sampled run: x[k+1] = Φx[k] + v[k], y[k] = Cx[k] + w[k] with Cov v = qTs·I, Cov w = r/Ts (the
  // sampled equivalents of the white noises, to first order in Ts).
  const double Ts = 0.1;
  const ctl::StateSpace plant_d = ctl::c2d(ctl::ss(A, B, C, zero11()), Ts);
  const MatrixXd Qd = Q * Ts, Rd = R / Ts;
  ctl::KalmanSimulationOptions opt;
  opt.steps = 20000;
  opt.burn_in = 200;
  opt.seed = 2024;
  opt.x0 = vec({1, 0});
  opt.xhat0 = vec({0, 0});
  const ctl::KalmanSimulation sim = ctl::simulate_kalman(plant_d, MatrixXd::Identity(2, 2), Qd, Rd, opt);
  r.text({"A sampled run (Ts = 0.1 s, Cov v = qTs·I, Cov w = r/Ts, seed 2024, 20000 steps, first 200 skipped), "
          "x(0) = (1, 0), x̂(0) = 0; the discrete filter of dlqe x̂[k|k] = x̂[k|k-1] + M(y[k] - Cx̂[k|k-1]):",
          "サンプル系での実験 (Ts = 0.1 s、Cov v = qTs·I、Cov w = r/Ts、シード 2024、20000 ステップ、最初の 200 は除外)、"
          "x(0) = (1, 0)、x̂(0) = 0。dlqe の離散フィルタ x̂[k|k] = x̂[k|k-1] + M(y[k] - Cx̂[k|k-1]):"},
         true);
  r.json("kalman_Ts", Ts);
  r.json("kalman_steps", opt.steps);
  r.json("kalman_burn_in", opt.burn_in);
  if (r.options().json) {
    r.json("kalman_Phi", plant_d.A);
    r.json("kalman_Qd", Qd);
    r.json("kalman_Rd", Rd);
  }
  r.matrix("kalman_M", {"M (innovation gain)", "M (イノベーションのゲイン)"}, sim.design.M);
  std::vector<std::vector<std::string>> rows;
  const std::vector<std::pair<std::string, std::pair<int, int>>> entries{{"(1,1)", {0, 0}}, {"(1,2)", {0, 1}}, {"(2,2)", {1, 1}}};
  double worst = 0.0;
  for (const auto& en : entries) {
    const int i = en.second.first, k = en.second.second;
    const double P_ = sim.design.P(i, k), Pe = sim.error_covariance(i, k), Z = sim.design.Z(i, k), Ze = sim.filtered_error_covariance(i, k);
    const double scale_p = std::sqrt(sim.design.P(i, i) * sim.design.P(k, k)), scale_z = std::sqrt(sim.design.Z(i, i) * sim.design.Z(k, k));
    worst = std::max({worst, std::abs(Pe - P_) / scale_p, std::abs(Ze - Z) / scale_z});
    rows.push_back({en.first, fmt(P_, 5), fmt(Pe, 5), fmt(Z, 5), fmt(Ze, 5)});
  }
  const double S = (C * sim.design.P * C.transpose() + Rd)(0, 0), Se = sim.measurement_error_covariance(0, 0);
  worst = std::max(worst, std::abs(Se - S) / S);
  rows.push_back({"CPC' + R", fmt(S, 5), fmt(Se, 5), "", ""});
  r.table({r.tr({"entry", "成分"}), r.tr({"P (dlqe)", "P (dlqe)"}), r.tr({"measured E[ee'] a priori", "実測 (事前推定)"}),
           r.tr({"Z = (I - MC)P", "Z = (I - MC)P"}), r.tr({"measured a posteriori", "実測 (事後推定)"})},
          rows);
  if (r.options().json) {
    r.json("kalman_P", sim.design.P);
    r.json("kalman_Z", sim.design.Z);
    r.json("kalman_measured_P", sim.error_covariance);
    r.json("kalman_measured_Z", sim.filtered_error_covariance);
    r.json("kalman_innovation_variance", S);
    r.json("kalman_measured_innovation_variance", Se);
  }
  r.value("kalman_max_relative_deviation", {"largest relative deviation measured vs predicted", "実測と理論値の最大相対差"},
          worst);
  const double mse_filter = (sim.x - sim.xfilt).row(0).tail(opt.steps - opt.burn_in).squaredNorm() / (opt.steps - opt.burn_in);
  const double mse_raw = (sim.y.row(0) - sim.x.row(0)).tail(opt.steps - opt.burn_in).squaredNorm() / (opt.steps - opt.burn_in);
  r.value("kalman_position_mse_filter", {"mean (x₁ - x̂₁[k|k])²", "(x₁ - x̂₁[k|k])² の平均"}, mse_filter);
  r.value("kalman_position_mse_measurement", {"mean (x₁ - y)² (the raw measurement)", "(x₁ - y)² の平均 (測定値そのもの)"},
          mse_raw);

  const Eigen::Index shown = 300;
  VectorXd tk(shown);
  for (Eigen::Index k = 0; k < shown; ++k) tk(k) = static_cast<double>(k) * Ts;
  program::Axes ax1{r.tr({"position x₁", "位置 x₁"}), "t [s]", "x₁", false, false, false, {}, {}, {}, {}};
  ax1.add(r.tr({"measurement y", "測定値 y"}), tk, sim.y.row(0).head(shown).transpose(), "markers");
  ax1.add(r.tr({"true x₁", "真値 x₁"}), tk, sim.x.row(0).head(shown).transpose());
  ax1.add(r.tr({"estimate x̂₁[k|k]", "推定値 x̂₁[k|k]"}), tk, sim.xfilt.row(0).head(shown).transpose(), "dashed");
  program::Axes ax_e{r.tr({"position errors", "位置の誤差"}), "t [s]", r.tr({"error", "誤差"}), false, false, false, {}, {}, {}, {}};
  ax_e.add(r.tr({"y - x₁ (measurement)", "y - x₁ (測定値)"}), tk, (sim.y.row(0) - sim.x.row(0)).head(shown).transpose(), "markers");
  ax_e.add(r.tr({"x̂₁[k|k] - x₁ (filter)", "x̂₁[k|k] - x₁ (フィルタ)"}), tk, (sim.xfilt.row(0) - sim.x.row(0)).head(shown).transpose());
  const double two_sigma = 2.0 * std::sqrt(sim.design.Z(0, 0));
  ax_e.hlines.push_back({two_sigma, "±2√Z₁₁"});
  ax_e.hlines.push_back({-two_sigma, ""});
  program::Axes ax2{r.tr({"velocity x₂ (not measured)", "速度 x₂ (測定されない)"}), "t [s]", "x₂", false, false, false, {}, {}, {}, {}};
  ax2.add(r.tr({"true x₂", "真値 x₂"}), tk, sim.x.row(1).head(shown).transpose());
  ax2.add(r.tr({"estimate x̂₂[k|k]", "推定値 x̂₂[k|k]"}), tk, sim.xfilt.row(1).head(shown).transpose(), "dashed");
  r.figure(program::Figure{"fig9-4_kalman", r.tr({"9-4 Kalman filter on the sampled double integrator (seed 2024)",
                                               "9-4 カルマンフィルタ (サンプル系の二重積分器、シード 2024)"}),
                       {ax1, ax_e, ax2}});
  r.conclusion({"the measured error covariances match P and Z of the Riccati equation (to sampling error of a few %), "
                "and the filtered position is far closer to the truth than the raw measurement",
                "実測した誤差共分散は Riccati 方程式の P, Z と (数 % の統計誤差で) 一致し、推定した位置は測定値よりはるかに真値に近い"});
  chapter::exercise_items(r, {"4"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch09_observer",
      {"Observers and the Kalman filter", "オブザーバ"},
      "9-1 .. 9-4, (9-1)-(9-20), 演習9-1, 9-2 (with solutions/)",
      {{"eq9_1_observable", "(c, A) of the example (8-6) with c = (1 0) observable"},
       {"eq9_2_error_norm", "||x - xhat|| at t = 1, 2, 5, 10 without correction (L = 0), x(0) = (1, 1), xhat(0) = 0"},
       {"eq9_4_L, eq9_4_L_lecture, eq9_4_L_acker", "observer poles -4: L for eig(A - LC), the lecture's -L, acker's L"},
       {"eq9_5_charpoly", "|sI - (A - Lc)|"},
       {"eq9_5_error_norm, eq9_5_settling_time, eq9_5_error_law_gap",
        "||e|| at t = 1, 2, 5, 10, 2 % settling (run of 10 s), max |e(t) - e^{(A-Lc)t}e(0)|/||e(0)||"},
       {"eq9_8_T, eq9_6_V, eq9_8_L, eq9_10_VL, eq9_10_VB, eq9_9_Psi, eq9_9_Theta", "minimal-order observer (pole -4): T, V, L, VL, VB, [C; V]^-1 = (Psi Theta)"},
       {"eq9_6_rank, eq9_6_cond, eq9_8_residual, eq9_13_charpoly_T", "rank and cond of [C; V], max |V(A - LC) - TV|, |sI - T|"},
       {"eq9_9_initial_error, eq9_13_error_norm, eq9_13_error_law_gap, eq9_13_settling_time", "its run from x(0) = (1, 1), zhat(0) = 0"},
       {"eq9_15_A, eq9_15_K, eq9_15_L, eq9_15_difference", "(9-15) for K of (8-11) (poles -1), L (poles -4); max difference from the lecture's form"},
       {"eq9_16_charpoly, eq9_16_charpoly_product, eq9_16_difference", "|sI - (9-15)|, |sI - (A - bK)||sI - (A - Lc)|, max relative difference"},
       {"eq9_15_peak_y_state_feedback, eq9_15_peak_y_observer", "max |y| over 10 s from x(0) = (1, 1): u = -Kx, and u = -Kxhat with xhat(0) = 0"},
       {"eq9_14_controller_K1_L4, eq9_14_controller_K4_L1", "the output feedback C(s) = K(sI - A + bK + Lc)^-1 L, poles of K and L swapped"},
       {"eq9_17_q_r, eq9_20_P, eq9_20_closed_form_difference, eq9_19_L, eq9_19_L_difference, eq9_20_residual, eq9_19_poles",
        "Kalman filter of the double integrator (G = I, Q = qI, R = r)"},
       {"kalman_Ts, kalman_steps, kalman_burn_in, kalman_Phi, kalman_Qd, kalman_Rd, kalman_M", "sampled run: settings and the dlqe gain"},
       {"kalman_P, kalman_Z, kalman_measured_P, kalman_measured_Z", "predicted and measured error covariances (a priori, a posteriori)"},
       {"kalman_innovation_variance, kalman_measured_innovation_variance, kalman_max_relative_deviation", "CPC' + R and its measurement"},
       {"kalman_position_mse_filter, kalman_position_mse_measurement", "mean squared position error: filtered vs raw measurement"},
       {"exercise", "演習9 walked through: {program, items {K: the items of ex09_solution}} with solutions/, "
                    "otherwise {program: ex09, reference: absent}"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("9", {"Observers", "オブザーバ"});
    full_order(r);
    minimal_order(r);
    observer_regulator(r);
    kalman(r);
  });
}
