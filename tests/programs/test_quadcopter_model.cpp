// The quadcopter's model pieces (chapters/quadcopter): the attitude conversions (8)-(11) round trip
// over random attitudes with every DCM → quaternion branch forced, the quaternion rates (7) agree
// with Ė = -[ω×]E, the mixer and its inverse, the closed-form linearization against the numerical
// Jacobian, the hover equilibrium, and the free rigid body's energy and angular momentum.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "attitude.hpp"
#include "design.hpp"
#include "linearization.hpp"
#include "model.hpp"
#include "parameters.hpp"
#include "simulation.hpp"

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using quad::Quaternion;

Quaternion random_quaternion(std::mt19937& gen) {
  std::normal_distribution<double> n;
  Quaternion q(n(gen), n(gen), n(gen), n(gen));
  return q.normalized();
}

// q and -q are the same attitude.
double quaternion_distance(const Quaternion& a, const Quaternion& b) { return std::min((a - b).norm(), (a + b).norm()); }

TEST(QuadAttitude, DcmOfQuaternionIsARotation) {
  std::mt19937 gen(1);
  for (int k = 0; k < 200; ++k) {
    const Matrix3d E = quad::dcm_from_quaternion(random_quaternion(gen));
    EXPECT_LT((E * E.transpose() - Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(E.determinant(), 1.0, 1e-14);
  }
}

// Each branch of (11) on attitudes whose k-th component is the largest (the rule selects it), and
// every branch forced on attitudes where its component is not small.
TEST(QuadAttitude, QuaternionFromDcmEveryBranch) {
  std::mt19937 gen(2);
  int selected[4] = {0, 0, 0, 0};
  for (int k = 0; k < 4000; ++k) {
    const Quaternion q = random_quaternion(gen);
    const Matrix3d E = quad::dcm_from_quaternion(q);
    int chosen = -1;
    const Quaternion back = quad::quaternion_from_dcm(E, &chosen);
    Eigen::Index largest = 0;
    q.cwiseAbs().maxCoeff(&largest);
    EXPECT_EQ(chosen, largest);
    ++selected[chosen];
    EXPECT_LT(quaternion_distance(back, q), 1e-12);
    for (int b = 0; b < 4; ++b) {
      if (std::abs(q(b)) > 0.2) {
        EXPECT_LT(quaternion_distance(quad::quaternion_from_dcm_branch(E, b), q), 1e-12) << "branch " << b;
      }
    }
  }
  for (int b = 0; b < 4; ++b) EXPECT_GT(selected[b], 500) << "branch " << b;
  EXPECT_THROW(quad::quaternion_from_dcm_branch(Matrix3d::Identity(), 4), ctl::ValueError);
}

// The text's table (11) as printed fails: its q1 branch has q4 = (E23 + E32)/4q1.
TEST(QuadAttitude, PrintedBranchQ1IsWrong) {
  const Quaternion q = Quaternion(0.7, 0.1, 0.2, 0.3).normalized();
  const Matrix3d E = quad::dcm_from_quaternion(q);
  const double q1 = 0.5 * std::sqrt(1 + E(0, 0) - E(1, 1) - E(2, 2));
  EXPECT_NEAR(q1, q(0), 1e-14);
  EXPECT_GT(std::abs((E(1, 2) + E(2, 1)) / (4 * q1) - q(3)), 0.1);
  EXPECT_NEAR((E(1, 2) - E(2, 1)) / (4 * q1), q(3), 1e-14);
}

TEST(QuadAttitude, EulerRoundTripAndBothVelocityForms) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> phi(-3.1, 3.1), theta(-1.5, 1.5), c(-2, 2);
  for (int k = 0; k < 500; ++k) {
    const Vector3d e(phi(gen), theta(gen), phi(gen));
    const Matrix3d E = quad::dcm_from_euler(e);
    EXPECT_LT((quad::euler_from_dcm(E) - e).norm(), 1e-10);
    const Quaternion q = quad::quaternion_from_euler(e);
    EXPECT_LT((quad::dcm_from_quaternion(q) - E).norm(), 1e-13);
    const Vector3d uvw(c(gen), c(gen), c(gen));
    EXPECT_LT((quad::inertial_velocity(e, uvw) - quad::inertial_velocity(q, uvw)).norm(), 1e-13);
  }
}

// (7) and (6) describe the same motion as Ė = -[ω×]E (E maps inertial to body axes).
TEST(QuadAttitude, RatesAgreeWithTheDcmKinematics) {
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> c(-2, 2);
  for (int k = 0; k < 100; ++k) {
    const Quaternion q = random_quaternion(gen);
    const Vector3d w(c(gen), c(gen), c(gen));
    Matrix3d W;
    W << 0, -w(2), w(1), w(2), 0, -w(0), -w(1), w(0), 0;
    const double h = 1e-6;
    const Matrix3d dE = (quad::dcm_from_quaternion(q + h * quad::quaternion_rates(q, w)) -
                         quad::dcm_from_quaternion(q - h * quad::quaternion_rates(q, w))) / (2 * h);
    const Matrix3d E = quad::dcm_from_quaternion(q);
    EXPECT_LT((dE + W * E).norm(), 1e-8);
    const Vector3d e = quad::euler_from_dcm(E);
    const Vector3d de = (quad::euler_from_dcm(quad::dcm_from_quaternion(q + h * quad::quaternion_rates(q, w))) -
                         quad::euler_from_dcm(quad::dcm_from_quaternion(q - h * quad::quaternion_rates(q, w)))) / (2 * h);
    if (std::abs(std::cos(e(1))) > 0.2) {
      EXPECT_LT((de - quad::euler_rates(e, w)).norm(), 1e-6);
    }
  }
}

TEST(QuadMixer, InverseOfTheControls) {
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> c(-3, 3);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector4d d(c(gen), c(gen), c(gen), c(gen));
    EXPECT_LT((quad::controls_from_voltages(quad::mix(d)) - d).norm(), 1e-14);
    EXPECT_LT((quad::mix(quad::controls_from_voltages(d)) - d).norm(), 1e-14);
  }
  // A pure pitch command raises the rear motors and lowers the front ones (各舵面から各モータ入力算出).
  const quad::Voltages e = quad::mix(Eigen::Vector4d(0, 0, 1, 0));
  EXPECT_DOUBLE_EQ(e(0), -0.25);
  EXPECT_DOUBLE_EQ(e(1), -0.25);
  EXPECT_DOUBLE_EQ(e(2), 0.25);
  EXPECT_DOUBLE_EQ(e(3), 0.25);
}

TEST(QuadModel, HoverIsAnEquilibrium) {
  const quad::Parameters p = quad::make_parameters();
  const quad::Hover h = quad::hover(p);
  const quad::State dx = quad::derivative(p, quad::hover_state(p), quad::Voltages::Constant(h.e0));
  EXPECT_LT(dx.norm(), 1e-9);
  // Balance: 4 C_T ω0² = m g.
  EXPECT_NEAR(4 * p.CT * h.omega0 * h.omega0, p.mass() * p.g, 1e-12);
}

TEST(QuadModel, ClosedFormLinearisationMatchesTheJacobian) {
  const quad::Parameters p = quad::make_parameters();
  const quad::Linear a = quad::lecture_linear_model(p), b = quad::numerical_linear_model(p);
  EXPECT_LT((a.A - b.A).cwiseAbs().maxCoeff(), 1e-6 * a.A.cwiseAbs().maxCoeff());
  EXPECT_LT((a.B - b.B).cwiseAbs().maxCoeff(), 1e-6 * a.B.cwiseAbs().maxCoeff());
  // The transfer function q/δe from the linear model: Kq/(s(τs + 1)) at a test frequency.
  const quad::Gains k = quad::gains(p);
  const double motor_pole = -a.A(12, 12), motor_gain = a.B(12, 0);
  EXPECT_NEAR(1 / motor_pole, k.tau, 1e-15);
  // Δq̇ = (lC_Tω0/Iy)·(ΣΔω signs) and Δω = motor_gain/(s + pole) Δe; δe = 4 Δe_RR-equivalent share.
  EXPECT_NEAR(a.A(4, 14) * motor_gain / motor_pole, k.Kq, 1e-12 * k.Kq);
}

// The free rigid body (no gravity, no rotors): kinetic energy and the inertial angular momentum
// Eᵀ I ω are conserved by the RK4 integration of (5) and (7).
TEST(QuadModel, FreeRigidBodyConservesEnergyAndMomentum) {
  quad::Parameters p = quad::make_parameters();
  p.g = 0.0;
  p.CT = p.CQ = 0.0;
  quad::State x = quad::State::Zero();
  x(quad::iq4) = 1.0;
  x.segment<3>(quad::ip) << 3.0, -1.0, 2.0;
  const Vector3d I(p.inertia.x, p.inertia.y, p.inertia.z);
  auto energy = [&](const quad::State& s) { return 0.5 * (I.array() * s.segment<3>(quad::ip).array().square()).sum(); };
  auto momentum = [&](const quad::State& s) {
    return Vector3d(quad::dcm_from_quaternion(s.segment<4>(quad::iq1)).transpose() * (I.asDiagonal() * s.segment<3>(quad::ip)));
  };
  const double E0 = energy(x);
  const Vector3d H0 = momentum(x);
  for (int k = 0; k < 5000; ++k) x = quad::rk4_step(p, x, quad::Voltages::Zero(), 1e-3);
  EXPECT_LT(std::abs(energy(x) - E0) / E0, 1e-8);
  EXPECT_LT((momentum(x) - H0).norm() / H0.norm(), 1e-7);
  EXPECT_NEAR(x.segment<4>(quad::iq1).norm(), 1.0, 1e-8);
}

TEST(QuadModel, InertiasOfTheParts) {
  const quad::Parameters p = quad::make_parameters();
  const quad::PartInertias I = quad::part_inertias(p);
  const quad::PrintedInertias pr;
  EXPECT_NEAR(I.motor.x, pr.motor.x, 0.005e-6);
  EXPECT_NEAR(I.motor.z, pr.motor.z, 0.005e-6);
  EXPECT_NEAR(I.battery.x, pr.battery.x, 0.005e-5);
  EXPECT_NEAR(I.battery.y, pr.battery.y, 0.005e-4);
  EXPECT_NEAR(I.battery.z, 5.42e-4, 0.005e-4);  // printed 5.24e-4 (digits swapped)
  // Centre of gravity at the origin.
  const quad::Heights h = quad::part_heights(p);
  EXPECT_NEAR(4 * p.motor_mass * h.motor + p.frame_mass * h.frame + 4 * p.leg_mass * h.leg + p.battery_mass * h.battery, 0.0, 1e-15);
  // Thin-plate frame: perpendicular-axis theorem.
  const quad::PartInertias c = quad::part_inertias(p, quad::InertiaModel::consistent);
  EXPECT_NEAR(c.frame.x + c.frame.y, c.frame.z, 1e-15);
  EXPECT_DOUBLE_EQ(c.frame.z, I.frame.z);
}

TEST(QuadDesign, PidFormsAgree) {
  quad::DiscretePid a({3.8, 10.0, 0.011}, 0.002, quad::PidForm::positional), b({3.8, 10.0, 0.011}, 0.002, quad::PidForm::incremental);
  std::mt19937 gen(6);
  std::normal_distribution<double> n;
  for (int k = 0; k < 1000; ++k) {
    const double e = n(gen);
    EXPECT_NEAR(a.update(e), b.update(e), 1e-9);
  }
}

// PI optimal line: at the closed-form point the PM curve for that Ti peaks (neighbouring gains give less).
TEST(QuadDesign, PiOptimalPointIsThePeak) {
  const double Kq = 9.1, tau = 0.0193;
  for (double pm : {30.0, 45.0, 60.0}) {
    const quad::PiDesign d = quad::pi_optimal(Kq, tau, pm);
    const quad::LoopFigures at = quad::loop_figures(quad::pi_loop(Kq, tau, d.Kp, d.Ti));
    EXPECT_NEAR(at.pm_deg, pm, 1e-8);
    EXPECT_NEAR(at.wc, d.wc, 1e-8 * d.wc);
    for (double f : {0.9, 1.1}) EXPECT_LT(quad::loop_figures(quad::pi_loop(Kq, tau, f * d.Kp, d.Ti)).pm_deg, pm);
    const quad::PiIpopt ip = quad::pi_optimal_ipopt(Kq, tau, pm);
    EXPECT_NEAR(ip.design.Ti, d.Ti, 1e-5 * d.Ti);
    EXPECT_NEAR(ip.design.wc, d.wc, 1e-4 * d.wc);
  }
}

TEST(QuadDesign, PidClosedFormMatchesTheGeneralRecipe) {
  const double Kq = 9.1, tau = 0.0193;
  for (double Ti : {0.001, 0.05, 0.1, 1.0}) {
    const quad::PidDesign a = quad::pid_closed_form(Kq, tau, 60, 30, Ti);
    const quad::PidDesign b = quad::pid_from_plant(quad::rate_plant(Kq, tau), 60, 30, Ti);
    EXPECT_NEAR(a.Kqp, b.Kqp, 1e-12 * a.Kqp);
    EXPECT_NEAR(a.Td, b.Td, 1e-12 * std::abs(a.Td));
    const quad::LoopFigures lf = quad::loop_figures(quad::pid_loop(Kq, tau, a.Kqp, a.Ti, a.Td));
    EXPECT_NEAR(lf.pm_deg, 60, 1e-7);
  }
}

}  // namespace
