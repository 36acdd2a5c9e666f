// 演習2「運動方程式をたてる」: the reference solution.
#include "ex02.hpp"

#include <ctl/ctl.hpp>

#include <cmath>

namespace ex02 {

double item1_newton(const Pendulum& p, double theta, double /*theta_dot*/) {
  // along the circle the mass moves by l θ̈; the tangential component of gravity is -m g sin θ
  return -p.m * p.g * std::sin(theta) / (p.m * p.l);
}

double item2_lagrange(const Pendulum& p, double theta, double theta_dot) {
  const double m = p.m, l = p.l, g = p.g;
  auto L = [m, l, g](const auto& q, const auto& qd) {
    using std::cos;
    return 0.5 * m * l * l * qd[0] * qd[0] + m * g * l * cos(q[0]);  // T - U, U = -m g l cos θ
  };
  const auto pendulum = ctl::lagrangian_system(1, 0, L);
  return pendulum.accelerations(Eigen::VectorXd::Constant(1, theta), Eigen::VectorXd::Constant(1, theta_dot), Eigen::VectorXd())(0);
}

Derivatives item3_derivatives(double t, double m, const Eigen::VectorXd& v) {
  auto horner = [&v](const auto& s) {
    auto r = s * 0.0;
    for (Eigen::Index k = 0; k < v.size(); ++k) r = r * s + v(k);
    return r;
  };
  Derivatives d;
  d.t_squared = ctl::derivative([](const auto& s) { return s * s; }, t);
  d.exp = ctl::derivative([](const auto& s) { using std::exp; return exp(s); }, t);
  d.log = ctl::derivative([](const auto& s) { using std::log; return log(s); }, t);
  d.inverse = ctl::derivative([](const auto& s) { return 1.0 / (s + 1.0); }, t);
  d.sin = ctl::derivative([](const auto& s) { using std::sin; return sin(s); }, t);
  d.kinetic = ctl::derivative([&](const auto& s) { const auto vs = horner(s); return 0.5 * m * vs * vs; }, t);
  return d;
}

LagrangianPartials item4_lagrangian_partials(double m, const Eigen::VectorXd& x, const Eigen::VectorXd& y, double t) {
  auto L = [m](const auto& qd) { return 0.5 * m * (qd[0] + qd[1]) * (qd[0] + qd[1]); };
  const Eigen::VectorXd dx = ctl::polyder(x), dy = ctl::polyder(y);
  const Eigen::Vector2d qdot(ctl::polyval(dx, t), ctl::polyval(dy, t));
  const Eigen::Vector2d qddot(ctl::polyval(ctl::polyder(dx), t), ctl::polyval(ctl::polyder(dy), t));
  LagrangianPartials a;
  a.dL_dqdot = ctl::gradient(L, qdot);
  a.ddt_dL_dqdot = ctl::hessian(L, qdot) * qddot;  // d/dt ∂L/∂q̇ = (∂²L/∂q̇²) q̈ (no q in L)
  return a;
}

}  // namespace ex02
