// Chapter 2 運動方程式 (equations of motion): Newton's law (2-1), Lagrange's equation (2-8) from
// the principle of least action (2-2)-(2-7), the Lagrangian L = T - U (2-9)-(2-11), energy
// conservation (2-12)-(2-17), Lagrange's equations with dissipation and forces (2-18), (2-19), and
// the falling mass (2-20)-(2-26); the pendulum of 演習2 by Newton and by Lagrange.
// A readable script over the ctl library: a Lagrangian is written once and lagrangian_system
// derives the equations of motion by automatic differentiation (mechanics.hpp).
#include <ctl/ctl.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "chapter_tools.hpp"

using program::time_axes;
using chapter::sig;
using chapter::to_vector;
using ctl::vec;
using program::Report;
using program::Text;
using Eigen::VectorXd;

namespace {

constexpr double kG = 9.81;  // g [m/s²]

std::string fmt(double x, int digits = 6) { return program::format_number(x, digits); }

// F = (u): the input is the generalized force on the one coordinate.
struct Force {
  template <class V, class U>
  ctl::MechVector<typename V::Scalar> operator()(const V& q, const V&, const U& u) const {
    auto f = ctl::zero_like(q);
    f[0] = u[0];
    return f;
  }
};

void newton_and_lagrange(Report& r) {
  r.section("2-1, 2-2", {"Newton's law and Lagrange's equation (2-1)-(2-8)", "ニュートンの運動方程式とラグランジュ方程式"});
  r.text({"Newton: m ẍ = F (2-1). Lagrange: of all motions q(t) from q₁ to q₂ the real one makes the action "
          "S = ∫L(q, q̇, t)dt (2-2) stationary; δS = 0 for every δq with δq(t₁) = δq(t₂) = 0 gives, after integrating by "
          "parts (2-6), d/dt ∂L/∂q̇ - ∂L/∂q = 0 (2-8). With L = T - U (2-11) the two agree; the library differentiates L "
          "exactly (dual numbers), so a student writes only T and U.",
          "ニュートン: m ẍ = F (2-1)。ラグランジュ: q₁ から q₂ への運動のうち、実際の運動は作用 S = ∫L(q, q̇, t)dt (2-2) を"
          "停留させる。δq(t₁) = δq(t₂) = 0 の任意の δq で δS = 0 とし、部分積分 (2-6) すると d/dt ∂L/∂q̇ - ∂L/∂q = 0 (2-8) "
          "を得る。L = T - U (2-11) とすれば両者は一致する。ライブラリは L を厳密に (双対数で) 微分するので、学生は T と U を"
          "書くだけでよい。"});
}

// 2-5, (2-20)-(2-26): the falling mass.
void falling_mass(Report& r) {
  r.section("2-5", {"Equation of motion of a mass (2-20)-(2-26)", "質点の運動方程式"});
  const double m = 2.0, F = 5.0, x = 3.0, xd = -1.5;
  auto L = [m](const auto& q, const auto& qd) { return 0.5 * m * qd[0] * qd[0] - m * kG * q[0]; };  // (2-22)
  const auto body = ctl::lagrangian_system(1, 1, L, Force{});
  r.text({"L = ½ m ẋ² - m g x (2-22), m = 2 kg, g = 9.81 m/s², at x = 3 m, ẋ = -1.5 m/s with F = 5 N:",
          "L = ½ m ẋ² - m g x (2-22)、m = 2 kg、g = 9.81 m/s²、x = 3 m、ẋ = -1.5 m/s、F = 5 N のとき:"},
         true);
  const double M = body.mass_matrix(vec({x}), vec({xd}))(0, 0), h = body.bias(vec({x}), vec({xd}))(0);
  const double a = body.accelerations(vec({x}), vec({xd}), vec({F}))(0);
  r.value("eq2_23_mass", {"∂²L/∂ẋ² (d/dt ∂L/∂ẋ = m ẍ, (2-23))", "∂²L/∂ẋ² (d/dt ∂L/∂ẋ = m ẍ, (2-23))"}, M, "kg");
  r.value("eq2_24_bias", {"-∂L/∂x (= m g, (2-24))", "-∂L/∂x (= m g, (2-24))"}, h, "N");
  r.value("eq2_25_acceleration", {"ẍ from Lagrange, m ẍ + m g = F (2-25)", "ラグランジュから ẍ、m ẍ + m g = F (2-25)"}, a,
          "m/s²");
  r.value("eq2_26_acceleration", {"ẍ from Newton, m ẍ = -m g + F (2-26)", "ニュートンから ẍ、m ẍ = -m g + F (2-26)"},
          -kG + F / m, "m/s²");
  r.json("eq2_20_m", m);
  r.json("eq2_20_F", F);
  r.conclusion({"(2-25) and (2-26) are the same equation", "(2-25) と (2-26) は同じ式である"});
}

// The pendulum of 演習2-1 (θ from the downward vertical), by Newton and by Lagrange, and the
// energy conservation (2-15)-(2-17) along its motion.
void pendulum(Report& r) {
  r.section("演習2-1", {"The pendulum by Newton and by Lagrange", "振り子の運動方程式 (ニュートンとラグランジュ)"});
  const double m = 0.5, l = 0.8;
  r.text({"Mass m = 0.5 kg on a massless rod of length l = 0.8 m, angle θ from the downward vertical. Newton along the "
          "tangent: m l θ̈ = -m g sin θ. Lagrange: T = ½ m l² θ̇², U = -m g l cos θ.",
          "質量 m = 0.5 kg、長さ l = 0.8 m の (質量のない) 棒の振り子。θ は鉛直下向きから測る。ニュートン (接線方向): "
          "m l θ̈ = -m g sin θ。ラグランジュ: T = ½ m l² θ̇²、U = -m g l cos θ。"},
         true);
  auto L = [m, l](const auto& q, const auto& qd) {
    using std::cos;
    return 0.5 * m * l * l * qd[0] * qd[0] + m * kG * l * cos(q[0]);
  };
  const auto pend = ctl::lagrangian_system(1, 0, L);
  const std::vector<double> angles{-2.0, -0.5, 0.0, 0.5, 1.0, 2.5};
  std::vector<double> lagrange, newton;
  std::vector<std::vector<std::string>> rows;
  for (double th : angles) {
    lagrange.push_back(pend.accelerations(vec({th}), vec({0.3}), VectorXd(0))(0));
    newton.push_back(-kG / l * std::sin(th));
    rows.push_back({fmt(th, 3), fmt(newton.back()), fmt(lagrange.back()), fmt(sig(std::abs(newton.back() - lagrange.back())), 2)});
  }
  r.table({"θ [rad]", "θ̈ Newton", "θ̈ Lagrange", "|difference|"}, rows);
  r.json("ex2_1_theta", to_vector(angles));
  r.json("ex2_1_newton", to_vector(newton));
  r.json("ex2_1_lagrange", to_vector(lagrange));
  const ctl::Jacobians lin = pend.jacobians(vec({0.0, 0.0}), VectorXd(0));
  const double omega = std::sqrt(-lin.A(1, 0));
  r.value("ex2_1_omega", {"small swings: θ̈ = -(g/l)θ, natural frequency √(g/l)", "微小振動: θ̈ = -(g/l)θ、固有角振動数 √(g/l)"},
          omega, "rad/s");
  r.value("ex2_1_period", {"period 2π/ω", "周期 2π/ω"}, 2 * std::acos(-1.0) / omega, "s");
  r.json("ex2_1_m", m);
  r.json("ex2_1_l", l);

  // (2-15)-(2-17): E = q̇ ∂L/∂q̇ - L = T + U stays constant along the motion.
  ctl::OdeOptions opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-12;
  opt.t_out = VectorXd::LinSpaced(501, 0.0, 10.0);
  const VectorXd x0 = vec({2.5, 0.0});
  const ctl::Trajectory run = ctl::dopri45([&](double, const VectorXd& x) { return pend.derivative(x, VectorXd(0)); }, x0, 0.0, 10.0, opt);
  VectorXd E(run.t.size());
  for (Eigen::Index k = 0; k < run.t.size(); ++k) E[k] = pend.energy(run.x.row(k).head(1).transpose(), run.x.row(k).tail(1).transpose());
  const double E0 = pend.energy(x0.head(1), x0.tail(1));
  const double drift = (E.array() - E0).abs().maxCoeff() / std::abs(E0);
  r.value("eq2_17_energy",
          {"energy T + U at θ(0) = 2.5 rad, θ̇(0) = 0 (2-17)", "θ(0) = 2.5 rad、θ̇(0) = 0 でのエネルギー T + U (2-17)"}, E0,
          "J");
  r.value("eq2_17_energy_drift",
          {"largest relative change of T + U over 10 s (dopri45, rtol 1e-11)", "10 s 間の T + U の最大相対変化 (dopri45、rtol 1e-11)"},
          sig(drift));
  program::Axes th = time_axes(r.tr({"θ(t) of the pendulum from 2.5 rad", "2.5 rad からの振り子の θ(t)"}), "θ [rad]");
  th.plot("θ", run.t, run.x.col(0));
  program::Axes en = time_axes(r.tr({"T + U (2-17)", "T + U (2-17)"}), "E [J]");
  en.plot("T + U", run.t, E);
  r.figure(program::Figure{"ex2-1_pendulum", r.tr({"演習2-1 pendulum: motion and energy", "演習2-1 振り子: 運動とエネルギー"}), {th, en}});
  r.conclusion({"Newton and Lagrange give the same θ̈; T + U is conserved to integration accuracy, as (2-17) says",
                "ニュートンとラグランジュの θ̈ は一致し、T + U は (2-17) のとおり積分精度で保存される"});
}

// 2-4, (2-18), (2-19): dissipation and forces; the spring-mass-damper of (3-1).
void dissipation(Report& r) {
  r.section("2-4", {"Lagrange's equations with dissipation and forces (2-18), (2-19)", "散逸と外力のあるラグランジュの運動方程式"});
  const double m = 1.5, c = 0.4, k = 6.0;
  r.text({"Spring-mass-damper (3-1): T = ½ m ẏ², U = ½ k y², D = ½ c ẏ² (2-19), F = u; (2-18) gives m ÿ + c ẏ + k y = u. "
          "m = 1.5 kg, c = 0.4 N s/m, k = 6 N/m; its linear model x = (y, ẏ):",
          "ばね・質量・ダンパ系 (3-1): T = ½ m ẏ²、U = ½ k y²、D = ½ c ẏ² (2-19)、F = u。(2-18) から m ÿ + c ẏ + k y = u。"
          "m = 1.5 kg、c = 0.4 N s/m、k = 6 N/m。線形モデル x = (y, ẏ):"},
         true);
  auto L = [m, k](const auto& q, const auto& qd) { return 0.5 * m * qd[0] * qd[0] - 0.5 * k * q[0] * q[0]; };
  auto D = [c](const auto&, const auto& qd) { return 0.5 * c * qd[0] * qd[0]; };
  const auto smd = ctl::lagrangian_system(1, 1, L, Force{}, D);
  const ctl::StateSpace lin = smd.linearize(vec({0.0, 0.0}), vec({0.0}));
  r.matrix("eq2_18_A", {"A", "A"}, chapter::chop(lin.A));
  r.matrix("eq2_18_B", {"B", "B"}, chapter::chop(lin.B));
  r.json("eq2_18_m", m);
  r.json("eq2_18_c", c);
  r.json("eq2_18_k", k);
  r.conclusion({"A = [0 1; -k/m -c/m], B = [0; 1/m]: the state equation of (3-1) used from chapter 3 on",
                "A = [0 1; -k/m -c/m]、B = [0; 1/m]: 第 3 章以降で用いる (3-1) の状態方程式"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch02_equations_of_motion",
      {"Equations of motion", "運動方程式"},
      "2-1 .. 2-5, (2-1)-(2-26), 演習2-1",
      {{"eq2_20_m, eq2_20_F", "the falling mass: m [kg] and the force F [N] (at x = 3 m, xdot = -1.5 m/s)"},
       {"eq2_23_mass, eq2_24_bias", "d2L/dxdot2 and -dL/dx of (2-22)"},
       {"eq2_25_acceleration, eq2_26_acceleration", "xddot from Lagrange (2-25) and from Newton (2-26)"},
       {"ex2_1_m, ex2_1_l, ex2_1_theta, ex2_1_newton, ex2_1_lagrange", "the pendulum: thetaddot at theta (thetadot = 0.3)"},
       {"ex2_1_omega, ex2_1_period", "sqrt(g/l) from the linearization, and 2 pi / omega"},
       {"eq2_17_energy, eq2_17_energy_drift", "T + U from theta(0) = 2.5 rad and its largest relative change over 10 s"},
       {"eq2_18_m, eq2_18_c, eq2_18_k, eq2_18_A, eq2_18_B", "spring-mass-damper (3-1) from (2-18), (2-19)"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("2", {"Equations of motion", "運動方程式"});
    newton_and_lagrange(r);
    dissipation(r);
    falling_mass(r);
    pendulum(r);
  });
}
