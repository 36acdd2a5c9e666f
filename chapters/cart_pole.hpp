#pragma once
// The cart-pole (inverted pendulum on a cart) of the capstone, as a Lagrangian (2-18): a cart of
// mass M on a rail pushed by the force u, with viscous friction b, carrying a pole modelled as a
// point mass m at distance l from the pivot. Coordinates q = (p, θ): cart position [m] and pole
// angle from the upright [rad], positive when the pole leans toward +p.
//
//   T = ½ (M + m) ṗ² + m l cos θ ṗ θ̇ + ½ m l² θ̇²,   U = m g l cos θ,   D = ½ b ṗ²,   F = (u, 0).
#include <ctl/collocation.hpp>
#include <ctl/mechanics.hpp>

#include <cmath>
#include <limits>

namespace cart_pole {

struct Parameters {
  double cart_mass = 1.0;   // M [kg]
  double pole_mass = 0.2;   // m [kg]
  double length = 0.5;      // l [m], pivot to the pole's mass
  double friction = 0.1;    // b [N s/m], cart on the rail
  double gravity = 9.81;    // g [m/s²]
};

// L = T − U, written once for any scalar (doubles and the library's dual numbers).
struct Lagrangian {
  Parameters p;
  template <class V>
  typename V::Scalar operator()(const V& q, const V& qd) const {
    using std::cos;
    const auto T = 0.5 * (p.cart_mass + p.pole_mass) * qd[0] * qd[0] +
                   p.pole_mass * p.length * cos(q[1]) * qd[0] * qd[1] +
                   0.5 * p.pole_mass * p.length * p.length * qd[1] * qd[1];
    const auto U = p.pole_mass * p.gravity * p.length * cos(q[1]);
    return T - U;
  }
};

// D = ½ b ṗ² (2-19).
struct Friction {
  double b;
  template <class V>
  typename V::Scalar operator()(const V&, const V& qd) const { return 0.5 * b * qd[0] * qd[0]; }
};

// F = (u, 0): the motor pushes the cart; nothing acts directly on the pole.
struct Push {
  template <class V, class U>
  ctl::MechVector<typename V::Scalar> operator()(const V& q, const V&, const U& u) const {
    auto f = ctl::zero_like(q);
    f[0] = u[0];
    return f;
  }
};

inline auto model(const Parameters& p = {}) {
  return ctl::lagrangian_system(2, 1, Lagrangian{p}, Push{}, Friction{p.friction});
}

// The swing-up as an optimal-control problem: from hanging at rest, x(0) = (0, π, 0, 0), to
// upright at rest at the origin, x(T) = 0, minimizing the effort ∫u² dt, with |u| <= force_limit
// and the cart on its rail |p| <= rail; Hermite-Simpson collocation on N intervals, Ipopt
// (collocation.hpp), the dynamics straight from the Lagrangian (state_derivative).
struct SwingUp {
  double T = 2.5;            // final time [s] (fixed)
  int N = 50;                // collocation intervals
  double force_limit = 10.0; // [N]
  double rail = 1.5;         // [m]
};

inline ctl::OcpResult swing_up(const Parameters& p, const SwingUp& s) {
  const auto plant = model(p);
  const double pi = std::acos(-1.0), inf = std::numeric_limits<double>::infinity();
  ctl::OcpProblem ocp;
  ocp.x0 = (Eigen::VectorXd(4) << 0.0, pi, 0.0, 0.0).finished();
  ocp.nu = 1;
  ocp.xf_lower = ocp.xf_upper = Eigen::VectorXd::Zero(4);
  ocp.x_lower = (Eigen::VectorXd(4) << -s.rail, -inf, -inf, -inf).finished();
  ocp.x_upper = (Eigen::VectorXd(4) << s.rail, inf, inf, inf).finished();
  ocp.u_lower = Eigen::VectorXd::Constant(1, -s.force_limit);
  ocp.u_upper = Eigen::VectorXd::Constant(1, s.force_limit);
  ocp.T = s.T;
  ocp.N = s.N;
  ocp.method = ctl::Collocation::hermite_simpson;
  return ctl::solve_ocp(
      ocp, [plant](const auto& x, const auto& u) { return plant.state_derivative(x, u); },
      [](const auto&, const auto& u) { return u[0] * u[0]; });
}

}  // namespace cart_pole
