#pragma once
// The nonlinear quadcopter: four motor + propeller systems (1)-(3), each with its own speed
// state, and the rigid body in body axes, translation (4) and rotation (5), attitude by the
// quaternion (7), position by (13).
//
// Sign convention (the lecture's): thrust acts along -z in (4) (推力 ※下向き正 with z down), but
// the roll and pitch moments (5) are written as if it acted along +z:
//   Ix ṗ + (Iz - Iy) q r = ½ l (T_FR + T_RR - T_FL - T_RL),
//   Iy q̇ + (Ix - Iz) r p = ½ l (T_RR + T_RL - T_FR - T_FL),
//   Iz ṙ + (Iy - Ix) p q = Q_FR + Q_RL - Q_FL - Q_RR.
// The mixer and the designs of the lecture follow (5) as printed, and so does this model.
#include <Eigen/Dense>

#include "parameters.hpp"

namespace quad {

// x = (u, v, w, p, q, r, q1, q2, q3, q4, X, Y, Z, ω_FR, ω_FL, ω_RR, ω_RL).
constexpr int kStates = 17;
using State = Eigen::Matrix<double, kStates, 1>;
// Motor voltages in the order FR, FL, RR, RL.
using Voltages = Eigen::Vector4d;
enum Index { iu = 0, iv, iw, ip, iq, ir, iq1, iq2, iq3, iq4, iX, iY, iZ, iFR, iFL, iRR, iRL };

// (1): thrust T = C_T ω² and torque Q = C_Q ω².
inline double thrust(const Parameters& p, double omega) { return p.CT * omega * omega; }
inline double torque(const Parameters& p, double omega) { return p.CQ * omega * omega; }
// (3): ω̇ of one motor at voltage e, J ω̇ = (K/R) e - (D + K²/R) ω - C_Q ω² - Q_f.
double motor_acceleration(const Parameters& p, double omega, double e);
// (5) without the propellers: Euler's equations for the body rates under the moment M.
Eigen::Vector3d body_angular_acceleration(const Inertia& I, const Eigen::Vector3d& pqr, const Eigen::Vector3d& M);
// The moments of (5) from the four thrusts and torques (motor speeds in the order FR, FL, RR, RL).
Eigen::Vector3d rotor_moments(const Parameters& p, const Eigen::Vector4d& omega);

// ẋ of the whole model at motor voltages e; `moment_disturbance` adds to the moments of (5) [Nm].
State derivative(const Parameters& p, const State& x, const Voltages& e,
                 const Eigen::Vector3d& moment_disturbance = Eigen::Vector3d::Zero());
// One classical Runge-Kutta step (ctl::rk4_step) of `derivative` with e held.
State rk4_step(const Parameters& p, const State& x, const Voltages& e, double h,
               const Eigen::Vector3d& moment_disturbance = Eigen::Vector3d::Zero());

// 4つの舵面: (δT, δa, δe, δr) from the voltage changes (Δe_FR, Δe_FL, Δe_RR, Δe_RL) and back
// (各舵面から各モータ入力算出, the mixing).
Eigen::Vector4d controls_from_voltages(const Voltages& de);
Voltages mix(const Eigen::Vector4d& controls);

}  // namespace quad
