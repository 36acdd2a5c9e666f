// Chapter 11 簡単な非線形制御 (simple nonlinear control): the model and its range of validity
// (11-1), exact linearization of ẋ cos x = sin x + u (11-2)-(11-5), its linear approximation
// (11-6)-(11-7), and Lyapunov stability (11-8)-(11-15) with 図 11-1 and 図 11-2.
// A readable script over the ctl library: the closed loops are simulated with dopri45 and the
// Lyapunov functions are evaluated along the computed motion with lyapunov_trace.
#include <ctl/ctl.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "chapter_tools.hpp"

using program::time_axes;
using chapter::to_vector;
using ctl::vec;
using program::Report;
using program::Text;
using Eigen::VectorXd;

namespace {

const double kPi = std::acos(-1.0);
constexpr double kGain = 2.0;   // k > 1 of (11-5) and (11-7); with k = 2 the loop (11-5) is (11-13)
constexpr double kHorizon = 8.0;

std::string fmt(double x, int digits = 4) { return program::format_number(x, digits); }

// The scalar plant (11-2) solved for ẋ: ẋ = (sin x + u) / cos x, defined while cos x ≠ 0.
double plant(double x, double u) { return (std::sin(x) + u) / std::cos(x); }

// x(t) of a scalar closed loop from x0 on [0, kHorizon], stopped when |cos x| falls below 1e-3
// (the model (11-2) is singular at x = π/2 + nπ, where ẋ cos x = ... cannot be solved for ẋ).
struct Run {
  ctl::Trajectory tr;
  bool singular = false;  // the state ran into cos x = 0
};

Run simulate(const ctl::OdeRhs& f, double x0) {
  Run run;
  std::vector<double> ts{0.0}, xs{x0};
  ctl::OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  double t = 0.0, x = x0, segment = 0.02;
  while (t < kHorizon - 1e-12) {
    try {
      const ctl::Trajectory piece = ctl::dopri45(f, vec({x}), t, std::min(kHorizon, t + segment), opt);
      t = piece.t[piece.t.size() - 1];
      x = piece.x(piece.x.rows() - 1, 0);
    } catch (const ctl::ConvergenceError&) {  // the step size collapsed: the singularity lies ahead
      segment /= 2;                           // approach it in shorter pieces
      if (segment < 1e-9) {
        run.singular = true;
        break;
      }
      continue;
    }
    ts.push_back(t);
    xs.push_back(x);
    if (std::abs(std::cos(x)) < 1e-3) {
      run.singular = true;
      break;
    }
  }
  run.tr.t = to_vector(ts);
  run.tr.x = to_vector(xs);
  return run;
}

// The equilibrium nπ nearest to x.
double nearest_n_pi(double x) { return kPi * std::round(x / kPi); }

program::Axes with_equilibria(program::Axes ax) {
  for (double e : {-kPi, 0.0, kPi}) ax.hlines.push_back({e, ""});
  return ax;
}

const std::vector<double>& initial_states() {
  static const std::vector<double> x0{-1.4, -0.5, 0.5, 1.4, 1.8, 2.6, 3.6, 4.5};
  return x0;
}

void model_section(Report& r) {
  r.section("11-1", {"The model", "システムのモデル"});
  r.text({"A model holds over a range: a coil spring obeys F = kx (11-1) only while it stays elastic. Nonlinear "
          "systems are often designed for by restricting that range and using a linear model.",
          "モデルには成り立つ範囲がある: コイルばねの F = kx (11-1) は弾性領域でのみ成り立つ。非線形システムでも"
          "稼動範囲を限れば線形モデルで表せる。"});
}

// 11-2: u = -k sin x (11-5) makes z = sin x obey ż = (1 - k) z exactly (11-4).
void exact_linearization(Report& r) {
  r.section("11-2", {"Exact linearization of ẋ cos x = sin x + u (11-2)-(11-5)", "厳密な線形化"});
  r.text({"With z = sin x (11-3) the plant (11-2) reads ż = z + u (11-4); u = -kz = -k sin x (11-5) with k > 1 gives "
          "ż = (1 - k)z, so sin x(t) = sin x(0) e^{(1-k)t}: z → 0, i.e. x → nπ, the equilibrium of the branch "
          "between the singular points x = π/2 + nπ where x starts.",
          "z = sin x (11-3) とおくと (11-2) は ż = z + u (11-4) となり、u = -kz = -k sin x (11-5) (k > 1) で "
          "ż = (1 - k)z、すなわち sin x(t) = sin x(0) e^{(1-k)t}。z → 0 は x → nπ を意味し、x は初期値のある区間 "
          "(特異点 x = π/2 + nπ の間) の平衡点に収束する。"});
  r.value("eq11_5_k", {"gain k", "ゲイン k"}, kGain);
  const ctl::OdeRhs f = [](double, const VectorXd& x) { return vec({plant(x[0], -kGain * std::sin(x[0]))}); };
  std::vector<std::vector<std::string>> rows;
  std::vector<double> finals, limits;
  double closed_form_error = 0.0;
  program::Axes ax = with_equilibria(time_axes(r.tr({"x(t) under u = -k sin x (11-5), k = 2", "u = -k sin x (11-5)、k = 2 のときの x(t)"}), "x [rad]"));
  for (double x0 : initial_states()) {
    const Run run = simulate(f, x0);
    for (Eigen::Index i = 0; i < run.tr.t.size(); ++i) {  // the exact solution in z = sin x
      closed_form_error = std::max(closed_form_error, std::abs(std::sin(run.tr.x(i, 0)) -
                                                                std::sin(x0) * std::exp((1 - kGain) * run.tr.t[i])));
    }
    const double xf = run.tr.x(run.tr.x.rows() - 1, 0);
    finals.push_back(xf);
    limits.push_back(nearest_n_pi(x0));
    rows.push_back({fmt(x0), fmt(xf, 6), fmt(nearest_n_pi(xf) / kPi, 2) + " π"});
    ax.plot("x(0) = " + fmt(x0), run.tr.t, run.tr.x.col(0));
  }
  r.table({"x(0)", "x(" + fmt(kHorizon) + ")", r.tr({"limit", "収束先"})}, rows);
  r.json("eq11_5_x0", to_vector(initial_states()));
  r.json("eq11_5_x_final", to_vector(finals));
  r.json("eq11_5_nearest_n_pi", to_vector(limits));
  r.value("eq11_5_closed_form_error",
          {"max |sin x(t) - sin x(0) e^{(1-k)t}| (simulation vs the exact solution of (11-4))", "max |sin x(t) - sin x(0) e^{(1-k)t}| (シミュレーションと (11-4) の厳密解の差)"},
          closed_form_error);
  r.figure(program::Figure{"fig11_exact_linearization", r.tr({"11-2 exact linearization: u = -k sin x", "11-2 厳密な線形化: u = -k sin x"}), {ax}});
  r.conclusion({"every start converges, to 0 from |x(0)| < π/2 and to ±π from π/2 < |x(0)| < 3π/2, as the note on (11-5) says",
                "すべての初期値で収束する。|x(0)| < π/2 からは 0、π/2 < |x(0)| < 3π/2 からは ±π に収束し、(11-5) の注意のとおり"});
}

// 11-2: the linear approximation ẋ = x + u (11-6) and u = -kx (11-7) on the nonlinear plant.
void linear_approximation(Report& r) {
  r.section("11-2", {"Linear approximation ẋ = x + u (11-6), u = -kx (11-7)", "線形近似"});
  r.text({"Dropping the terms of order x² and higher in cos x and sin x gives ẋ = x + u (11-6), stabilized by u = -kx "
          "(11-7). On the nonlinear plant the loop is ẋ = (sin x - kx)/cos x: for |x(0)| < π/2 it converges to 0; "
          "beyond, cos x < 0 turns the sign and x runs into the singular point 3π/2 (or -3π/2) in finite time.",
          "cos x と sin x の 2 次以上の項を無視すると ẋ = x + u (11-6) となり、u = -kx (11-7) で安定化できる。非線形の"
          "制御対象では ẋ = (sin x - kx)/cos x となり、|x(0)| < π/2 なら 0 に収束するが、それを超えると cos x < 0 で符号が"
          "反転し、x は有限時間で特異点 3π/2 (または -3π/2) に達する。"});
  const ctl::OdeRhs f = [](double, const VectorXd& x) { return vec({plant(x[0], -kGain * x[0])}); };
  std::vector<std::vector<std::string>> rows;
  std::vector<double> ends, t_ends, converged;
  program::Axes ax = with_equilibria(time_axes(r.tr({"x(t) under u = -kx (11-7), k = 2", "u = -kx (11-7)、k = 2 のときの x(t)"}), "x [rad]"));
  for (double x0 : initial_states()) {
    const Run run = simulate(f, x0);
    const double xe = run.tr.x(run.tr.x.rows() - 1, 0), te = run.tr.t[run.tr.t.size() - 1];
    ends.push_back(xe);
    t_ends.push_back(te);
    converged.push_back(!run.singular && std::abs(xe) < 1e-2 ? 1.0 : 0.0);
    rows.push_back({fmt(x0), run.singular ? r.tr({"reaches cos x = 0 at t = ", "cos x = 0 に到達 t = "}) + fmt(te) + " s (x = " + fmt(xe) + ")"
                                          : "x(" + fmt(te) + ") = " + fmt(xe, 3)});
    ax.plot("x(0) = " + fmt(x0), run.tr.t, run.tr.x.col(0));
  }
  r.table({"x(0)", r.tr({"outcome", "結果"})}, rows);
  r.json("eq11_7_x_end", to_vector(ends));
  r.json("eq11_7_t_end", to_vector(t_ends));
  r.json("eq11_7_converged", to_vector(converged));
  r.figure(program::Figure{"fig11_linear_approximation", r.tr({"11-2 linear approximation: u = -kx", "11-2 線形近似: u = -kx"}), {ax}});
  r.conclusion({"the linear law works near x = 0 only: it holds \"when x is not large\", as the lecture warns",
                "線形近似の制御則は x = 0 の近くでのみ有効で、講義のとおり x が大きいと成り立たない"});
}

// 11-3, (11-10)-(11-12): V = ½x² for ẋ = -x (図 11-1).
void lyapunov_linear(Report& r) {
  r.section("11-3", {"Lyapunov stability, example 1: ẋ = -x, V = ½x² (11-10)-(11-12)", "リアプノフの安定論 1"});
  const ctl::OdeRhs f = [](double, const VectorXd& x) { return VectorXd(-x); };
  ctl::OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  opt.t_out = VectorXd::LinSpaced(201, 0.0, 5.0);
  const double x0 = 2.0;
  const ctl::Trajectory tr_ = ctl::dopri45(f, vec({x0}), 0.0, 5.0, opt);
  const ctl::LyapunovTrace L = ctl::lyapunov_trace([](const auto& x) { return 0.5 * x[0] * x[0]; }, f, tr_);
  double vdot_error = 0.0, v_error = 0.0;
  for (Eigen::Index k = 0; k < tr_.t.size(); ++k) {
    const double x = tr_.x(k, 0);
    vdot_error = std::max(vdot_error, std::abs(L.Vdot[k] + x * x));                                  // (11-12)
    v_error = std::max(v_error, std::abs(L.V[k] - 0.5 * x0 * x0 * std::exp(-2.0 * tr_.t[k])));  // V(x0 e^{-t})
  }
  r.value("eq11_12_x0", {"x(0)", "x(0)"}, x0);
  r.value("eq11_12_max_Vdot", {"max V̇ along the motion", "軌道上の V̇ の最大値"}, L.max_Vdot());
  r.value("eq11_12_Vdot_error", {"max |V̇ + x²| (V̇ = -x² (11-12))", "max |V̇ + x²| (V̇ = -x² (11-12))"},
          vdot_error);
  r.value("eq11_12_V_error", {"max |V(t) - ½x(0)² e^{-2t}|", "max |V(t) - ½x(0)² e^{-2t}|"}, v_error);
  program::Axes xa = time_axes(r.tr({"x(t), ẋ = -x", "x(t)、ẋ = -x"}), "x");
  xa.plot("x", tr_.t, tr_.x.col(0));
  program::Axes va = time_axes(r.tr({"V(x(t)) = ½x² and V̇", "V(x(t)) = ½x² と V̇"}), "V, V̇");
  va.plot("V", tr_.t, L.V);
  va.plot("V̇", tr_.t, L.Vdot, "dashed");
  r.figure(program::Figure{"fig11-1_lyapunov", r.tr({"図 11-1 Lyapunov function and state", "図 11-1 リアプノフ関数と状態の時間変化"}), {xa, va}});
  r.conclusion({"V̇ = -x² < 0 for x ≠ 0: negative definite, so x = 0 is asymptotically stable",
                "x ≠ 0 で V̇ = -x² < 0 (負定) なので x = 0 は漸近安定"});
}

// 11-3, (11-13)-(11-15): V = ½ sin²x for ẋ cos x = -sin x, locally stable (図 11-2).
void lyapunov_nonlinear(Report& r) {
  r.section("11-3", {"Lyapunov stability, example 2: ẋ cos x = -sin x, V = ½ sin²x (11-13)-(11-15)", "リアプノフの安定論 2"});
  r.text({"(11-13) is the plant (11-2) under u = -2 sin x. V = ½ sin²x (11-14) is positive for x ≠ nπ and V̇ = -sin²x ≤ 0 "
          "(11-15), but V is periodic (図 11-2): from π/2 < x(0) < 3π/2 the state goes to π, not 0, so x = 0 is only "
          "locally asymptotically stable.",
          "(11-13) は (11-2) に u = -2 sin x を加えたものである。V = ½ sin²x (11-14) は x ≠ nπ で正で V̇ = -sin²x ≤ 0 "
          "(11-15) だが、V は周期関数であり (図 11-2)、π/2 < x(0) < 3π/2 からは 0 ではなく π に収束する。したがって "
          "x = 0 は局所的に漸近安定である。"});
  const ctl::OdeRhs f = [](double, const VectorXd& x) { return vec({-std::tan(x[0])}); };  // (11-13) solved for ẋ
  auto V = [](const auto& x) { using std::sin; return 0.5 * sin(x[0]) * sin(x[0]); };    // (11-14)
  std::vector<std::vector<std::string>> rows;
  std::vector<double> finals;
  double max_vdot = -INFINITY, vdot_error = 0.0;
  program::Axes xa = with_equilibria(time_axes(r.tr({"x(t) of ẋ cos x = -sin x", "ẋ cos x = -sin x の x(t)"}), "x [rad]"));
  for (double x0 : initial_states()) {
    const Run run = simulate(f, x0);
    const ctl::LyapunovTrace L = ctl::lyapunov_trace(V, f, run.tr);
    for (Eigen::Index k = 0; k < run.tr.t.size(); ++k) {
      const double s = std::sin(run.tr.x(k, 0));
      vdot_error = std::max(vdot_error, std::abs(L.Vdot[k] + s * s));  // (11-15)
    }
    max_vdot = std::max(max_vdot, L.max_Vdot());
    const double xf = run.tr.x(run.tr.x.rows() - 1, 0);
    finals.push_back(xf);
    rows.push_back({fmt(x0), fmt(V(vec({x0}))), fmt(xf, 6), fmt(L.V[L.V.size() - 1], 3), fmt(L.max_Vdot(), 3)});
    xa.plot("x(0) = " + fmt(x0), run.tr.t, run.tr.x.col(0));
  }
  r.table({"x(0)", "V(x(0))", "x(" + fmt(kHorizon) + ")", "V(x(" + fmt(kHorizon) + "))", "max V̇"}, rows);
  r.json("eq11_15_x0", to_vector(initial_states()));
  r.json("eq11_15_x_final", to_vector(finals));
  r.value("eq11_15_max_Vdot", {"max V̇ over every run", "全軌道での V̇ の最大値"}, max_vdot);
  r.value("eq11_15_Vdot_error", {"max |V̇ + sin²x| (11-15)", "max |V̇ + sin²x| (11-15)"}, vdot_error);
  const VectorXd xs = VectorXd::LinSpaced(401, -2 * kPi, 2 * kPi);
  VectorXd Vs(xs.size());
  for (Eigen::Index i = 0; i < xs.size(); ++i) Vs[i] = V(vec({xs[i]}));
  program::Axes va{r.tr({"V(x) = ½ sin²x (11-14)", "V(x) = ½ sin²x (11-14)"}), "x [rad]", "V", false, false, false, {}, {}, {}, {}};
  va.add("V(x)", xs, Vs);
  for (double e : {-kPi, 0.0, kPi}) va.vlines.push_back({e, ""});
  r.figure(program::Figure{"fig11-2_local_stability", r.tr({"図 11-2 local stability", "図 11-2 局所安定"}), {va, xa}});
  r.conclusion({"V decreases along every motion (max V̇ ≤ 0), yet x(0) in (π/2, 3π/2) ends at π: stable only locally",
                "V はすべての軌道で減少する (V̇ の最大値 ≤ 0) が、x(0) が (π/2, 3π/2) にあると π に収束する: 局所安定"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch11_nonlinear",
      {"Simple nonlinear control", "簡単な非線形制御"},
      "11-1 .. 11-3, (11-1)-(11-15), 図 11-1, 図 11-2",
      {{"eq11_5_k", "the gain k of (11-5) and (11-7)"},
       {"eq11_5_x0, eq11_5_x_final, eq11_5_nearest_n_pi", "u = -k sin x: initial states, x(8), the nπ nearest x(0)"},
       {"eq11_5_closed_form_error", "max |sin x(t) - sin x(0) e^{(1-k)t}| over the runs"},
       {"eq11_7_x_end, eq11_7_t_end, eq11_7_converged",
        "u = -kx: last state and time reached (t < 8: the state hit cos x = 0), 1 if |x(8)| < 0.01"},
       {"eq11_12_x0, eq11_12_max_Vdot, eq11_12_Vdot_error, eq11_12_V_error", "ẋ = -x with V = ½x²"},
       {"eq11_15_x0, eq11_15_x_final, eq11_15_max_Vdot, eq11_15_Vdot_error", "ẋ cos x = -sin x with V = ½ sin²x"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("11", {"Simple nonlinear control", "簡単な非線形制御"});
    model_section(r);
    exact_linearization(r);
    linear_approximation(r);
    lyapunov_linear(r);
    lyapunov_nonlinear(r);
  });
}
