#pragma once
/// \file regulator.hpp
/// Linear-quadratic regulators (8-16)-(8-19), in continuous and discrete time. MATLAB names and
/// signs: gains are for u = -Kx, i.e. eig(A - BK). (The lecture writes u = Kx in 8-1; its LQR
/// (8-17) uses MATLAB's sign. The Kalman filter, the dual design: kalman.hpp.)
#include <Eigen/Core>

#include "ctl/state_space.hpp"

namespace ctl {

/// An LQR design: gain, Riccati solution and closed-loop poles.
struct LqrResult {
  Eigen::MatrixXd K;       ///< m x n gain for u = -Kx (8-17): K = R⁻¹(B'S + N')
  Eigen::MatrixXd S;       ///< n x n stabilizing solution of the Riccati equation (8-18); J* = x₀'Sx₀ (8-19)
  Eigen::VectorXcd poles;  ///< eig(A - BK), sorted by real part (continuous) or by modulus (discrete)
};

/// Continuous-time LQR (MATLAB `lqr(A, B, Q, R)`): minimizes J = ∫(x'Qx + u'Ru)dt (8-16) for
/// x' = Ax + Bu. S solves SA + A'S - SBR⁻¹B'S + Q = 0 (8-18) by `care` (riccati.hpp: sign
/// function for n <= 8, ordered Schur method otherwise, residual-checked refinement),
/// K = R⁻¹B'S (8-17). Requires Q = Q' ⪰ 0 (checked through [Q N; N' R] ⪰ 0), R = R' ≻ 0,
/// (A, B) stabilizable and no unobservable mode of (Q, A) on the imaginary axis. Throws
/// DimensionError (sizes), ValueError (NaN/Inf, Q not symmetric positive semidefinite, R not
/// positive definite), StructureError ("no stabilizing solution": not stabilizable, or
/// Hamiltonian eigenvalues on the imaginary axis).
LqrResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);
/// LQR with the cross term of the lecture's command table (MATLAB `lqr(A, B, Q, R, N)`):
/// J = ∫(x'Qx + u'Ru + 2x'Nu)dt, K = R⁻¹(B'S + N'). Requires [Q N; N' R] ⪰ 0.
LqrResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
              const Eigen::MatrixXd& N);
/// lqr on a model's (A, B): `dlqr` when sys.Ts > 0, as MATLAB's `lqr(sys, Q, R)`.
LqrResult lqr(const StateSpace& sys, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// Discrete-time LQR (MATLAB `dlqr(A, B, Q, R[, N])`): minimizes Σ(x'Qx + u'Ru + 2x'Nu) for
/// x[k+1] = Ax[k] + Bu[k]. S solves the DARE by `dare` (symplectic pencil QZ),
/// K = (R + B'SB)⁻¹(B'SA + N'). Throws as lqr, with "no stabilizing solution" when the pencil has
/// eigenvalues on the unit circle or (A, B) is not stabilizable.
LqrResult dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
               const Eigen::MatrixXd& R);
LqrResult dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
               const Eigen::MatrixXd& N);
/// dlqr on a discrete model's (A, B) (python-control's `dlqr(sys, Q, R)`; MATLAB's
/// `lqr(sysd, Q, R)`). Throws ValueError when sys is continuous (Ts = 0: use lqr), and as dlqr.
LqrResult dlqr(const StateSpace& sys, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

}  // namespace ctl
