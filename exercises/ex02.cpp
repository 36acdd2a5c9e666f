// 演習2「運動方程式をたてる」: your answers. Replace each `throw` by the computation; `ex02` shows
// every item, `ex02 --item 2` one, `./workbench grade ex02` grades them.
// Declarations, the coordinate of the pendulum and the meaning of every result: ex02.hpp.
#include "ex02.hpp"

#include <ctl/ctl.hpp>

namespace ex02 {

double item1_newton(const Pendulum& p, double theta, double theta_dot) {
  (void)p, (void)theta, (void)theta_dot;
  throw ctl::NotImplemented(
      "演習2 1 ①: Newton (2-1) along the circle: m l θ̈ = (tangential component of m g); write θ̈ with std::sin");
}

double item2_lagrange(const Pendulum& p, double theta, double theta_dot) {
  (void)p, (void)theta, (void)theta_dot;
  throw ctl::NotImplemented(
      "演習2 1 ②: L = T - U (2-11) with T = ½ m l² θ̇², U = -m g l cos θ, written as a generic lambda; "
      "ctl::lagrangian_system(1, 0, L) (mechanics.hpp, (2-18)) and its accelerations(q, qd, u) with an empty u");
}

Derivatives item3_derivatives(double t, double m, const Eigen::VectorXd& v) {
  (void)t, (void)m, (void)v;
  throw ctl::NotImplemented(
      "演習2 2-1: ctl::derivative(f, t) (autodiff.hpp) with each f written as a generic lambda "
      "([](auto t) { using std::exp; return exp(t); }); v(t) by Horner's rule inside the lambda");
}

LagrangianPartials item4_lagrangian_partials(double m, const Eigen::VectorXd& x, const Eigen::VectorXd& y, double t) {
  (void)m, (void)x, (void)y, (void)t;
  throw ctl::NotImplemented(
      "演習2 2-2: ctl::gradient(L, qdot) for (∂L/∂ẋ, ∂L/∂ẏ) with qdot = (ẋ(t), ẏ(t)) (ctl::polyder, ctl::polyval); "
      "d/dt ∂L/∂q̇ = ctl::hessian(L, qdot) q̈ since L depends on q̇ only (2-8)");
}

}  // namespace ex02
