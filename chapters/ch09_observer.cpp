// Chapter 9 オブザーバ (observer): the full-order observer (9-1)-(9-5), the minimal-order observer
// (9-6)-(9-13), the observer-based regulator and the separation of its poles (9-14)-(9-16), the
// steady-state Kalman filter (9-17)-(9-20) with a seeded sampled-plant run, and 演習9.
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

// The 4-state plant of 演習8-2 (演習9 uses it).
ctl::StateSpace plant4() {
  MatrixXd A(4, 4), b(4, 1), c(1, 4);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  b << 0, 0, 1, 0;
  c << 1, 0, 0, 0;
  return ctl::ss(A, b, c, zero11());
}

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

// The state feedback of 演習8-2 (all poles at -1), the known input of the observer runs.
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

// 9-1, (9-1)-(9-5), 演習9-1: the full-order observer on the plant of 演習8-2.
void full_order(Report& r) {
  r.section("9-1", {"Full-order observer (9-1)-(9-5), 演習9-1", "同次元オブザーバ"});
  const ctl::StateSpace plant = plant4();
  const Eigen::Index n = plant.states(), p = plant.outputs();
  r.text({"The plant of 演習8-2 (x' = Ax + bu, y = cx, c = (1 0 0 0)); only y = x₁ is measured:",
          "演習8-2 のシステム (ẋ = Ax + bu, y = cx, c = (1 0 0 0))。測定できるのは y = x₁ だけ:"});
  r.matrix("", "A", plant.A);
  r.flag("eq9_1_observable", {"(c, A) observable (演習7)", "(c, A) 可観測 (演習7)"}, ctl::is_observable(plant.A, plant.C),
         {"yes", "可観測"}, {"no", "不可観測"});
  const VectorXd x0 = vec({1, 0, 1, 0}), xhat0 = VectorXd::Zero(n);
  const VectorXd t = ctl::time_grid(20.0, 0.005);
  VectorXd z0(2 * n);
  z0 << x0, xhat0;

  // (9-2), (9-3): the model run open loop, x̂' = Ax̂ + Bu; the error obeys e' = Ae.
  const MatrixXd K = regulator_gain(plant);
  r.text({"The plant is driven by the known input u = -Kx of 演習8-2 (poles -1), which keeps x bounded; the observer "
          "gets the same u (the error e = x - x̂ does not depend on u).",
          "制御対象には既知の入力として演習8-2 の u = -Kx (極 -1) を加え、x を有界に保つ。オブザーバにも同じ u を入れる "
          "(誤差 e = x - x̂ は u によらない)。"});
  const ctl::Response open =
      ctl::initial(driven_by(with_observer(plant, ctl::full_order_observer(plant, MatrixXd::Zero(n, p))), K), z0, t);
  const MatrixXd e_open = estimation_error(open, n, p);
  const VectorXd open_at = norms_at(t, e_open);
  r.text({"(9-2) without correction (L = 0), x(0) = (1, 0, 1, 0), x̂(0) = 0: e' = Ae and A has the unstable pole 1:",
          "(9-2) 修正なし (L = 0)、x(0) = (1, 0, 1, 0)、x̂(0) = 0: e' = Ae、A は不安定な極 1 をもつ:"});
  r.vector("eq9_2_error_norm", {"‖e(t)‖ at t = 1, 2, 5, 10 s", "t = 1, 2, 5, 10 s での ‖e(t)‖"},
           open_at.unaryExpr([](double x) { return sig(x, 4); }));

  program::Axes norm_ax{r.tr({"‖x - x̂‖ (log scale)", "‖x - x̂‖ (対数)"}), "t [s]", "‖e‖", false, true, false, {}, {}, {}, {}};
  norm_ax.plot(r.tr({"L = 0 (9-2)", "L = 0 (9-2)"}), t, e_open.rowwise().norm());
  std::vector<program::Axes> comp;
  std::vector<std::vector<std::string>> rows;
  std::vector<double> settles;
  for (double pole : {-1.0, -3.0}) {
    const std::string d = pole == -1.0 ? "m1" : "m3", at = fmt(pole), mark = pole == -1.0 ? "①" : "②";
    const VectorXcd want = VectorXcd::Constant(n, pole);
    r.text({mark + " all observer poles at " + at + ":", mark + " オブザーバの極を全て " + at + " にする:"}, true);
    const MatrixXd L = ctl::observer_gain(plant.A, plant.C, want);
    const MatrixXd La = ctl::observer_gain_acker(plant.A, plant.C, want);
    r.matrix("eq9_4_" + d + "_L",
             {"L = place(A', c', p)' (x̂' = Ax̂ + Bu + L(y - cx̂))", "L = place(A', c', p)' (x̂' = Ax̂ + Bu + L(y - cx̂))"},
             tidy(L));
    r.matrix("eq9_4_" + d + "_L_lecture",
             {"lecture's sign (9-4): x̂' = Ax̂ + Bu - L(y - cx̂) with L", "講義の符号 (9-4): x̂' = Ax̂ + Bu - L(y - cx̂) の L"},
             tidy(MatrixXd(-L)));
    r.matrix("eq9_4_" + d + "_L_acker", {"acker(A', c', p)'", "acker(A', c', p)'"}, tidy(La));
    r.value("", {"max |L_place - L_acker|", "max |L_place - L_acker|"}, sig((L - La).cwiseAbs().maxCoeff()));
    r.polynomial("eq9_5_" + d + "_charpoly", {"(9-5) |sI - (A - Lc)|", "(9-5) |sI - (A - Lc)| (講義: |sI - (A + Lc)|)"},
                 tidy(ctl::charpoly(plant.A - L * plant.C)));
    const ctl::Response run = ctl::initial(driven_by(with_observer(plant, ctl::full_order_observer(plant, L)), K), z0, t);
    const MatrixXd e = estimation_error(run, n, p);
    const double gap = error_law_gap(t, e, plant.A - L * plant.C, x0 - xhat0);
    const double settle = settling_time(t, e.rowwise().norm(), 0.02 * (x0 - xhat0).norm());
    const VectorXd at_t = norms_at(t, e);
    r.value("eq9_5_" + d + "_error_law_gap",
            {"max |e(t) - e^{(A - Lc)t}e(0)| / ‖e(0)‖ (9-5)", "max |e(t) - e^{(A - Lc)t}e(0)| / ‖e(0)‖ (9-5)"},
            sig(gap));
    r.json("eq9_5_" + d + "_error_norm", at_t);
    r.json("eq9_5_" + d + "_settling_time", settle);
    rows.push_back({at + " (×4)", fmt(at_t(0)), fmt(at_t(1)), fmt(at_t(2)), fmt(at_t(3)), fmt(settle) + " s"});
    settles.push_back(settle);
    norm_ax.plot(r.tr({"poles " + at, "極 " + at}), t, e.rowwise().norm());
    program::Axes ax = time_axes(r.tr({"e = x - x̂, observer poles " + at, "e = x - x̂、オブザーバの極 " + at}), "e");
    add_columns(ax, t, e, "e");
    comp.push_back(ax);
  }
  rows.insert(rows.begin(), {"L = 0", fmt(open_at(0)), fmt(open_at(1)), fmt(open_at(2)), fmt(open_at(3)), "-"});
  r.text({"演習9-1: the estimation error from x(0) = (1, 0, 1, 0), x̂(0) = 0:",
          "演習9-1: x(0) = (1, 0, 1, 0)、x̂(0) = 0 からの推定誤差:"},
         true);
  r.table({r.tr({"observer poles", "オブザーバの極"}), "‖e(1)‖", "‖e(2)‖", "‖e(5)‖", "‖e(10)‖", r.tr({"2 % settling", "2 % 整定時間"})},
          rows);
  r.figure(program::Figure{"ex9-1_estimation_error",
                       r.tr({"Exercise 9-1: estimation error x - x̂, x(0) = (1, 0, 1, 0), x̂(0) = 0",
                              "演習9-1 推定誤差 x - x̂、x(0) = (1, 0, 1, 0)、x̂(0) = 0"}),
                       {norm_ax, comp[0], comp[1]}});
  r.conclusion({"with L the error obeys e' = (A - Lc)e (the lecture's A + Lc) and dies out: below 2 % after " +
                    fmt(settles[1], 3) + " s with poles -3, " + fmt(settles[0], 3) + " s with -1; without correction it grows like e^t",
                "L を用いると誤差は e' = (A - Lc)e (講義の A + Lc) に従い 0 に収束する: 2 % 以下になるのは極 -3 で " +
                    fmt(settles[1], 3) + " s、極 -1 で " + fmt(settles[0], 3) + " s。修正なしでは誤差が e^t のように増大する"});
}

// 9-2, (9-6)-(9-13): the minimal-order observer for the same plant, poles -3.
void minimal_order(Report& r) {
  r.section("9-2", {"Minimal-order observer (9-6)-(9-13)", "最小次元オブザーバ"});
  const ctl::StateSpace plant = plant4();
  const Eigen::Index n = plant.states(), p = plant.outputs();
  r.text({"y = x₁ is measured, so only n - p = 3 quantities z = Vx are estimated: ẑ' = Tẑ + VLy + VBu (9-10), "
          "x̂ = [C; V]⁻¹[y; ẑ] (9-9), with V(A - LC) = TV (9-8). T is chosen with all poles at -3:",
          "y = x₁ は測定できるので、推定するのは n - p = 3 個の z = Vx だけ: ẑ' = Tẑ + VLy + VBu (9-10)、"
          "x̂ = [C; V]⁻¹[y; ẑ] (9-9)、V(A - LC) = TV (9-8)。T の極は全て -3:"});
  const ctl::MinimalObserver mo = ctl::minimal_observer(plant.A, plant.B, plant.C, VectorXcd::Constant(n - p, -3.0));
  r.matrix("eq9_8_T", "T", chop(mo.T));
  r.matrix("eq9_6_V", "V", chop(mo.V));
  r.matrix("eq9_8_L", "L", chop(mo.L));
  r.matrix("eq9_10_VL", "VL (9-10)", chop(mo.VL));
  r.matrix("eq9_10_VB", "VB (9-10)", chop(mo.VB));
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
  r.value("eq9_6_cond", {"cond [C; V]", "[C; V] の条件数"}, sig(mo.cond_CV, 3));
  const double res = (mo.V * (plant.A - mo.L * plant.C) - mo.T * mo.V).cwiseAbs().maxCoeff();
  r.value("eq9_8_residual", {"max |V(A - LC) - TV| (9-8)", "max |V(A - LC) - TV| (9-8)"}, sig(res));
  r.polynomial("eq9_13_charpoly_T", {"|sI - T|", "|sI - T|"}, tidy(ctl::charpoly(mo.T)));

  const VectorXd x0 = vec({1, 0, 1, 0});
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
  r.text({"From x(0) = (1, 0, 1, 0), ẑ(0) = 0, u = -Kx as in 9-1:", "x(0) = (1, 0, 1, 0)、ẑ(0) = 0 から、u = -Kx は 9-1 と同じ:"}, true);
  r.value("eq9_9_initial_error",
          {"‖x(0) - x̂(0)‖ (the measured y = x₁ is exact at once)", "‖x(0) - x̂(0)‖ (測定される y = x₁ は最初から正確)"},
          sig(e.row(0).norm(), 6));
  r.vector("eq9_13_error_norm", {"‖x - x̂‖ at t = 1, 2, 5, 10 s", "t = 1, 2, 5, 10 s での ‖x - x̂‖"},
           at_t.unaryExpr([](double x) { return sig(x, 4); }));
  r.value("eq9_13_error_law_gap",
          {"max |e_z(t) - e^{Tt}e_z(0)| / ‖e_z(0)‖ (9-13)", "max |e_z(t) - e^{Tt}e_z(0)| / ‖e_z(0)‖ (9-13)"}, sig(gap));
  r.value("eq9_13_settling_time", {"2 % settling of ‖x - x̂‖", "‖x - x̂‖ の 2 % 整定時間"}, sig(settle, 4), "s");
  program::Axes ax = time_axes(r.tr({"x - x̂ (minimal-order observer, poles -3)", "x - x̂ (最小次元オブザーバ、極 -3)"}), "e");
  add_columns(ax, t, e, "e");
  program::Axes zx = time_axes(r.tr({"x₂ and its estimate", "x₂ とその推定値"}), "x₂");
  zx.plot("x₂", t, run.x.col(1));
  zx.plot("x̂₂", t, run.y.col(p + 1), "dashed");
  r.figure(program::Figure{"fig9-2_minimal_observer",
                       r.tr({"9-2 minimal-order observer, x(0) = (1, 0, 1, 0), ẑ(0) = 0", "9-2 最小次元オブザーバ"}), {ax, zx}});
  r.conclusion({"a 3rd-order observer suffices: V(A - LC) = TV holds to rounding, e_z' = Te_z (9-13) and x̂ → x",
                "3 次のオブザーバで十分: V(A - LC) = TV が丸め誤差の範囲で成り立ち、e_z' = Te_z (9-13)、x̂ → x"});
}

// 9-3, (9-14)-(9-16), 演習9-2: observer-based regulators and the separation of their poles.
void observer_regulator(Report& r) {
  r.section("9-3", {"Regulator with an observer (9-14)-(9-16), 演習9-2", "オブザーバを用いたレギュレータ"});
  const ctl::StateSpace plant = plant4();
  const Eigen::Index n = plant.states();
  const MatrixXd K1 = regulator_gain(plant);
  const MatrixXd K3 = ctl::acker(plant.A, plant.B, VectorXcd::Constant(n, -3.0));
  const MatrixXd L1 = ctl::observer_gain(plant.A, plant.C, VectorXcd::Constant(n, -1.0));
  const MatrixXd L3 = ctl::observer_gain(plant.A, plant.C, VectorXcd::Constant(n, -3.0));
  r.text({"u = Kx̂ (9-14) with the gain of 演習8-2 (poles -1) and the observer of 9-1 (poles -3). The lecture's matrix (9-15) "
          "[A, BK; -LC, A + BK + LC] with its K = -K_MATLAB, L = -L_MATLAB is the model of observer_regulator:",
          "u = Kx̂ (9-14)、演習8-2 のゲイン (極 -1) と 9-1 のオブザーバ (極 -3)。講義の (9-15) の行列 [A, BK; -LC, A + BK + LC] "
          "(K = -K_MATLAB、L = -L_MATLAB) は observer_regulator のモデルと一致する:"});
  const ctl::StateSpace cl = ctl::observer_regulator(plant, K1, L3);
  const MatrixXd Kl = -K1, Ll = -L3;
  MatrixXd lecture(2 * n, 2 * n);
  lecture << plant.A, plant.B * Kl, -Ll * plant.C, plant.A + plant.B * Kl + Ll * plant.C;
  r.matrix("eq9_15_A", {"(9-15)", "(9-15)"}, tidy(cl.A));
  if (r.options().json) {
    r.json("eq9_15_K", K1);
    r.json("eq9_15_L", L3);
  }
  r.value("eq9_15_difference",
          {"max |(9-15) in the lecture's signs - observer_regulator|", "max |講義の符号の (9-15) - observer_regulator|"},
          sig((lecture - cl.A).cwiseAbs().maxCoeff()));
  const VectorXd whole = ctl::charpoly(cl.A);
  const VectorXd sep = ctl::conv(ctl::charpoly(plant.A - plant.B * K1), ctl::charpoly(plant.A - L3 * plant.C));
  r.polynomial("eq9_16_charpoly", {"|sI - (9-15)|", "|sI - (9-15)|"}, tidy(whole));
  r.polynomial("eq9_16_charpoly_product",
               {"|sI - (A - bK)| · |sI - (A - Lc)| (9-16)", "|sI - (A - bK)| · |sI - (A - Lc)| (9-16)"}, tidy(sep));
  VectorXd rel(whole.size());
  for (Eigen::Index k = 0; k < whole.size(); ++k) rel(k) = std::abs(whole(k) - sep(k)) / std::max(1.0, std::abs(sep(k)));
  r.value("eq9_16_difference", {"max relative coefficient difference", "係数の最大相対差"}, sig(rel.maxCoeff()));
  r.string("", {"poles of (9-15)", "(9-15) の極"}, clustered(ctl::pole(cl)));

  // 演習9-2: every pairing of the gains (-1, -3) and observers (-1, -3), x(0) = (1, 0, 1, 0), x̂(0) = 0.
  const VectorXd x0 = vec({1, 0, 1, 0});
  VectorXd z0 = VectorXd::Zero(2 * n);
  z0.head(n) = x0;
  const VectorXd t = ctl::time_grid(30.0, 0.005);
  std::vector<std::vector<std::string>> rows;
  struct Design {
    std::string key, k_at, l_at;
    MatrixXd K, L;
  };
  const std::vector<Design> designs{{"K1_L1", "-1", "-1", K1, L1}, {"K1_L3", "-1", "-3", K1, L3},
                                    {"K3_L1", "-3", "-1", K3, L1}, {"K3_L3", "-3", "-3", K3, L3}};
  std::vector<program::Axes> figs_y, figs_u;
  std::map<std::string, double> peak_y_of;
  for (const MatrixXd* K : {&K1, &K3}) {
    const std::string k_at = K == &K1 ? "-1" : "-3";
    const ctl::Response sf = ctl::initial(ctl::ss(plant.A - plant.B * *K, plant.B, plant.C, zero11()), x0, t);
    const MatrixXd u = -sf.x * K->transpose();
    const double settle = settling_time(t, sf.x.rowwise().norm(), 0.02 * x0.norm());
    peak_y_of[(K == &K1 ? "K1" : "K3") + std::string("_state_feedback")] = sf.y.cwiseAbs().maxCoeff();
    rows.push_back({k_at, r.tr({"(state feedback)", "(状態フィードバック)"}), fmt(sf.y.cwiseAbs().maxCoeff()), fmt(u.cwiseAbs().maxCoeff()),
                    fmt(settle) + " s"});
    program::Axes ya = time_axes(r.tr({"y, regulator poles " + k_at, "y、レギュレータの極 " + k_at}), "y");
    program::Axes ua = time_axes(r.tr({"u, regulator poles " + k_at, "u、レギュレータの極 " + k_at}), "u");
    ya.plot(r.tr({"state feedback u = -Kx", "状態フィードバック"}), t, sf.y.col(0));
    ua.plot(r.tr({"state feedback u = -Kx", "状態フィードバック"}), t, u.col(0));
    for (const Design& d : designs) {
      if (d.k_at != k_at) continue;
      const ctl::Response run = ctl::initial(ctl::observer_regulator(plant, d.K, d.L), z0, t);
      const MatrixXd uo = -run.x.rightCols(n) * d.K.transpose();
      const double peak_y = run.y.cwiseAbs().maxCoeff(), peak_u = uo.cwiseAbs().maxCoeff();
      const double s = settling_time(t, run.x.leftCols(n).rowwise().norm(), 0.02 * x0.norm());
      r.json("ex9_2_" + d.key + "_peak_y", peak_y);
      peak_y_of[d.key] = peak_y;
      r.json("ex9_2_" + d.key + "_peak_u", peak_u);
      r.json("ex9_2_" + d.key + "_settling_time", s);
      rows.push_back({d.k_at, d.l_at, fmt(peak_y), fmt(peak_u), fmt(s) + " s"});
      ya.plot(r.tr({"observer poles " + d.l_at, "オブザーバの極 " + d.l_at}), t, run.y.col(0), "dashed");
      ua.plot(r.tr({"observer poles " + d.l_at, "オブザーバの極 " + d.l_at}), t, uo.col(0), "dashed");
    }
    figs_y.push_back(ya);
    figs_u.push_back(ua);
  }
  r.text({"演習9-2: responses from x(0) = (1, 0, 1, 0) with x̂(0) = 0 (settling: ‖x(t)‖ below 2 % of ‖x(0)‖ for good):",
          "演習9-2: x(0) = (1, 0, 1, 0)、x̂(0) = 0 からの応答 (整定時間: ‖x(t)‖ が ‖x(0)‖ の 2 % 以下にとどまる時刻):"},
         true);
  r.table({r.tr({"regulator poles", "レギュレータの極"}), r.tr({"observer poles", "オブザーバの極"}), "max |y|", "max |u|",
           r.tr({"settling", "整定時間"})},
          rows);
  r.figure(program::Figure{"ex9-2_observer_regulator_K_m1",
                       r.tr({"Exercise 9-2: regulator poles -1 with observers", "演習9-2 オブザーバを用いたレギュレータ (極 -1)"}),
                       {figs_y[0], figs_u[0]}});
  r.figure(program::Figure{"ex9-2_observer_regulator_K_m3",
                       r.tr({"Exercise 9-2: regulator poles -3 with observers", "演習9-2 オブザーバを用いたレギュレータ (極 -3)"}),
                       {figs_y[1], figs_u[1]}});
  // With x̂(0) = 0 the loop is the output feedback u = -C(s)y, C(s) = K(sI - A + bK + Lc)⁻¹L.
  r.text({"With x̂(0) = 0 the observer and gain act as the output feedback u = -C(s)y, C(s) = K(sI - A + bK + Lc)⁻¹L "
          "(9-14), (9-4). For one input and one output, C(s) = m(s)/d(s) solves |sI - A|·d + c adj(sI - A)b·m = "
          "|sI - (A - bK)|·|sI - (A - Lc)|, which only sees the product: swapping the regulator and observer poles gives "
          "the same controller:",
          "x̂(0) = 0 ならオブザーバとゲインは出力フィードバック u = -C(s)y、C(s) = K(sI - A + bK + Lc)⁻¹L と同じ (9-14), (9-4)。"
          "1 入力 1 出力では C(s) = m(s)/d(s) は |sI - A|·d + c adj(sI - A)b·m = |sI - (A - bK)|·|sI - (A - Lc)| の解で、"
          "積しか見ない: レギュレータとオブザーバの極を入れ替えても同じコントローラになる:"});
  const auto controller = [&](const MatrixXd& K, const MatrixXd& L) {
    const ctl::TransferFunction Cs =
        ctl::ss2tf(ctl::ss(plant.A - plant.B * K - L * plant.C, L, K, zero11()));
    return ctl::tf(tidy(Cs.num), tidy(Cs.den));
  };
  r.transfer_function("ex9_2_controller_K1_L3", {"C(s), K poles -1, L poles -3", "C(s)、K の極 -1、L の極 -3"},
                      controller(K1, L3));
  r.transfer_function("ex9_2_controller_K3_L1", {"C(s), K poles -3, L poles -1", "C(s)、K の極 -3、L の極 -1"},
                      controller(K3, L1));
  const std::string sf1 = fmt(peak_y_of.at("K1_state_feedback")), l1 = fmt(peak_y_of.at("K1_L1")), l3 = fmt(peak_y_of.at("K1_L3"));
  r.conclusion({"the 8 poles are those of A - bK and of A - Lc (9-16): K and L are designed separately. With regulator poles "
                "-1, max |y| = " + l3 + " with the observer at -3 and " + l1 + " at -1 (state feedback: " + sf1 +
                    "): the faster observer recovers the wrong x̂(0) sooner",
                "8 個の極は A - bK と A - Lc の極 (9-16): K と L は独立に設計できる。レギュレータの極 -1 で max |y| はオブザーバの極 -3 で " +
                    l3 + "、-1 で " + l1 + " (状態フィードバックでは " + sf1 + "): 速いオブザーバほど誤った x̂(0) から早く回復する"});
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
          sig((kf.P - P_formula).cwiseAbs().maxCoeff()));
  r.matrix("eq9_19_L", {"L = lqe(A, G, C, Q, R) (9-19)", "L = lqe(A, G, C, Q, R) (9-19)"}, kf.L);
  r.value("eq9_19_L_difference", {"max |L - PC'R⁻¹|", "max |L - PC'R⁻¹|"},
          sig((kf.L - kf.P * C.transpose() / rr).cwiseAbs().maxCoeff()));
  r.value("eq9_20_residual", {"relative residual of (9-20)", "(9-20) の相対残差"},
          sig(ctl::care_residual(A.transpose(), C.transpose(), G * Q * G.transpose(), R, kf.P)));
  r.complex_vector("eq9_19_poles", {"eig(A - LC) (the lecture's A + LC)", "eig(A - LC) (講義の A + LC)"}, chop(kf.poles));
  r.text({"The same filter for the plant of 演習8-2 (G = I, Q = I, R = 1):", "演習8-2 のシステムに対する同じフィルタ (G = I, Q = I, R = 1):"});
  const ctl::StateSpace p4 = plant4();
  const ctl::LqeResult kf4 = ctl::lqe(p4.A, MatrixXd::Identity(4, 4), p4.C, MatrixXd::Identity(4, 4), MatrixXd::Ones(1, 1));
  r.matrix("eq9_19_plant4_L", "L", kf4.L);
  if (r.options().json) r.json("eq9_20_plant4_P", kf4.P);
  r.value("eq9_20_plant4_residual", {"relative residual of (9-20)", "(9-20) の相対残差"},
          sig(ctl::care_residual(p4.A.transpose(), p4.C.transpose(), MatrixXd::Identity(4, 4), MatrixXd::Ones(1, 1), kf4.P)));
  r.complex_vector("eq9_19_plant4_poles", {"eig(A - Lc)", "eig(A - Lc)"}, chop(kf4.poles));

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
          sig(worst, 2));
  const double mse_filter = (sim.x - sim.xfilt).row(0).tail(opt.steps - opt.burn_in).squaredNorm() / (opt.steps - opt.burn_in);
  const double mse_raw = (sim.y.row(0) - sim.x.row(0)).tail(opt.steps - opt.burn_in).squaredNorm() / (opt.steps - opt.burn_in);
  r.value("kalman_position_mse_filter", {"mean (x₁ - x̂₁[k|k])²", "(x₁ - x̂₁[k|k])² の平均"}, sig(mse_filter, 4));
  r.value("kalman_position_mse_measurement", {"mean (x₁ - y)² (the raw measurement)", "(x₁ - y)² の平均 (測定値そのもの)"},
          sig(mse_raw, 4));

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
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch09_observer",
      {"Observers and the Kalman filter", "オブザーバ"},
      "9-1 .. 9-4, (9-1)-(9-20), 演習9-1, 9-2",
      {{"eq9_1_observable", "(c, A) of 演習8-2 observable"},
       {"eq9_2_error_norm", "||x - xhat|| at t = 1, 2, 5, 10 without correction (L = 0), x(0) = (1, 0, 1, 0), xhat(0) = 0"},
       {"eq9_4_<d>_L, eq9_4_<d>_L_lecture, eq9_4_<d>_L_acker", "d = m1 (observer poles -1), m3 (-3): L for eig(A - LC), the lecture's -L, acker's L"},
       {"eq9_5_<d>_charpoly", "|sI - (A - Lc)|"},
       {"eq9_5_<d>_error_norm, eq9_5_<d>_settling_time, eq9_5_<d>_error_law_gap",
        "演習9-1: ||e|| at t = 1, 2, 5, 10, 2 % settling (run of 20 s), max |e(t) - e^{(A-Lc)t}e(0)|/||e(0)||"},
       {"eq9_8_T, eq9_6_V, eq9_8_L, eq9_10_VL, eq9_10_VB, eq9_9_Psi, eq9_9_Theta", "minimal-order observer (poles -3): T, V, L, VL, VB, [C; V]^-1 = (Psi Theta)"},
       {"eq9_6_rank, eq9_6_cond, eq9_8_residual, eq9_13_charpoly_T", "rank and cond of [C; V], max |V(A - LC) - TV|, |sI - T|"},
       {"eq9_9_initial_error, eq9_13_error_norm, eq9_13_error_law_gap, eq9_13_settling_time", "its run from x(0) = (1, 0, 1, 0), zhat(0) = 0"},
       {"eq9_15_A, eq9_15_K, eq9_15_L, eq9_15_difference", "(9-15) for K (poles -1), L (poles -3); max difference from the lecture's form"},
       {"eq9_16_charpoly, eq9_16_charpoly_product, eq9_16_difference", "|sI - (9-15)|, |sI - (A - bK)||sI - (A - Lc)|, max relative difference"},
       {"ex9_2_<K>_<L>_peak_y, ex9_2_<K>_<L>_peak_u, ex9_2_<K>_<L>_settling_time",
        "演習9-2 (30 s), K1/K3 (regulator poles -1/-3), L1/L3 (observer poles): max |y|, max |u|, settling"},
       {"ex9_2_controller_K1_L3, ex9_2_controller_K3_L1", "the output feedback C(s) = K(sI - A + bK + Lc)^-1 L of both pairings"},
       {"eq9_17_q_r, eq9_20_P, eq9_20_closed_form_difference, eq9_19_L, eq9_19_L_difference, eq9_20_residual, eq9_19_poles",
        "Kalman filter of the double integrator (G = I, Q = qI, R = r)"},
       {"eq9_19_plant4_L, eq9_20_plant4_P, eq9_20_plant4_residual, eq9_19_plant4_poles", "the same for the plant of 演習8-2"},
       {"kalman_Ts, kalman_steps, kalman_burn_in, kalman_Phi, kalman_Qd, kalman_Rd, kalman_M", "sampled run: settings and the dlqe gain"},
       {"kalman_P, kalman_Z, kalman_measured_P, kalman_measured_Z", "predicted and measured error covariances (a priori, a posteriori)"},
       {"kalman_innovation_variance, kalman_measured_innovation_variance, kalman_max_relative_deviation", "CPC' + R and its measurement"},
       {"kalman_position_mse_filter, kalman_position_mse_measurement", "mean squared position error: filtered vs raw measurement"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("9", {"Observers", "オブザーバ"});
    full_order(r);
    minimal_order(r);
    observer_regulator(r);
    kalman(r);
  });
}
