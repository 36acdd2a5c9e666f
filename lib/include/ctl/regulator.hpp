#pragma once
/// \file regulator.hpp
/// Linear-quadratic regulators (8-16)-(8-19) and the steady-state Kalman filter (9-17)-(9-20), in
/// continuous and discrete time. MATLAB names and signs: gains are for u = -Kx and for the observer
/// x̂' = Ax̂ + Bu + L(y - Cx̂), i.e. eig(A - BK) and eig(A - LC). (The lecture writes u = Kx in 8-1
/// and L with the opposite sign in (9-4); its LQR (8-17) and Kalman gain (9-19) use MATLAB's signs.)
#include <Eigen/Core>

#include "ctl/state_space.hpp"

namespace ctl {

/// An LQR design: gain, Riccati solution and closed-loop poles.
struct LqrResult {
  Eigen::MatrixXd K;       ///< m x n gain for u = -Kx (8-17): K = R⁻¹(B'S + N')
  Eigen::MatrixXd S;       ///< n x n stabilising solution of the Riccati equation (8-18); J* = x₀'Sx₀ (8-19)
  Eigen::VectorXcd poles;  ///< eig(A - BK), sorted by real part (continuous) or by modulus (discrete)
};

/// Continuous-time LQR (MATLAB `lqr(A, B, Q, R)`): minimises J = ∫(x'Qx + u'Ru)dt (8-16) for
/// x' = Ax + Bu. S solves SA + A'S - SBR⁻¹B'S + Q = 0 (8-18) by `care` (riccati.hpp: sign
/// function for n <= 8, ordered Schur method otherwise, residual-checked refinement),
/// K = R⁻¹B'S (8-17). Requires Q = Q' ⪰ 0 (checked through [Q N; N' R] ⪰ 0), R = R' ≻ 0,
/// (A, B) stabilisable and no unobservable mode of (Q, A) on the imaginary axis. Throws
/// DimensionError (sizes), ValueError (NaN/Inf, Q not symmetric positive semidefinite, R not
/// positive definite), StructureError ("no stabilising solution": not stabilisable, or
/// Hamiltonian eigenvalues on the imaginary axis).
LqrResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);
/// LQR with the cross term of the lecture's command table (MATLAB `lqr(A, B, Q, R, N)`):
/// J = ∫(x'Qx + u'Ru + 2x'Nu)dt, K = R⁻¹(B'S + N'). Requires [Q N; N' R] ⪰ 0.
LqrResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
              const Eigen::MatrixXd& N);
/// lqr on a model's (A, B): `dlqr` when sys.Ts > 0, as MATLAB's `lqr(sys, Q, R)`.
LqrResult lqr(const StateSpace& sys, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// Discrete-time LQR (MATLAB `dlqr(A, B, Q, R[, N])`): minimises Σ(x'Qx + u'Ru + 2x'Nu) for
/// x[k+1] = Ax[k] + Bu[k]. S solves the DARE by `dare` (symplectic pencil QZ),
/// K = (R + B'SB)⁻¹(B'SA + N'). Throws as lqr, with "no stabilising solution" when the pencil has
/// eigenvalues on the unit circle or (A, B) is not stabilisable.
LqrResult dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
               const Eigen::MatrixXd& R);
LqrResult dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
               const Eigen::MatrixXd& N);

/// A steady-state Kalman filter design (continuous time).
struct LqeResult {
  Eigen::MatrixXd L;       ///< n x p observer gain (9-19): L = (PC' + GN)R⁻¹
  Eigen::MatrixXd P;       ///< n x n steady-state error covariance, the stabilising solution of (9-20)
  Eigen::VectorXcd poles;  ///< eig(A - LC), sorted by real part
};

/// Continuous-time steady-state Kalman filter (MATLAB `lqe(A, G, C, Q, R)`) for
/// x' = Ax + Bu + Gv, y = Cx + w with white noises E[vv'] = Qδ, E[ww'] = Rδ (9-17) (the lecture
/// takes G = I). P solves AP + PA' - PC'R⁻¹CP + GQG' = 0 (9-20), by duality (7-21) the CARE of
/// (A', C', GQG', R); L = PC'R⁻¹ (9-19) minimises E[e'e] (9-18). Requires Q ⪰ 0, R ≻ 0, (C, A)
/// detectable. Throws as lqr (with the names of this function's arguments).
LqeResult lqe(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const Eigen::MatrixXd& Q,
              const Eigen::MatrixXd& R);
/// lqe with correlated noises E[vw'] = Nδ: L = (PC' + GN)R⁻¹ (MATLAB `lqe(A, G, C, Q, R, N)`).
LqeResult lqe(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const Eigen::MatrixXd& Q,
              const Eigen::MatrixXd& R, const Eigen::MatrixXd& N);

/// A steady-state discrete Kalman filter design, MATLAB `dlqe`'s outputs and the predictor gain.
struct DlqeResult {
  Eigen::MatrixXd M;       ///< innovation gain: x̂[k|k] = x̂[k|k-1] + M(y[k] - Cx̂[k|k-1])
  Eigen::MatrixXd L;       ///< predictor gain L = AM: x̂[k+1|k] = Ax̂[k|k-1] + Bu[k] + L(y[k] - Cx̂[k|k-1])
  Eigen::MatrixXd P;       ///< a-priori error covariance E[(x - x̂[k|k-1])(…)'], the DARE solution
  Eigen::MatrixXd Z;       ///< a-posteriori error covariance (I - MC)P
  Eigen::VectorXcd poles;  ///< eig(A - LC) = eig(A(I - MC)), inside the unit circle
};

/// Discrete-time steady-state Kalman filter (MATLAB `dlqe(A, G, C, Q, R)`) for
/// x[k+1] = Ax[k] + Bu[k] + Gv[k], y[k] = Cx[k] + w[k], Cov v = Q, Cov w = R, independent:
/// P = APA' - APC'(CPC' + R)⁻¹CPA' + GQG' by `dare` on the dual (A', C'), M = PC'(CPC' + R)⁻¹,
/// Z = (I - MC)P. Throws as dlqr.
DlqeResult dlqe(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& C,
                const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

}  // namespace ctl
