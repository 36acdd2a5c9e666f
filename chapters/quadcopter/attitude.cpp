#include "attitude.hpp"

#include <ctl/errors.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace quad {

Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler, const Eigen::Vector3d& pqr) {
  const double sf = std::sin(euler(0)), cf = std::cos(euler(0)), tt = std::tan(euler(1)), ct = std::cos(euler(1));
  const double p = pqr(0), q = pqr(1), r = pqr(2);
  return {p + q * sf * tt + r * cf * tt, q * cf - r * sf, (q * sf + r * cf) / ct};
}

Quaternion quaternion_rates(const Quaternion& q, const Eigen::Vector3d& pqr) {
  const double p = pqr(0), qq = pqr(1), r = pqr(2);
  return 0.5 * Quaternion(r * q(1) - qq * q(2) + p * q(3), -r * q(0) + p * q(2) + qq * q(3),
                          qq * q(0) - p * q(1) + r * q(3), -p * q(0) - qq * q(1) - r * q(2));
}

Eigen::Matrix3d dcm_from_euler(const Eigen::Vector3d& euler) {
  const double sf = std::sin(euler(0)), cf = std::cos(euler(0));
  const double st = std::sin(euler(1)), ct = std::cos(euler(1));
  const double sp = std::sin(euler(2)), cp = std::cos(euler(2));
  Eigen::Matrix3d E;
  E << ct * cp, ct * sp, -st,                                    //
      sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct,   //
      cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct;
  return E;
}

Eigen::Vector3d euler_from_dcm(const Eigen::Matrix3d& E) {
  return {std::atan2(E(1, 2), E(2, 2)), std::atan(-E(0, 2) / std::hypot(E(1, 2), E(2, 2))), std::atan2(E(0, 1), E(0, 0))};
}

Eigen::Matrix3d dcm_from_quaternion(const Quaternion& q) {
  const double a = q(0), b = q(1), c = q(2), d = q(3);
  Eigen::Matrix3d E;
  E << a * a - b * b - c * c + d * d, 2 * (a * b + c * d), 2 * (a * c - b * d),  //
      2 * (a * b - c * d), -a * a + b * b - c * c + d * d, 2 * (b * c + a * d),   //
      2 * (a * c + b * d), 2 * (b * c - a * d), -a * a - b * b + c * c + d * d;
  return E;
}

namespace {

// 4qk² for k = 0..3 from the diagonal of E.
Eigen::Vector4d four_squares(const Eigen::Matrix3d& E) {
  const double e11 = E(0, 0), e22 = E(1, 1), e33 = E(2, 2);
  return {1 + e11 - e22 - e33, 1 - e11 + e22 - e33, 1 - e11 - e22 + e33, 1 + e11 + e22 + e33};
}

}  // namespace

Quaternion quaternion_from_dcm_branch(const Eigen::Matrix3d& E, int branch) {
  if (branch < 0 || branch > 3)
    throw ctl::ValueError("quad::quaternion_from_dcm_branch: branch must be 0..3 (the component found first), got " +
                          std::to_string(branch));
  const double s12 = E(0, 1) + E(1, 0), s13 = E(0, 2) + E(2, 0), s23 = E(1, 2) + E(2, 1);
  const double d23 = E(1, 2) - E(2, 1), d31 = E(2, 0) - E(0, 2), d12 = E(0, 1) - E(1, 0);
  const double qk = 0.5 * std::sqrt(std::max(0.0, four_squares(E)(branch)));
  const double f = 1.0 / (4 * qk);
  switch (branch) {
    case 0: return {qk, s12 * f, s13 * f, d23 * f};
    case 1: return {s12 * f, qk, s23 * f, d31 * f};
    case 2: return {s13 * f, s23 * f, qk, d12 * f};
    default: return {d23 * f, d31 * f, d12 * f, qk};
  }
}

Quaternion quaternion_from_dcm(const Eigen::Matrix3d& E, int* chosen) {
  int k = 0;
  four_squares(E).maxCoeff(&k);
  if (chosen) *chosen = k;
  return quaternion_from_dcm_branch(E, k);
}

Quaternion quaternion_from_euler(const Eigen::Vector3d& euler) { return quaternion_from_dcm(dcm_from_euler(euler)); }

Eigen::Vector3d inertial_velocity(const Eigen::Vector3d& euler, const Eigen::Vector3d& uvw) {
  return dcm_from_euler(euler).transpose() * uvw;
}

Eigen::Vector3d inertial_velocity(const Quaternion& q, const Eigen::Vector3d& uvw) {
  return dcm_from_quaternion(q).transpose() * uvw;
}

}  // namespace quad
