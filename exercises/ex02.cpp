// 演習2「運動方程式をたてる」: your answers. Replace each `throw` by the computation; `ex02` shows
// every item, `ex02 --item 2` one, `./workbench grade ex02` grades them.
// Declarations, the coordinate of the pendulum and the meaning of every result: ex02.hpp.
#include "ex02.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex02 {

double item1_newton(const Pendulum& p, double theta, double theta_dot) {
  (void)p, (void)theta, (void)theta_dot;
  throw ctl::NotImplemented(
      "演習2 1 ①: Newton (2-1) along the circle: m l θ̈ = (tangential component of m g); write θ̈ with "
      "`std::sin(theta)` and the pendulum's `p.m`, `p.l`, `p.g`");
}

double item2_lagrange(const Pendulum& p, double theta, double theta_dot) {
  (void)p, (void)theta, (void)theta_dot;
  throw ctl::NotImplemented(
      "演習2 1 ②: L = T - U (2-11) with T = ½ m l² θ̇², U = -m g l cos θ, as a generic lambda of q and qd (q[0] = "
      "θ, qd[0] = θ̇; `using std::cos;` inside it): `auto L = [p](const auto& q, const auto& qd) { using "
      "std::cos; return 0.5 * p.m * p.l * p.l * qd[0] * qd[0] + p.m * p.g * p.l * cos(q[0]); };` then "
      "Lagrange's equation (2-18) by `auto pendulum = ctl::lagrangian_system(1, 0, L);` (mechanics.hpp) and θ̈ "
      "by `pendulum.accelerations(Eigen::VectorXd::Constant(1, theta), Eigen::VectorXd::Constant(1, theta_dot), "
      "Eigen::VectorXd())`");
}

Derivatives item3_derivatives(double t, double m, const Eigen::VectorXd& v) {
  (void)t, (void)m, (void)v;
  throw ctl::NotImplemented(
      "演習2 2-1: each f as a generic lambda (autodiff.hpp: it is called with dual numbers, so call the math "
      "functions unqualified after `using std::exp;`), e.g. `auto f = [](auto s) { using std::exp; return "
      "exp(s); };` and its derivative at t `double df = ctl::derivative(f, t);`; v(t) by Horner's rule inside "
      "the lambda: `auto v_of = [&v](auto s) { auto y = 0.0 * s; for (Eigen::Index i = 0; i < v.size(); ++i) y "
      "= y * s + v(i); return y; };` and `ctl::derivative(v_of, t)`");
}

LagrangianPartials item4_lagrangian_partials(double m, const Eigen::VectorXd& x, const Eigen::VectorXd& y, double t) {
  (void)m, (void)x, (void)y, (void)t;
  throw ctl::NotImplemented(
      "演習2 2-2: with qdot = (ẋ(t), ẏ(t)) from the position polynomials, `Eigen::VectorXd qdot(2); qdot << "
      "ctl::polyval(ctl::polyder(x), t), ctl::polyval(ctl::polyder(y), t);` and L as a generic lambda of the "
      "velocity vector (`auto L = [m](const auto& v) { return 0.5 * m * (v(0) * v(0) + v(1) * v(1)); };`): "
      "(∂L/∂ẋ, ∂L/∂ẏ) is `ctl::gradient(L, qdot)`; d/dt ∂L/∂q̇ = `ctl::hessian(L, qdot)` times q̈ (the second "
      "derivatives of x and y at t), since L depends on q̇ only (2-8)");
}

}  // namespace ex02
