#pragma once
// 演習2「運動方程式をたてる」 in C++: the item functions, shared by the skeleton
// (exercises/ex02.cpp) and the reference solution (solutions/ex02.cpp).
//
// The pendulum: a mass m on a massless rod of length l hanging from the ceiling, gravity g.
// Coordinate (the lecture leaves the choice free; the grader needs one): θ is the angle of the
// rod from the downward vertical, counterclockwise positive, so θ = 0 is the rest position.
#include <Eigen/Core>

namespace ex02 {

struct Pendulum {
  double m = 1.0, l = 1.0, g = 9.81;
};

// 1 ① Newton: θ̈ at (θ, θ̇) from the forces on the mass (tangential component of gravity).
double item1_newton(const Pendulum& p, double theta, double theta_dot);
// 1 ② Lagrange: θ̈ at (θ, θ̇) from L = T - U (2-11) and Lagrange's equation (2-8).
double item2_lagrange(const Pendulum& p, double theta, double theta_dot);

// 2-1: d/dt of t², eᵗ, log t, 1/(t + 1), sin t and ½ m v(t)² at t (t > 0), with v(t) the
// polynomial v (descending coefficients).
struct Derivatives {
  double t_squared = 0, exp = 0, log = 0, inverse = 0, sin = 0, kinetic = 0;
};
Derivatives item3_derivatives(double t, double m, const Eigen::VectorXd& v);

// 2-2: L = ½ m (ẋ + ẏ)² along the motion x(t), y(t) (polynomials, descending coefficients):
// the partial derivatives (∂L/∂ẋ, ∂L/∂ẏ) at time t, and their time derivatives d/dt ∂L/∂ẋ,
// d/dt ∂L/∂ẏ at t.
struct LagrangianPartials {
  Eigen::Vector2d dL_dqdot = Eigen::Vector2d::Zero();       // (∂L/∂ẋ, ∂L/∂ẏ)
  Eigen::Vector2d ddt_dL_dqdot = Eigen::Vector2d::Zero();   // (d/dt ∂L/∂ẋ, d/dt ∂L/∂ẏ)
};
LagrangianPartials item4_lagrangian_partials(double m, const Eigen::VectorXd& x, const Eigen::VectorXd& y, double t);

}  // namespace ex02
