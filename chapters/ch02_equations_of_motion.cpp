// Chapter 2 運動方程式 (equations of motion): Newton's law (2-1), Lagrange's equation (2-8) from
// the principle of least action (2-2)-(2-7), the Lagrangian L = T - U (2-9)-(2-11), energy
// conservation (2-12)-(2-17), Lagrange's equations with dissipation and forces (2-18), (2-19), and
// the falling mass (2-20)-(2-26), with the energy (2-17) along its fall; 演習2 (ex02), the
// pendulum by Newton and by Lagrange, at the end (chapter_exercise.hpp).
// A readable script over the ctl library: a Lagrangian is written once and lagrangian_system
// derives the equations of motion by automatic differentiation (mechanics.hpp).
#include <ctl/ctl.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "chapter_exercise.hpp"
#include "chapter_tools.hpp"

using program::time_axes;
using ctl::vec;
using program::Report;
using Eigen::VectorXd;

namespace {

constexpr double kG = 9.81;  // g [m/s²]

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

// 2-5, (2-20)-(2-26): the falling mass; (2-15)-(2-17) along its free fall.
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

  // (2-15)-(2-17): without F the system is conservative; E = ẋ ∂L/∂ẋ - L = T + U along the motion.
  r.section("2-3", {"Conservation of energy (2-14)-(2-17): the mass of 2-5 falling freely (F = 0)",
                    "力学的エネルギー保存則 (2-5 の質点の自由落下、F = 0)"});
  ctl::OdeOptions opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-12;
  opt.t_out = VectorXd::LinSpaced(61, 0.0, 0.6);  // it reaches x = 0 at t ≈ 0.64 s
  const VectorXd x0 = vec({x, xd});
  const ctl::Trajectory run =
      ctl::dopri45([&](double, const VectorXd& s) { return body.derivative(s, vec({0.0})); }, x0, 0.0, 0.6, opt);
  VectorXd E(run.t.size());
  for (Eigen::Index k = 0; k < run.t.size(); ++k) E[k] = body.energy(run.x.row(k).head(1).transpose(), run.x.row(k).tail(1).transpose());
  const double E0 = body.energy(x0.head(1), x0.tail(1));
  r.json("eq2_17_x0", x0);
  r.value("eq2_17_energy", {"energy T + U at x(0) = 3 m, ẋ(0) = -1.5 m/s (2-17)", "x(0) = 3 m、ẋ(0) = -1.5 m/s でのエネルギー T + U (2-17)"},
          E0, "J");
  r.value("eq2_17_energy_drift",
          {"largest relative change of T + U over 0.6 s (dopri45, rtol 1e-11)", "0.6 s 間の T + U の最大相対変化 (dopri45、rtol 1e-11)"},
          (E.array() - E0).abs().maxCoeff() / std::abs(E0));
  program::Axes fall = time_axes(r.tr({"x(t) of the falling mass", "落下する質点の x(t)"}), "x [m]");
  fall.plot("x", run.t, run.x.col(0));
  program::Axes en = time_axes(r.tr({"T + U (2-17)", "T + U (2-17)"}), "E [J]");
  en.plot("T + U", run.t, E);
  r.figure(program::Figure{"eq2-17_falling_mass_energy",
                           r.tr({"(2-17) the falling mass: motion and energy", "(2-17) 落下する質点: 運動とエネルギー"}), {fall, en}});
  r.conclusion({"T + U is conserved to integration accuracy, as (2-17) says: U = m g x turns into T = ½ m ẋ²",
                "T + U は (2-17) のとおり積分精度で保存される: U = m g x が T = ½ m ẋ² に変わる"});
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
      "2-1 .. 2-5, (2-1)-(2-26), 演習2 (ex02)",
      {{"eq2_20_m, eq2_20_F", "the falling mass: m [kg] and the force F [N] (at x = 3 m, xdot = -1.5 m/s)"},
       {"eq2_23_mass, eq2_24_bias", "d2L/dxdot2 and -dL/dx of (2-22)"},
       {"eq2_25_acceleration, eq2_26_acceleration", "xddot from Lagrange (2-25) and from Newton (2-26)"},
       {"eq2_17_x0, eq2_17_energy, eq2_17_energy_drift",
        "the free fall (F = 0) from (x, xdot) = (3, -1.5): T + U and its largest relative change over 0.6 s"},
       {"eq2_18_m, eq2_18_c, eq2_18_k, eq2_18_A, eq2_18_B", "spring-mass-damper (3-1) from (2-18), (2-19)"},
       {"exercise", "演習2 with solutions/ built: program (ex02_solution) and items {1, 2} as ex02_solution --json "
                    "writes them; otherwise program (ex02) and reference: absent"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("2", {"Equations of motion", "運動方程式"});
    newton_and_lagrange(r);
    dissipation(r);
    falling_mass(r);
    chapter::exercise_items(r, {"1", "2"});
  });
}
