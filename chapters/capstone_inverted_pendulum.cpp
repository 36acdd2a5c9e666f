// Capstone: the inverted pendulum the lecture's introduction promises (1. はじめに: 倒立振り子システム
// を対象として実際に制御則の設計を行う). A cart-pole modelled by its Lagrangian (2-18), linearized at
// the upright equilibrium, stabilized by LQR (8-16)-(8-18) with a Kalman filter (9-17)-(9-20) that
// sees only the cart position and the pole angle; the nonlinear plant is simulated with sensor
// noise and input saturation, the initial angles it recovers from are found, and the pendulum is
// swung up from hanging down along a minimum-effort trajectory computed by Ipopt (collocation.hpp),
// handing over to the LQR near the top.
#include <ctl/ctl.hpp>
#include <ctl/collocation.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "cart_pole.hpp"
#include "chapter_tools.hpp"

using program::time_axes;
using chapter::to_vector;
using ctl::vec;
using program::Report;
using program::Text;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

const double kPi = std::acos(-1.0);
constexpr double kForceLimit = 10.0;  // |u| <= 10 N: the motor's saturation [N]

// The design data shared by the sections.
struct Design {
  cart_pole::Parameters p;
  ctl::StateSpace lin;   // upright linearization, x = (p, θ, ṗ, θ̇)
  MatrixXd C;            // measured: cart position and pole angle
  ctl::LqrResult lqr;
  ctl::LqeResult kalman;
  double sigma_p = 1e-3, sigma_theta = 2e-3;  // sensor noise (standard deviations) [m], [rad]
  double dt = 1e-3;                           // sampling of the noise and step of the simulation [s]
};

double saturate(double u, double limit) { return std::max(-limit, std::min(limit, u)); }

void model_section(Report& r, Design& d) {
  r.section("1", {"The cart-pole and its Lagrangian (2-18)", "台車型倒立振り子とラグランジアン"});
  r.text({"Cart of mass M on a rail, pushed by the force u, viscous friction b; pole of mass m at distance l from the "
          "pivot; q = (p, θ) with θ from the upright. T = ½(M + m)ṗ² + m l cos θ ṗθ̇ + ½ m l² θ̇², U = m g l cos θ, "
          "D = ½ b ṗ², F = (u, 0) (chapters/cart_pole.hpp); the equations of motion follow by automatic differentiation.",
          "質量 M の台車をレール上で力 u で押す (粘性摩擦 b)。振子は支点から距離 l にある質量 m の質点。q = (p, θ)、θ は"
          "鉛直上向きから測る。T = ½(M + m)ṗ² + m l cos θ ṗθ̇ + ½ m l² θ̇²、U = m g l cos θ、D = ½ b ṗ²、F = (u, 0) "
          "(chapters/cart_pole.hpp)。運動方程式は自動微分で求める。"});
  r.value("cart_mass", {"cart mass M", "台車の質量 M"}, d.p.cart_mass, "kg");
  r.value("pole_mass", {"pole mass m", "振子の質量 m"}, d.p.pole_mass, "kg");
  r.value("pole_length", {"pole length l", "振子の長さ l"}, d.p.length, "m");
  r.value("friction", {"friction b", "摩擦係数 b"}, d.p.friction, "N s/m");
  r.value("force_limit", {"force limit u_max (|u| <= u_max)", "入力の上限 u_max (|u| <= u_max)"}, kForceLimit, "N");
  const auto model = cart_pole::model(d.p);
  d.lin = model.linearize(VectorXd::Zero(4), VectorXd::Zero(1));
  r.matrix("A", {"A of the upright linearization, x = (p, θ, ṗ, θ̇)", "直立平衡点での線形化の A、x = (p, θ, ṗ, θ̇)"},
           chapter::chop(d.lin.A));
  r.matrix("B", {"B", "B"}, chapter::chop(d.lin.B));
  r.complex_vector("open_loop_poles", {"open-loop poles", "開ループ極"}, chapter::chop(ctl::pole(d.lin)));
  d.C = MatrixXd::Zero(2, 4);
  d.C(0, 0) = d.C(1, 1) = 1.0;
  r.flag("controllable", {"(A, B) controllable (7-5)", "(A, B) 可制御 (7-5)"}, ctl::is_controllable(d.lin.A, d.lin.B),
         {"yes", "はい"}, {"no", "いいえ"});
  r.flag("observable", {"(C, A) observable from (p, θ) (7-12)", "(p, θ) から (C, A) 可観測 (7-12)"},
         ctl::is_observable(d.lin.A, d.C), {"yes", "はい"}, {"no", "いいえ"});
  r.conclusion({"one pole in the right half plane (the pole falls), but controllable and observable from p and θ",
                "右半平面に極が一つある (振子は倒れる) が、可制御であり p と θ から可観測"});
}

void design_section(Report& r, Design& d) {
  r.section("2", {"LQR (8-16)-(8-18) and Kalman filter (9-17)-(9-20)", "最適レギュレータとカルマンフィルタ"});
  const MatrixXd Q = VectorXd(vec({10.0, 50.0, 1.0, 1.0})).asDiagonal();
  const MatrixXd R = MatrixXd::Constant(1, 1, 1.0);
  d.lqr = ctl::lqr(d.lin.A, d.lin.B, Q, R);
  r.matrix("", {"Q", "Q"}, Q);
  r.matrix("", {"R", "R"}, R);
  r.matrix("K", {"K (u = -Kx)", "K (u = -Kx)"}, d.lqr.K);
  r.complex_vector("regulator_poles", {"regulator poles eig(A - BK)", "レギュレータの極 eig(A - BK)"}, d.lqr.poles);
  // Noise model: a force disturbance of intensity (1 N)² s acting like u, and white sensor noise
  // whose intensity is the variance times the sampling interval (noise held over dt).
  const MatrixXd Qn = MatrixXd::Constant(1, 1, 1.0);
  MatrixXd Rn = MatrixXd::Zero(2, 2);
  Rn(0, 0) = d.sigma_p * d.sigma_p * d.dt;
  Rn(1, 1) = d.sigma_theta * d.sigma_theta * d.dt;
  d.kalman = ctl::lqe(d.lin.A, d.lin.B, d.C, Qn, Rn);
  r.value("sigma_p", {"sensor noise σ_p", "センサ雑音 σ_p"}, d.sigma_p, "m");
  r.value("sigma_theta", {"sensor noise σ_θ", "センサ雑音 σ_θ"}, d.sigma_theta, "rad");
  r.matrix("L", {"Kalman gain L (9-19)", "カルマンゲイン L (9-19)"}, d.kalman.L);
  r.complex_vector("observer_poles", {"observer poles eig(A - LC)", "オブザーバの極 eig(A - LC)"}, d.kalman.poles);
  const double slow_reg = -chapter::max_real(d.lqr.poles), slow_obs = -chapter::max_real(d.kalman.poles);
  r.conclusion({"all regulator and observer poles in the left half plane; slowest decay rates: regulator " + program::format_number(slow_reg, 3) +
                    " 1/s, observer " + program::format_number(slow_obs, 3) + " 1/s",
                "レギュレータとオブザーバの極はすべて左半平面にある。最も遅い減衰率: レギュレータ " + program::format_number(slow_reg, 3) +
                    " 1/s、オブザーバ " + program::format_number(slow_obs, 3) + " 1/s"});
}

// The closed loop on the nonlinear plant: x' = f(x, sat(-K x̂)), x̂' = Ax̂ + Bu + L(y - Cx̂), with
// y = Cx + noise held over each step; RK4 with the step dt.
struct LoopRun {
  VectorXd t;
  MatrixXd x, xhat;
  VectorXd u;
  bool recovered = false;  // |θ| < 0.01 rad and |p| < 0.1 m at the end, never |θ| > π/2
};

LoopRun closed_loop(const Design& d, const VectorXd& x0, double T, double dt, bool noise, unsigned seed,
                    double force_limit = kForceLimit) {
  const auto model = cart_pole::model(d.p);
  const VectorXd t = ctl::time_grid(T, dt);
  const Eigen::Index N = t.size() - 1;
  LoopRun run{t, MatrixXd(N + 1, 4), MatrixXd(N + 1, 4), VectorXd(N + 1)};
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  VectorXd z(8);
  z << x0, x0(0), x0(1), 0.0, 0.0;  // the filter starts from the first measurement, at rest
  bool fell = false;
  for (Eigen::Index k = 0; k <= N; ++k) {
    VectorXd y = d.C * z.head(4);
    if (noise) y += VectorXd(vec({d.sigma_p * gauss(rng), d.sigma_theta * gauss(rng)}));
    const double u = saturate(-(d.lqr.K * z.tail(4))(0), force_limit);
    run.x.row(k) = z.head(4).transpose();
    run.xhat.row(k) = z.tail(4).transpose();
    run.u(k) = u;
    fell = fell || std::abs(z(1)) > kPi / 2;
    if (k == N || fell) break;
    const ctl::OdeRhs f = [&](double, const VectorXd& s) {
      VectorXd ds(8);
      ds.head(4) = model.derivative(s.head(4), vec({u}));
      ds.tail(4) = d.lin.A * s.tail(4) + d.lin.B * u + d.kalman.L * (y - d.C * s.tail(4));
      return ds;
    };
    z = ctl::rk4_step(f, 0.0, z, dt);
  }
  const Eigen::RowVectorXd last = run.x.row(N);
  run.recovered = !fell && std::abs(last(1)) < 0.01 && std::abs(last(0)) < 0.1;
  return run;
}

void balancing_section(Report& r, const Design& d) {
  r.section("3", {"Balancing the nonlinear plant with noise and saturation", "雑音と飽和のある非線形プラントの安定化"});
  const VectorXd x0 = vec({0.0, 0.2, 0.0, 0.0});
  const LoopRun run = closed_loop(d, x0, 6.0, d.dt, true, 2026);
  const Eigen::Index N = run.t.size() - 1;
  double est_err = 0.0;
  for (Eigen::Index k = N / 2; k <= N; ++k) est_err = std::max(est_err, std::abs(run.x(k, 1) - run.xhat(k, 1)));
  r.text({"From θ(0) = 0.2 rad at rest, σ_p = 1 mm and σ_θ = 2 mrad sensor noise (seed 2026), |u| <= 10 N.",
          "θ(0) = 0.2 rad (静止) から、センサ雑音 σ_p = 1 mm、σ_θ = 2 mrad (シード 2026)、|u| <= 10 N。"},
         true);
  r.value("balance_max_force", {"largest |u|", "|u| の最大値"}, run.u.cwiseAbs().maxCoeff(), "N");
  r.value("balance_final_angle", {"|θ(6 s)|", "|θ(6 s)|"}, std::abs(run.x(N, 1)), "rad");
  r.value("balance_final_position", {"|p(6 s)|", "|p(6 s)|"}, std::abs(run.x(N, 0)), "m");
  r.value("balance_estimation_error", {"max |θ - θ̂| over 3-6 s", "3-6 s での |θ - θ̂| の最大値"}, est_err, "rad");
  program::Axes ta = time_axes(r.tr({"pole angle", "振子の角度"}), "θ [rad]");
  ta.plot("θ", run.t, run.x.col(1));
  ta.plot("θ̂", run.t, run.xhat.col(1), "dashed");
  program::Axes pa = time_axes(r.tr({"cart position", "台車の位置"}), "p [m]");
  pa.plot("p", run.t, run.x.col(0));
  pa.plot("p̂", run.t, run.xhat.col(0), "dashed");
  program::Axes ua = time_axes(r.tr({"force", "入力"}), "u [N]");
  ua.plot("u", run.t, run.u);
  r.figure(program::Figure{"balance_from_0.2rad", r.tr({"Balancing from θ(0) = 0.2 rad (LQR + Kalman filter, noise, saturation)",
                                                      "θ(0) = 0.2 rad からの安定化 (LQR + カルマンフィルタ、雑音、飽和)"}), {ta, pa, ua}});
  r.conclusion({run.recovered ? Text{"the pole is brought upright and the cart back to the origin", "振子は直立し、台車は原点に戻る"}
                              : Text{"the loop does NOT recover from 0.2 rad", "0.2 rad からは回復しない"}});
}

// The largest initial angle (at rest, noise-free) from which the saturated loop recovers: a scan
// in steps of 0.01 rad, then bisection to 1e-4 rad between the last success and the first failure.
void recovery_section(Report& r, const Design& d) {
  r.section("4", {"Region of recovery", "回復できる初期角度の範囲"});
  const double T = 5.0, dt = 5e-3;
  auto recovers = [&](double th0, double w0, double limit = kForceLimit) {
    return closed_loop(d, vec({0.0, th0, 0.0, w0}), T, dt, false, 0, limit).recovered;
  };
  auto largest_angle = [&](double limit) {
    double lo = 0.0, hi = kPi / 2;
    for (double th = 0.01; th < kPi / 2; th += 0.01) {
      if (!recovers(th, 0.0, limit)) {
        hi = th;
        break;
      }
      lo = th;
    }
    while (hi - lo > 1e-4) {
      const double mid = 0.5 * (lo + hi);
      (recovers(mid, 0.0, limit) ? lo : hi) = mid;
    }
    return lo;
  };
  const double limit_sat = largest_angle(kForceLimit), limit_free = largest_angle(INFINITY);
  r.value("recovery_angle", {"largest recovered initial angle θ(0) (at rest)", "回復できる最大の初期角度 θ(0) (静止)"}, limit_sat,
          "rad");
  r.value("recovery_angle_deg", {"in degrees", "度"}, limit_sat * 180 / kPi, "deg");
  r.value("recovery_angle_unsaturated", {"the same without saturation", "飽和がない場合"}, limit_free, "rad");
  // The region over (θ(0), θ̇(0)) for the figure.
  program::Axes ax{r.tr({"initial states that recover (○) and fail (×)", "回復する初期状態 (○) と失敗する初期状態 (×)"}),
               "θ(0) [rad]", "θ̇(0) [rad/s]", false, false, false, {}, {}, {}, {}};
  std::vector<double> ok_t, ok_w, bad_t, bad_w;
  int count = 0;
  for (double th = -0.8; th <= 0.8 + 1e-9; th += 0.08) {
    for (double w = -2.0; w <= 2.0 + 1e-9; w += 0.4) {
      const bool ok = recovers(th, w);
      (ok ? ok_t : bad_t).push_back(th);
      (ok ? ok_w : bad_w).push_back(w);
      ++count;
    }
  }
  ax.add(r.tr({"recovers", "回復"}), to_vector(ok_t), to_vector(ok_w), "markers");
  ax.add(r.tr({"fails", "失敗"}), to_vector(bad_t), to_vector(bad_w), "x");
  r.integer("recovery_grid_ok", {"grid points that recover", "回復した格子点"}, static_cast<long long>(ok_t.size()));
  r.integer("recovery_grid_total", {"grid points", "格子点の数"}, count);
  r.figure(program::Figure{"recovery_region", r.tr({"Recovery region of the saturated LQR + Kalman loop", "飽和のある LQR + カルマンフィルタ系の回復領域"}), {ax}});
  if (limit_free > limit_sat + 1e-3) {
    r.conclusion({"the saturation |u| <= u_max shrinks the angles the loop recovers from (" + program::format_number(limit_sat, 3) + " rad instead of " +
                      program::format_number(limit_free, 3) + " rad)",
                  "入力の飽和 |u| <= u_max により回復できる角度が狭くなる (" + program::format_number(limit_free, 3) + " rad が " +
                      program::format_number(limit_sat, 3) + " rad に)"});
  } else {
    r.conclusion({"the saturation does not limit the recovery here; the nonlinearity of the plant does",
                  "ここでは回復範囲を制限しているのは飽和ではなく、プラントの非線形性である"});
  }
}

// 5: swing-up from hanging down by a minimum-effort trajectory (Ipopt), then the LQR.
void swing_up_section(Report& r, const Design& d) {
  r.section("5", {"Swing-up by trajectory optimization (Ipopt), hand-over to the LQR", "軌道最適化による振り上げと LQR への切り替え"});
  const cart_pole::SwingUp s;
  r.text({"min ∫u² dt from x(0) = (0, π, 0, 0) to x(T) = 0 with |u| <= u_max and |p| <= " + program::format_number(s.rail) +
              " m, T = " + program::format_number(s.T) + " s fixed; Hermite-Simpson collocation on " + std::to_string(s.N) +
              " intervals solved by Ipopt. The plant then runs open loop on u*(t) and hands over to u = -Kx once |θ| < 0.3 rad "
              "and |θ̇| < 3 rad/s (full state measured during the swing-up).",
          "x(0) = (0, π, 0, 0) から x(T) = 0 へ、|u| <= u_max、|p| <= " + program::format_number(s.rail) + " m、T = " +
              program::format_number(s.T) + " s (固定) のもとで ∫u² dt を最小化する。" + std::to_string(s.N) +
              " 区間の Hermite-Simpson 選点法で離散化し Ipopt で解く。プラントは u*(t) で開ループに動かし、|θ| < 0.3 rad かつ "
              "|θ̇| < 3 rad/s になったら u = -Kx に切り替える (振り上げ中は全状態を測定)。"},
         true);
  const ctl::OcpResult opt = cart_pole::swing_up(d.p, s);
  r.string("swingup_status", {"Ipopt status", "Ipopt の結果"}, ctl::status_name(opt.nlp.status));
  r.integer("swingup_iterations", {"iterations", "反復回数"}, opt.nlp.iterations);
  r.integer("", {"NLP variables / constraints", "NLP の変数 / 制約"}, opt.variables);
  r.value("swingup_cost", {"effort ∫u² dt", "入力エネルギー ∫u² dt"}, opt.cost, "N² s");
  r.value("swingup_time", {"final time T", "終端時刻 T"}, opt.T, "s");
  r.value("swingup_max_force", {"largest |u*|", "|u*| の最大値"}, opt.U.cwiseAbs().maxCoeff(), "N");
  r.value("swingup_max_position", {"largest |p*|", "|p*| の最大値"}, opt.X.col(0).cwiseAbs().maxCoeff(), "m");
  r.json("swingup_t", opt.t);
  r.matrix("swingup_X", {"", ""}, opt.X);
  r.json("swingup_U", opt.U.col(0));
  if (!opt.nlp.success()) {
    r.conclusion({"Ipopt did not converge: " + opt.nlp.message, "Ipopt は収束しなかった: " + opt.nlp.message});
    return;
  }
  // Simulation of the nonlinear plant: u*(t) until the hand-over, then the saturated LQR.
  const auto model = cart_pole::model(d.p);
  const double dt = 1e-3, t_end = s.T + 3.0;
  const VectorXd t = ctl::time_grid(t_end, dt);
  const Eigen::Index N = t.size() - 1;
  VectorXd u(N + 1);
  MatrixXd X(N + 1, 4);
  VectorXd x = opt.X.row(0).transpose();
  double handover = -1.0;
  for (Eigen::Index k = 0; k <= N; ++k) {
    const double tk = t[k];
    if (handover < 0 && std::abs(std::remainder(x(1), 2 * kPi)) < 0.3 && std::abs(x(3)) < 3.0 && tk > 0.5 * s.T) handover = tk;
    if (handover < 0 && tk >= s.T) handover = tk;
    VectorXd xe = x;
    xe(1) = std::remainder(x(1), 2 * kPi);
    const double uk = handover < 0 ? ctl::ocp_control(opt, tk)(0) : saturate(-(d.lqr.K * xe)(0), kForceLimit);
    X.row(k) = x.transpose();  // θ as it moves (not wrapped), to compare with θ*
    u(k) = uk;
    if (k == N) break;
    x = ctl::rk4_step([&](double, const VectorXd& z) { return model.derivative(z, vec({uk})); }, 0.0, x, dt);
  }
  r.value("swingup_handover_time", {"hand-over to the LQR at t", "LQR への切り替え時刻 t"}, handover, "s");
  const double final_angle = std::abs(std::remainder(X(N, 1), 2 * kPi));
  r.value("swingup_final_angle", {"|θ| at the end (modulo 2π)", "終了時の |θ| (2π を法として)"}, final_angle, "rad");
  r.value("swingup_final_position", {"|p| at the end", "終了時の |p|"}, std::abs(X(N, 0)), "m");
  // Plots: the optimal trajectory (nodes) and the simulated motion.
  program::Axes ta = time_axes(r.tr({"pole angle", "振子の角度"}), "θ [rad]");
  ta.plot(r.tr({"simulated", "シミュレーション"}), t, X.col(1));
  ta.add(r.tr({"optimal θ* (nodes)", "最適軌道 θ* (節点)"}), opt.t, opt.X.col(1), "markers");
  ta.vlines.push_back({handover, r.tr({"hand-over", "切り替え"})});
  program::Axes pa = time_axes(r.tr({"cart position", "台車の位置"}), "p [m]");
  pa.plot(r.tr({"simulated", "シミュレーション"}), t, X.col(0));
  pa.add(r.tr({"optimal p* (nodes)", "最適軌道 p* (節点)"}), opt.t, opt.X.col(0), "markers");
  program::Axes ua = time_axes(r.tr({"force", "入力"}), "u [N]");
  ua.plot("u", t, u);
  ua.add("u* (nodes)", opt.t, opt.U.col(0), "markers");
  r.figure(program::Figure{"swing_up", r.tr({"Swing-up by Ipopt and hand-over to the LQR", "Ipopt による振り上げと LQR への切り替え"}), {ta, pa, ua}});
  const bool balanced = final_angle < 0.01;
  r.conclusion({balanced ? "the pendulum swings up within the force limit and the LQR holds it upright"
                         : "the hand-over failed: the LQR does not catch the pendulum",
                balanced ? "振子は入力の制限内で振り上がり、LQR が直立に保つ" : "切り替えに失敗し、LQR は振子を捕捉できない"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "capstone_inverted_pendulum",
      {"Capstone: the inverted pendulum", "総合演習: 倒立振り子"},
      "1. はじめに (倒立振り子), (2-18), (8-16)-(8-18), (9-17)-(9-20)",
      {{"cart_mass, pole_mass, pole_length, friction, force_limit", "the plant's parameters [kg, kg, m, N s/m, N]"},
       {"A, B, open_loop_poles, controllable, observable", "upright linearization, x = (p, theta, p', theta')"},
       {"K, regulator_poles", "LQR gain (u = -Kx) and eig(A - BK)"},
       {"sigma_p, sigma_theta, L, observer_poles", "sensor noise, Kalman gain and eig(A - LC)"},
       {"balance_max_force, balance_final_angle, balance_final_position, balance_estimation_error",
        "the noisy saturated run from theta(0) = 0.2 rad"},
       {"recovery_angle, recovery_angle_deg", "largest initial angle at rest the loop recovers from"},
       {"recovery_angle_unsaturated", "the same without the force limit"},
       {"recovery_grid_ok, recovery_grid_total", "recovered points of the (theta, theta') grid"},
       {"swingup_status, swingup_iterations", "Ipopt's outcome and iterations for the swing-up"},
       {"swingup_cost, swingup_time, swingup_max_force, swingup_max_position", "effort, final time, max |u*|, max |p*|"},
       {"swingup_t, swingup_X, swingup_U", "the optimal trajectory at the collocation nodes (rows of X: x at t_k)"},
       {"swingup_handover_time, swingup_final_angle, swingup_final_position", "the simulated swing-up with the LQR hand-over"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("capstone", {"The inverted pendulum", "倒立振り子"});
    Design d;
    model_section(r, d);
    design_section(r, d);
    balancing_section(r, d);
    recovery_section(r, d);
    swing_up_section(r, d);
  });
}
