#pragma once
// Checks of placed poles shared by the placement, observer, regulator and servo tests.
#include <Eigen/Core>

namespace ctl_test {

// Coefficient-wise relative distance of det(sI - F) from ∏(s - pᵢ), scaled by the coefficients of
// ∏(s + max(|pᵢ|, 1)) (the measure placement.hpp defines). Repeated poles scatter in any
// double-precision eigen-solver; the characteristic polynomial does not, so tests compare this.
double charpoly_distance(const Eigen::MatrixXd& F, const Eigen::VectorXcd& poles);

}  // namespace ctl_test
