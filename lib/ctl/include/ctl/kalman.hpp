#pragma once
/// \file kalman.hpp
/// The steady-state Kalman filter (9-17)-(9-20): its design in continuous time (lqe) and discrete
/// time (dlqe), and its simulation on a sampled plant with seeded Gaussian process and
/// measurement noise, the experiment that shows a student the filter does what the Riccati
/// equation promises (empirical error covariance ≈ P). MATLAB names and signs: the observer is
/// x̂' = Ax̂ + Bu + L(y - Cx̂), i.e. eig(A - LC) (the lecture's (9-4) writes L with the opposite
/// sign; its Kalman gain (9-19) uses MATLAB's).
#include <Eigen/Core>
#include <cstdint>

#include "ctl/state_space.hpp"

namespace ctl {

/// A steady-state Kalman filter design (continuous time).
struct LqeResult {
  Eigen::MatrixXd L;       ///< n x p observer gain (9-19): L = (PC' + GN)R⁻¹
  Eigen::MatrixXd P;       ///< n x n steady-state error covariance, the stabilizing solution of (9-20)
  Eigen::VectorXcd poles;  ///< eig(A - LC), sorted by real part
};

/// Continuous-time steady-state Kalman filter (MATLAB `lqe(A, G, C, Q, R)`) for
/// x' = Ax + Bu + Gv, y = Cx + w with white noises E[vv'] = Qδ, E[ww'] = Rδ (9-17) (the lecture
/// takes G = I). P solves AP + PA' - PC'R⁻¹CP + GQG' = 0 (9-20), by duality (7-21) the CARE of
/// (A', C', GQG', R); L = PC'R⁻¹ (9-19) minimizes E[e'e] (9-18). Requires Q ⪰ 0, R ≻ 0, (C, A)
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

/// Settings of simulate_kalman.
struct KalmanSimulationOptions {
  int steps = 2000;            ///< samples k = 0 .. steps-1
  int burn_in = 200;           ///< samples skipped before the empirical covariances are taken
  std::uint64_t seed = 1;      ///< seed of the noise generator (std::mt19937_64, Box-Muller)
  Eigen::VectorXd x0;          ///< initial true state (empty: zero)
  Eigen::VectorXd xhat0;       ///< initial a-priori estimate x̂[0|-1] (empty: zero)
  Eigen::MatrixXd u;           ///< m x steps known input (empty: zero)
};

/// The trajectories of one run and what they measure.
struct KalmanSimulation {
  DlqeResult design;                       ///< dlqe(A, G, C, Q, R): gains and the predicted covariances P, Z
  Eigen::MatrixXd x;                       ///< n x steps true state x[k]
  Eigen::MatrixXd y;                       ///< p x steps measurement y[k] = Cx[k] + Du[k] + w[k]
  Eigen::MatrixXd xpred;                   ///< n x steps a-priori estimate x̂[k|k-1]
  Eigen::MatrixXd xfilt;                   ///< n x steps a-posteriori estimate x̂[k|k]
  Eigen::MatrixXd error_covariance;        ///< empirical E[(x - x̂[k|k-1])(…)'] over k >= burn_in (≈ P)
  Eigen::MatrixXd filtered_error_covariance;  ///< empirical E[(x - x̂[k|k])(…)'] over k >= burn_in (≈ Z)
  Eigen::MatrixXd measurement_error_covariance;  ///< empirical E[(y - Cx̂[k|k-1] - Du)(…)'] (≈ CPC' + R)
};

/// Runs the plant x[k+1] = Ax[k] + Bu[k] + Gv[k], y[k] = Cx[k] + Du[k] + w[k] with independent
/// v[k] ~ N(0, Q), w[k] ~ N(0, R) (seeded; square roots by symmetric eigendecomposition, so
/// singular Q or R is fine), and the steady-state filter of `dlqe` in its predictor-corrector form
///   x̂[k|k] = x̂[k|k-1] + M(y[k] - Cx̂[k|k-1] - Du[k]),  x̂[k+1|k] = Ax̂[k|k] + Bu[k].
/// Throws DimensionError (sizes), ValueError (plant not discrete: Ts must be > 0; steps < 1;
/// burn_in outside [0, steps); NaN/Inf; Q or R not positive semidefinite) and what dlqe throws.
KalmanSimulation simulate_kalman(const StateSpace& plant, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q,
                                 const Eigen::MatrixXd& R, const KalmanSimulationOptions& options = {});

}  // namespace ctl
