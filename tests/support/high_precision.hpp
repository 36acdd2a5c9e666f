#pragma once
/// \file high_precision.hpp
/// Measures that need more than double precision: the pole error of a gain as the placement
/// benchmark's conventions define it (eigenvalues of A - BK from multiprecision arithmetic), and
/// the stabilizing CARE solution of problems whose closed loop lies too near the imaginary axis
/// for double precision.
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

/// The stabilizing solution of A'X + XA - XBR⁻¹B'X + Q = 0 for the given double data, with its
/// closed-loop eigenvalues eig(A - BR⁻¹B'X).
struct CareHp {
  Eigen::MatrixXd X;             ///< rounded to double at the end
  Eigen::VectorXcd closed_loop;  ///< the Hamiltonian's n eigenvalues with Re λ < 0, rounded to double
};

/// care_hp: X = U₂U₁⁻¹ from the real basis [U₁; U₂] of the stable invariant subspace of the
/// Hamiltonian [A -BR⁻¹B'; -Q -A'], all in 256-bit binary floating point (Eigen's real QR and
/// its pseudo-eigenvectors: real and imaginary parts of each complex pair), so that closed-loop
/// eigenvalues within 1e-60 of the axis are still resolved (the stable Hamiltonian eigenvalues
/// are those of the closed loop). For Hamiltonians with distinct eigenvalues (a repeated one has
/// no eigenvector basis); throws std::runtime_error when the spectrum does not split n/n.
CareHp care_hp(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

}  // namespace ctl_test
