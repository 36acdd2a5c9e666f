#pragma once
// A two-link planar arm moving in the vertical plane, the robot arm of 10-3 (10-8), as a
// Lagrangian (2-18). Joint angles q = (q₁, q₂): link 1 from the horizontal, link 2 relative to
// link 1 [rad]; joint torques τ = u [N m]. Link i has mass mᵢ at distance lcᵢ from its joint and
// inertia Iᵢ about its center of mass; an optional payload (point mass) sits at the tip of link 2;
// viscous joint friction V = diag(v₁, v₂) enters through D = ½ q̇ᵀVq̇ (2-19).
#include <ctl/mechanics.hpp>

#include <cmath>

namespace two_link_arm {

struct Parameters {
  double m1 = 1.0, m2 = 0.8;      // link masses [kg]
  double l1 = 0.5, l2 = 0.4;      // link lengths [m]
  double lc1 = 0.25, lc2 = 0.2;   // joint to center of mass [m]
  double I1 = 0.02, I2 = 0.01;    // inertias about the centers of mass [kg m²]
  double v1 = 0.05, v2 = 0.03;    // viscous friction [N m s/rad]
  double payload = 0.0;           // point mass at the tip of link 2 [kg]
  double gravity = 9.81;          // [m/s²]
};

// L = T − U: the kinetic energy of both links (translation of the centers of mass and rotation)
// and of the payload, minus their potential energy.
struct Lagrangian {
  Parameters p;
  template <class V>
  typename V::Scalar operator()(const V& q, const V& qd) const {
    using std::cos;
    using std::sin;
    const auto a1 = q[0], a12 = q[0] + q[1];
    const auto w1 = qd[0], w12 = qd[0] + qd[1];
    // velocities of the center of mass of link 2 and of the tip
    const auto x2d = -p.l1 * sin(a1) * w1 - p.lc2 * sin(a12) * w12, y2d = p.l1 * cos(a1) * w1 + p.lc2 * cos(a12) * w12;
    const auto xtd = -p.l1 * sin(a1) * w1 - p.l2 * sin(a12) * w12, ytd = p.l1 * cos(a1) * w1 + p.l2 * cos(a12) * w12;
    const auto T = 0.5 * (p.m1 * p.lc1 * p.lc1 + p.I1) * w1 * w1 + 0.5 * p.m2 * (x2d * x2d + y2d * y2d) +
                   0.5 * p.I2 * w12 * w12 + 0.5 * p.payload * (xtd * xtd + ytd * ytd);
    const auto U = p.gravity * (p.m1 * p.lc1 * sin(a1) + p.m2 * (p.l1 * sin(a1) + p.lc2 * sin(a12)) +
                                p.payload * (p.l1 * sin(a1) + p.l2 * sin(a12)));
    return T - U;
  }
};

// D = ½ (v₁ q̇₁² + v₂ q̇₂²): the V q̇ of (10-8).
struct Friction {
  double v1, v2;
  template <class V>
  typename V::Scalar operator()(const V&, const V& qd) const { return 0.5 * v1 * qd[0] * qd[0] + 0.5 * v2 * qd[1] * qd[1]; }
};

// F = τ: the joint motors act directly on the joint coordinates (the unit input matrix of (10-8)).
struct Torques {
  template <class V, class U>
  ctl::MechVector<typename V::Scalar> operator()(const V& q, const V&, const U& u) const {
    auto f = ctl::zero_like(q);
    f[0] = u[0];
    f[1] = u[1];
    return f;
  }
};

inline auto model(const Parameters& p = {}) {
  return ctl::lagrangian_system(2, 2, Lagrangian{p}, Torques{}, Friction{p.v1, p.v2});
}

}  // namespace two_link_arm
