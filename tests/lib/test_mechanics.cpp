// Lagrange's equations by automatic differentiation (2-18) against equations derived by hand
// with Newton's law (the cart-pole's in tests/support/cart_pole_newton): the falling mass (2-20)-(2-26), the pendulum of 演習2, the spring-mass-damper
// (3-1), the cart-pole and a two-link planar arm in the form (10-8).
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Cholesky>
#include <random>

#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/mechanics.hpp"
#include "ctl/ode.hpp"
#include "cart_pole.hpp"
#include "cart_pole_newton.hpp"
#include "expect_error.hpp"
#include "two_link_arm.hpp"

namespace {

using Eigen::Matrix2d;
using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::VectorXd;

constexpr double g0 = 9.81;

using ctl::vec;

// u acts as the generalized force on coordinate 0.
auto force_on_first = [](const auto& q, const auto&, const auto& u) {
  auto f = ctl::zero_like(q);
  f[0] = u[0];
  return f;
};

TEST(Mechanics, FallingMassGivesNewtonsLaw_2_25) {
  const double m = 2.0;
  auto L = [m](const auto& q, const auto& qd) { return 0.5 * m * qd[0] * qd[0] - m * g0 * q[0]; };  // (2-22)
  auto body = ctl::lagrangian_system(1, 1, L, force_on_first);
  const VectorXd x = vec({3.0}), xd = vec({-1.5}), F = vec({5.0});
  EXPECT_NEAR(body.mass_matrix(x, xd)(0, 0), m, 1e-15);  // (2-23): d/dt ∂L/∂ẋ = m ẍ
  EXPECT_NEAR(body.bias(x, xd)[0], m * g0, 1e-14);      // (2-24): −∂L/∂x = m g
  EXPECT_NEAR(body.accelerations(x, xd, F)[0], -g0 + F[0] / m, 1e-14);  // (2-26)
  EXPECT_NEAR(body.energy(x, xd), 0.5 * m * xd[0] * xd[0] + m * g0 * x[0], 1e-13);  // T + U
}

TEST(Mechanics, PendulumOfExercise2LagrangeEqualsNewton) {
  // θ from the downward vertical; Newton along the tangent: m l θ̈ = −m g sin θ.
  const double m = 0.5, l = 0.8;
  auto L = [m, l](const auto& q, const auto& qd) {
    using std::cos;
    return 0.5 * m * l * l * qd[0] * qd[0] + m * g0 * l * cos(q[0]);
  };
  auto pendulum = ctl::lagrangian_system(1, 0, L);
  for (double th : {-2.0, -0.3, 0.0, 0.7, 3.0}) {
    const VectorXd q = vec({th}), qd = vec({0.4});
    EXPECT_NEAR(pendulum.accelerations(q, qd, VectorXd(0))[0], -g0 / l * std::sin(th), 1e-13) << th;
    EXPECT_NEAR(pendulum.mass_matrix(q, qd)(0, 0), m * l * l, 1e-15);
  }
  // The same pendulum in Cartesian terms, x = l sin θ, y = −l cos θ: T = ½ m (ẋ² + ẏ²), U = m g y.
  auto cartesian = ctl::lagrangian_system(1, 0, [m, l](const auto& q, const auto& qd) {
    using std::cos;
    using std::sin;
    const auto xd = l * cos(q[0]) * qd[0], yd = l * sin(q[0]) * qd[0];
    return 0.5 * m * (xd * xd + yd * yd) - m * g0 * (-l * cos(q[0]));
  });
  const VectorXd q = vec({1.1}), qd = vec({-0.9});
  EXPECT_NEAR(cartesian.accelerations(q, qd, VectorXd(0))[0], pendulum.accelerations(q, qd, VectorXd(0))[0], 1e-13);
  // Linearised about the hanging equilibrium: θ̈ = −(g/l) θ.
  // (A system without inputs has Jacobians but no StateSpace: ss() needs an input.)
  const ctl::Jacobians lin = pendulum.jacobians(vec({0.0, 0.0}), VectorXd(0));
  Matrix2d A;
  A << 0, 1, -g0 / l, 0;
  EXPECT_TRUE(lin.A.isApprox(A, 1e-14));
  EXPECT_EQ(lin.B.cols(), 0);
  EXPECT_THROW(pendulum.linearize(vec({0.0, 0.0}), VectorXd(0)), ctl::DimensionError);
}

TEST(Mechanics, SpringMassDamper_3_1) {
  const double m = 1.5, c = 0.4, k = 6.0;
  auto L = [m, k](const auto& q, const auto& qd) { return 0.5 * m * qd[0] * qd[0] - 0.5 * k * q[0] * q[0]; };
  auto D = [c](const auto&, const auto& qd) { return 0.5 * c * qd[0] * qd[0]; };  // (2-19)
  auto smd = ctl::lagrangian_system(1, 1, L, force_on_first, D);
  const VectorXd y = vec({0.3}), yd = vec({-2.0}), u = vec({1.2});
  EXPECT_NEAR(smd.accelerations(y, yd, u)[0], (u[0] - c * yd[0] - k * y[0]) / m, 1e-14);  // (3-1)
  const ctl::StateSpace lin = smd.linearize(vec({0.0, 0.0}), vec({0.0}));
  Matrix2d A;
  A << 0, 1, -k / m, -c / m;
  EXPECT_TRUE(lin.A.isApprox(A, 1e-14));
  EXPECT_TRUE(lin.B.isApprox(Vector2d(0, 1 / m), 1e-14));
  EXPECT_TRUE(lin.C.isIdentity());
}

TEST(Mechanics, CartPoleMatchesNewtonAtRandomStates) {
  const cart_pole::Parameters p;
  const auto model = cart_pole::model(p);
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-5.0, 5.0), force(-20.0, 20.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector2d q(rate(rng), angle(rng)), qd(rate(rng), rate(rng));
    const double u = force(rng);
    const VectorXd a = model.accelerations(q, qd, vec({u}));
    EXPECT_LT((a - ctl_test::cart_pole_newton({p.cart_mass, p.pole_mass, p.length, p.friction, p.gravity}, q, qd, u)).norm(), 1e-12 * (1 + a.norm())) << trial;
  }
}

TEST(Mechanics, CartPoleLinearisationAtTheUprightEquilibrium) {
  const cart_pole::Parameters p;
  const auto model = cart_pole::model(p);
  const ctl::StateSpace lin = model.linearize(VectorXd::Zero(4), vec({0.0}));
  // Small θ: M p̈ = u − b ṗ − m g θ,  M l θ̈ = (M + m) g θ − u + b ṗ.
  const double M = p.cart_mass, m = p.pole_mass, l = p.length, b = p.friction;
  MatrixXd A = MatrixXd::Zero(4, 4);
  A(0, 2) = A(1, 3) = 1;
  A(2, 1) = -m * g0 / M;
  A(2, 2) = -b / M;
  A(3, 1) = (M + m) * g0 / (M * l);
  A(3, 2) = b / (M * l);
  VectorXd B = vec({0, 0, 1 / M, -1 / (M * l)});
  EXPECT_LT((lin.A - A).norm(), 1e-13);
  EXPECT_LT((lin.B - B).norm(), 1e-13);
}

TEST(Mechanics, JacobiansAwayFromEquilibriumMatchCentralDifferences) {
  const auto model = cart_pole::model();
  const VectorXd x = vec({0.3, 2.1, -1.0, 3.0}), u = vec({4.0});
  const ctl::Jacobians J = model.jacobians(x, u);
  const double h = 1e-6;
  for (int j = 0; j < 5; ++j) {
    VectorXd xp = x, xm = x, up = u, um = u;
    if (j < 4) { xp[j] += h; xm[j] -= h; } else { up[0] += h; um[0] -= h; }
    const VectorXd fd = (model.derivative(xp, up) - model.derivative(xm, um)) / (2 * h);
    const VectorXd ad = j < 4 ? VectorXd(J.A.col(j)) : VectorXd(J.B.col(0));
    EXPECT_LT((fd - ad).norm(), 1e-7 * (1 + ad.norm())) << "column " << j;
  }
}

TEST(Mechanics, EnergyIsConservedWithoutDissipationAndForces) {
  const cart_pole::Parameters p;
  const auto model = ctl::lagrangian_system(2, 1, cart_pole::Lagrangian{p});  // D = 0, F = 0
  const VectorXd x0 = vec({0.0, 2.5, 0.5, -1.0});
  ctl::OdeOptions opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-12;
  const ctl::Trajectory tr = ctl::dopri45(
      [&](double, const VectorXd& x) { return model.derivative(x, vec({0.0})); }, x0, 0.0, 10.0, opt);
  const double E0 = model.energy(x0.head(2), x0.tail(2));
  double drift = 0;
  for (Eigen::Index k = 0; k < tr.t.size(); ++k) {
    const VectorXd x = tr.x.row(k).transpose();
    drift = std::max(drift, std::abs(model.energy(x.head(2), x.tail(2)) - E0));
  }
  EXPECT_LT(drift, 1e-8 * std::abs(E0));
  // T + U of the closed form agrees with q̇ᵀ∂L/∂q̇ − L (2-15)-(2-17).
  const double m = p.pole_mass, l = p.length;
  const double T = 0.5 * (p.cart_mass + m) * 0.25 + m * l * std::cos(2.5) * 0.5 * -1.0 + 0.5 * m * l * l;
  EXPECT_NEAR(E0, T + m * g0 * l * std::cos(2.5), 1e-14);
}

// The two-link arm of chapter 10 (chapters/two_link_arm.hpp) against the textbook M(q), h(q, q̇),
// g(q) of (10-8), derived by hand (Spong, Robot Modeling and Control, 7.4.2), payload included.
TEST(Mechanics, TwoLinkArmHasTheFormOf_10_8) {
  two_link_arm::Parameters p;
  p.payload = 0.3;
  const auto arm = two_link_arm::model(p);
  // The payload at the tip adds mass at distance l2: link 2's mass and first moment change.
  const double m2 = p.m2 + p.payload, lc2 = (p.m2 * p.lc2 + p.payload * p.l2) / m2;
  const double I2 = p.I2 + p.m2 * p.lc2 * p.lc2 + p.payload * p.l2 * p.l2 - m2 * lc2 * lc2;
  const double m1 = p.m1, l1 = p.l1, lc1 = p.lc1, I1 = p.I1;
  const Vector2d q(0.4, -1.2), qd(1.5, -0.7);
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  Matrix2d M;
  M(0, 0) = m1 * lc1 * lc1 + I1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I2;
  M(0, 1) = M(1, 0) = m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2;
  M(1, 1) = m2 * lc2 * lc2 + I2;
  const Vector2d h(-m2 * l1 * lc2 * s2 * (2 * qd[0] * qd[1] + qd[1] * qd[1]), m2 * l1 * lc2 * s2 * qd[0] * qd[0]);
  const Vector2d g((m1 * lc1 + m2 * l1) * g0 * std::cos(q[0]) + m2 * lc2 * g0 * std::cos(q[0] + q[1]),
                   m2 * lc2 * g0 * std::cos(q[0] + q[1]));
  const Vector2d Vqd(p.v1 * qd[0], p.v2 * qd[1]);
  EXPECT_LT((arm.mass_matrix(q, qd) - M).norm(), 1e-14);
  EXPECT_LT((arm.bias(q, qd) - (h + Vqd + g)).norm(), 1e-13);
  const Vector2d tau(1.0, -0.5);
  EXPECT_LT((arm.accelerations(q, qd, tau) - M.ldlt().solve(tau - h - Vqd - g)).norm(), 1e-12);
}

TEST(Mechanics, BadInputGetsClearErrors) {
  auto L = [](const auto& q, const auto& qd) { return 0.5 * qd[0] * qd[0] - 0.5 * q[0] * q[0]; };
  auto osc = ctl::lagrangian_system(1, 1, L, force_on_first);
  EXPECT_THROW(osc.accelerations(vec({1, 2}), vec({0}), vec({0})), ctl::DimensionError);
  EXPECT_THROW(osc.accelerations(vec({1}), vec({0}), VectorXd(0)), ctl::DimensionError);
  EXPECT_THROW(osc.accelerations(vec({NAN}), vec({0}), vec({0})), ctl::ValueError);
  EXPECT_THROW(ctl::lagrangian_system(0, 0, L), ctl::ValueError);
  EXPECT_THROW(ctl::lagrangian_system(ctl::kMaxDof + 1, 0, L), ctl::ValueError);
  // The spring pulls: not an equilibrium.
  EXPECT_THROW_MESSAGE(osc.linearize(vec({1.0, 0.0}), vec({0.0})), ctl::ValueError, "linearize: (x0, u0)");
  auto negative = ctl::lagrangian_system(1, 0, [](const auto&, const auto& qd) { return -0.5 * qd[0] * qd[0]; });
  EXPECT_THROW_MESSAGE(negative.accelerations(vec({0}), vec({0}), VectorXd(0)), ctl::ValueError,
                       "not positive definite");
  auto wrong_forces = ctl::lagrangian_system(1, 1, L, [](const auto& q, const auto&, const auto&) {
    return ctl::MechVector<typename std::decay_t<decltype(q)>::Scalar>::Zero(3);
  });
  EXPECT_THROW(wrong_forces.accelerations(vec({0}), vec({0}), vec({0})), ctl::DimensionError);
}

}  // namespace

namespace {

// The templated state derivative (for optimizers) agrees with derivative() and differentiates
// to jacobians().
TEST(Mechanics, StateDerivativeForDualNumbers) {
  const auto model = cart_pole::model();
  const VectorXd x = vec({0.3, 2.1, -1.0, 3.0}), u = vec({4.0});
  EXPECT_LT((model.state_derivative(x, u) - model.derivative(x, u)).norm(), 1e-15);
  const Eigen::VectorXd xu = (VectorXd(5) << x, u).finished();
  const MatrixXd J = ctl::jacobian(
      [&](const auto& z) { return model.state_derivative(z.head(4), z.tail(1)); }, xu);
  const ctl::Jacobians ref = model.jacobians(x, u);
  EXPECT_LT((J.leftCols(4) - ref.A).norm(), 1e-13);
  EXPECT_LT((J.rightCols(1) - ref.B).norm(), 1e-13);
  EXPECT_THROW(model.state_derivative(vec({1, 2}), u), ctl::DimensionError);
}

}  // namespace
