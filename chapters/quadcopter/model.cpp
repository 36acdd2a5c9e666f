#include "model.hpp"

#include <ctl/ode.hpp>

#include "attitude.hpp"

namespace quad {

double motor_acceleration(const Parameters& p, double omega, double e) {
  return (p.K / p.R * e - (p.D + p.K * p.K / p.R) * omega - p.CQ * omega * omega - p.Qf) / p.J;
}

Eigen::Vector3d body_angular_acceleration(const Inertia& I, const Eigen::Vector3d& pqr, const Eigen::Vector3d& M) {
  const double p = pqr(0), q = pqr(1), r = pqr(2);
  return {(M(0) - (I.z - I.y) * q * r) / I.x, (M(1) - (I.x - I.z) * r * p) / I.y, (M(2) - (I.y - I.x) * p * q) / I.z};
}

Eigen::Vector3d rotor_moments(const Parameters& p, const Eigen::Vector4d& w) {
  const double T_FR = thrust(p, w(0)), T_FL = thrust(p, w(1)), T_RR = thrust(p, w(2)), T_RL = thrust(p, w(3));
  const double Q_FR = torque(p, w(0)), Q_FL = torque(p, w(1)), Q_RR = torque(p, w(2)), Q_RL = torque(p, w(3));
  return {0.5 * p.l * (T_FR + T_RR - T_FL - T_RL), 0.5 * p.l * (T_RR + T_RL - T_FR - T_FL), Q_FR + Q_RL - Q_FL - Q_RR};
}

State derivative(const Parameters& p, const State& x, const Voltages& e, const Eigen::Vector3d& moment_disturbance) {
  const Eigen::Vector3d uvw = x.segment<3>(iu), pqr = x.segment<3>(ip);
  const Quaternion q = x.segment<4>(iq1);
  const Eigen::Vector4d omega = x.segment<4>(iFR);
  const Eigen::Matrix3d E = dcm_from_quaternion(q);
  const double total_thrust = p.CT * omega.squaredNorm();
  State dx;
  // (4): m(u̇ + qw - rv) = m g E13, m(v̇ + ru - pw) = m g E23, m(ẇ + pv - qu) = m g E33 - ΣT.
  dx.segment<3>(iu) = -pqr.cross(uvw) + p.g * E.col(2);
  dx(iw) -= total_thrust / p.mass();
  dx.segment<3>(ip) = body_angular_acceleration(p.inertia, pqr, rotor_moments(p, omega) + moment_disturbance);
  dx.segment<4>(iq1) = quaternion_rates(q, pqr);
  dx.segment<3>(iX) = E.transpose() * uvw;
  for (int k = 0; k < 4; ++k) dx(iFR + k) = motor_acceleration(p, omega(k), e(k));
  return dx;
}

State rk4_step(const Parameters& p, const State& x, const Voltages& e, double h, const Eigen::Vector3d& d) {
  const ctl::OdeRhs f = [&](double, const Eigen::VectorXd& z) { return Eigen::VectorXd(derivative(p, z, e, d)); };
  return ctl::rk4_step(f, 0.0, x, h);
}

Eigen::Vector4d controls_from_voltages(const Voltages& de) {
  Eigen::Matrix4d M;
  M << 1, 1, 1, 1,    // δT
      1, -1, 1, -1,   // δa
      -1, -1, 1, 1,   // δe
      1, -1, -1, 1;   // δr
  return M * de;
}

Voltages mix(const Eigen::Vector4d& c) {
  const double T = c(0), a = c(1), el = c(2), r = c(3);
  return Voltages(T + a - el + r, T - a - el - r, T + a + el - r, T - a + el + r) / 4;
}

}  // namespace quad
