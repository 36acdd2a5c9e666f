#pragma once
/// \file high_precision.hpp
/// Measures that need more than double precision: the pole error of a gain as the placement
/// benchmark's conventions define it (eigenvalues of A - BK from multiprecision arithmetic).
#include <Eigen/Core>

namespace ctl_test {

/// Eigenvalues of the double matrix F = A - BK (formed in double, as a user forms it and as the
/// collection's figures were computed) by Eigen's real Schur QR in 256-bit binary floating point
/// (boost::multiprecision, unit roundoff 1e-77: exact to double even for the 4-fold poles and the
/// Wilkinson-like companion matrices of the collection, whose eigenvalues move by δ^(1/4) and by
/// 1e20·δ), rounded to double at the end.
Eigen::VectorXcd closed_loop_poles_hp(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& K);

/// The benchmark's pole error: max over the requested poles p of |p_got - p| / max(|p|, 1),
/// p_got taken from closed_loop_poles_hp by greedy nearest matching (each requested pole in turn
/// takes the nearest unused computed one).
double pole_error_hp(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& K,
                     const Eigen::VectorXcd& poles);

}  // namespace ctl_test
