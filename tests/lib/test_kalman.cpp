// The discrete Kalman filter run of kalman.hpp (9-17)-(9-20): the empirical error covariance of
// a seeded simulation must match the Riccati solution P within a statistical tolerance derived
// here from the error process itself, and the filter must beat the open-loop model estimate.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "ctl/errors.hpp"
#include "ctl/kalman.hpp"
#include "ctl/response.hpp"
#include "ctl/riccati.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Standard deviation of each entry of the sample covariance S = (1/N)Σ e[k]e[k]' of a stationary
// Gaussian process e[k+1] = F e[k] + noise with covariance P: the autocovariance is
// C(τ) = E[e[k+τ]e[k]'] = F^τ P (τ >= 0), C(-τ) = C(τ)', and (Bartlett's formula for Gaussian
// processes) N·Var(S_ij) → Σ_τ [C_ii(τ)C_jj(τ) + C_ij(τ)C_ji(τ)] over all integers τ.
MatrixXd sample_covariance_sd(const MatrixXd& F, const MatrixXd& P, int N) {
  const Eigen::Index n = P.rows();
  MatrixXd var = MatrixXd::Zero(n, n);
  MatrixXd Ct = P;  // C(τ), τ = 0, 1, ...
  for (int tau = 0; tau < 100000; ++tau) {
    const MatrixXd Cm = Ct.transpose();  // C(-τ)
    MatrixXd term(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) term(i, j) = Ct(i, i) * Ct(j, j) + Ct(i, j) * Ct(j, i);
    var += term;
    if (tau > 0) {
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) var(i, j) += Cm(i, i) * Cm(j, j) + Cm(i, j) * Cm(j, i);
    }
    if (term.cwiseAbs().maxCoeff() < 1e-14 * var.cwiseAbs().maxCoeff()) break;
    Ct = F * Ct;
  }
  return (var / static_cast<double>(N)).cwiseSqrt();
}

// A lightly damped oscillator sampled at 0.1 s, position measured: x = [position, velocity].
ctl::StateSpace sampled_oscillator() {
  MatrixXd A(2, 2), B(2, 1), C(1, 2), D = MatrixXd::Zero(1, 1);
  A << 0, 1, -4, -0.4;
  B << 0, 1;
  C << 1, 0;
  return ctl::c2d(ctl::ss(A, B, C, D), 0.1);
}

TEST(KalmanSimulation, EmpiricalCovarianceMatchesRiccatiWithinDerivedTolerance) {
  const ctl::StateSpace plant = sampled_oscillator();
  const MatrixXd G = MatrixXd::Identity(2, 2);
  const MatrixXd Q = (VectorXd(2) << 1e-3, 4e-2).finished().asDiagonal();
  const MatrixXd R = MatrixXd::Constant(1, 1, 0.05);
  ctl::KalmanSimulationOptions o;
  o.steps = 40000;
  o.burn_in = 500;
  o.x0 = (VectorXd(2) << 1.0, 0.0).finished();
  const int N = o.steps - o.burn_in;
  double sum_z2 = 0.0;
  int count = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    o.seed = seed;
    const ctl::KalmanSimulation run = ctl::simulate_kalman(plant, G, Q, R, o);
    const MatrixXd& P = run.design.P;
    // The a-priori error obeys e[k+1] = (A - LC)e[k] + Gv[k] - Lw[k]; its stationary covariance is P.
    const MatrixXd F = plant.A - run.design.L * plant.C;
    const MatrixXd sd = sample_covariance_sd(F, P, N);
    for (Eigen::Index i = 0; i < 2; ++i)
      for (Eigen::Index j = 0; j <= i; ++j) {
        const double z = (run.error_covariance(i, j) - P(i, j)) / sd(i, j);
        EXPECT_LT(std::abs(z), 5.0) << "seed " << seed << " entry " << i << j << ": empirical "
                                   << run.error_covariance(i, j) << " vs P " << P(i, j) << " (sd " << sd(i, j) << ")";
        sum_z2 += z * z;
        ++count;
      }
    // The a-posteriori covariance Z and the innovation covariance CPC' + R, checked more loosely
    // (their autocorrelation is that of e, so 6 standard deviations of the P entries scale).
    EXPECT_LT((run.filtered_error_covariance - run.design.Z).norm(), 6 * sd.norm()) << seed;
    const MatrixXd S = plant.C * P * plant.C.transpose() + R;
    EXPECT_NEAR(run.measurement_error_covariance(0, 0), S(0, 0), 0.05 * S(0, 0)) << seed;
  }
  // The derived tolerance is not loose: the standardized deviations have an RMS near 1.
  const double rms = std::sqrt(sum_z2 / count);
  EXPECT_GT(rms, 0.2);
  EXPECT_LT(rms, 2.5);
}

TEST(KalmanSimulation, FilterBeatsOpenLoopPredictionAndIsReproducible) {
  const ctl::StateSpace plant = sampled_oscillator();
  const MatrixXd G = MatrixXd::Identity(2, 2), Q = 1e-2 * MatrixXd::Identity(2, 2);
  const MatrixXd R = MatrixXd::Constant(1, 1, 0.1);
  ctl::KalmanSimulationOptions o;
  o.steps = 5000;
  o.burn_in = 100;
  o.seed = 42;
  const ctl::KalmanSimulation a = ctl::simulate_kalman(plant, G, Q, R, o);
  const ctl::KalmanSimulation b = ctl::simulate_kalman(plant, G, Q, R, o);
  EXPECT_EQ((a.x - b.x).norm(), 0.0);  // same seed, same run
  EXPECT_EQ((a.xfilt - b.xfilt).norm(), 0.0);
  // Open-loop prediction error covariance of the model alone: the solution of the Stein equation
  // X = AXA' + GQG' — larger than P (the filter uses the measurements).
  const MatrixXd Xol = ctl::dlyap(plant.A, G * Q * G.transpose());
  EXPECT_LT(a.design.P.trace(), 0.5 * Xol.trace());
  EXPECT_LT(a.error_covariance.trace(), 0.6 * Xol.trace());
  // The a-posteriori estimate is better than the a-priori one.
  EXPECT_LT(a.filtered_error_covariance.trace(), a.error_covariance.trace());
}

TEST(KalmanSimulation, Errors) {
  const ctl::StateSpace plant = sampled_oscillator();
  const MatrixXd G = MatrixXd::Identity(2, 2), Q = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(1, 1);
  ctl::StateSpace continuous = plant;
  continuous.Ts = 0;
  EXPECT_THROW(ctl::simulate_kalman(continuous, G, Q, R), ctl::ValueError);
  ctl::KalmanSimulationOptions o;
  o.steps = 10;
  o.burn_in = 10;
  EXPECT_THROW(ctl::simulate_kalman(plant, G, Q, R, o), ctl::ValueError);
  o.burn_in = 0;
  o.x0 = VectorXd::Ones(3);
  EXPECT_THROW(ctl::simulate_kalman(plant, G, Q, R, o), ctl::DimensionError);
  o.x0.resize(0);
  o.u = MatrixXd::Ones(1, 9);
  EXPECT_THROW(ctl::simulate_kalman(plant, G, Q, R, o), ctl::DimensionError);
  EXPECT_THROW(ctl::simulate_kalman(plant, G, -Q, R), ctl::ValueError);
  EXPECT_THROW(ctl::simulate_kalman(plant, G, Q, MatrixXd::Identity(2, 2)), ctl::DimensionError);
}

}  // namespace
