#pragma once
/// \file kalman.hpp
/// Simulation of the steady-state Kalman filter (9-17)-(9-20) on a sampled plant with seeded
/// Gaussian process and measurement noise: the experiment that shows a student the filter does
/// what the Riccati equation promises (empirical error covariance ≈ P).
#include <Eigen/Core>
#include <cstdint>

#include "ctl/regulator.hpp"
#include "ctl/state_space.hpp"

namespace ctl {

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
