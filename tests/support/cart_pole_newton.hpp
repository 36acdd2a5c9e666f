#pragma once
// The cart-pole's equations of motion derived by hand with Newton's law (free bodies of cart and
// pole, the pivot reaction eliminated), an independent truth for the Lagrangian model of
// chapters/cart_pole.hpp and for trajectories the capstone prints:
//   (M + m) p̈ + m l cos θ θ̈ − m l sin θ θ̇² + b ṗ = u
//   m l cos θ p̈ + m l² θ̈ − m g l sin θ = 0
// with cart mass M, pole point mass m at distance l, friction b, θ from the upright.
#include <Eigen/Core>

namespace ctl_test {

struct CartPoleData {
  double cart_mass, pole_mass, length, friction, gravity = 9.81;
};

// (p̈, θ̈) at q = (p, θ), q̇ = (ṗ, θ̇) under the force u.
Eigen::Vector2d cart_pole_newton(const CartPoleData& c, const Eigen::Vector2d& q, const Eigen::Vector2d& qd, double u);

}  // namespace ctl_test
