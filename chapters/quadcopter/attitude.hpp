#pragma once
// Attitude of the quadcopter (座標変換行列 E, inertial → body): Euler angles (φ, θ, ψ) and their
// rates (6), the quaternion q = (q1, q2, q3, q4) with q4 its scalar part and its rates (7), the
// direction cosine matrix from Euler angles (8) and back (9), from the quaternion (10) and back
// (11), and the body velocity in the inertial frame in both forms (12), (13).
#include <Eigen/Dense>

namespace quad {

using Quaternion = Eigen::Vector4d;  // (q1, q2, q3, q4), q4 = cos(angle/2)

// (6): (φ̇, θ̇, ψ̇) from the body rates (p, q, r).
Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler, const Eigen::Vector3d& pqr);
// (7): q̇ from the body rates.
Quaternion quaternion_rates(const Quaternion& q, const Eigen::Vector3d& pqr);
// (8): E(φ, θ, ψ).
Eigen::Matrix3d dcm_from_euler(const Eigen::Vector3d& euler);
// (9): φ = atan2(E23, E33), θ = atan(-E13/√(E23² + E33²)), ψ = atan2(E12, E11).
Eigen::Vector3d euler_from_dcm(const Eigen::Matrix3d& E);
// (10): E(q) for a unit quaternion.
Eigen::Matrix3d dcm_from_quaternion(const Quaternion& q);

// (11): q from E, derived afresh from (10). The sums and differences of the diagonal give
// 4q1² = 1 + E11 - E22 - E33, 4q2² = 1 - E11 + E22 - E33, 4q3² = 1 - E11 - E22 + E33,
// 4q4² = 1 + E11 + E22 + E33, the off-diagonal pairs E12 + E21 = 4q1q2, E13 + E31 = 4q1q3,
// E23 + E32 = 4q2q3, E23 - E32 = 4q1q4, E31 - E13 = 4q2q4, E12 - E21 = 4q3q4. `branch` (0..3) is
// the component found first by its square root (0 = q1 ... 3 = q4); the others follow by division.
// The result has the chosen component positive. Throws ctl::ValueError for a branch outside 0..3.
Quaternion quaternion_from_dcm_branch(const Eigen::Matrix3d& E, int branch);
// The branch with the largest 4qk² (the lecture's rule: 最大のものを選んだのち), stored in *chosen.
Quaternion quaternion_from_dcm(const Eigen::Matrix3d& E, int* chosen = nullptr);
// q of the Euler angles (through (8) and (11)).
Quaternion quaternion_from_euler(const Eigen::Vector3d& euler);

// (12): (Ẋ, Ẏ, Ż) = Eᵀ(φ, θ, ψ)·(u, v, w).
Eigen::Vector3d inertial_velocity(const Eigen::Vector3d& euler, const Eigen::Vector3d& uvw);
// (13): the same with E(q).
Eigen::Vector3d inertial_velocity(const Quaternion& q, const Eigen::Vector3d& uvw);

}  // namespace quad
