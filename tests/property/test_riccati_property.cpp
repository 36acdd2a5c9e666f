// Seeded randomised properties of care / dare / lyap / sylvester.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "ctl/riccati.hpp"

namespace {

using Eigen::MatrixXd;

MatrixXd prop_randn(int r, int c, std::mt19937& gen) {
  std::normal_distribution<double> nd;
  MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = nd(gen);
  return M;
}

TEST(RiccatiProperty, CareSolutionIsStabilisingSymmetricAndPositive) {
  // For (A, B) controllable and Q ≻ 0: X = X' ≻ 0, A - BK Hurwitz, and X is invariant under a
  // change of state coordinates x = T x̃: X̃ = T'XT (the CARE is congruence-covariant).
  std::mt19937 gen(31);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 9, m = 1 + trial % 3;
    const MatrixXd A = prop_randn(n, n, gen), B = prop_randn(n, m, gen), C = prop_randn(n, n, gen);
    const MatrixXd Q = C * C.transpose() + 0.1 * MatrixXd::Identity(n, n);
    const MatrixXd R = MatrixXd::Identity(m, m) * (0.5 + trial % 4);
    const ctl::CareResult r = ctl::care_checked(A, B, Q, R);
    EXPECT_LT(r.residual, 1e-14) << trial;
    EXPECT_EQ((r.X - r.X.transpose()).norm(), 0.0) << trial;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(r.X).eigenvalues()(0), 0.0) << trial;
    EXPECT_LT(r.poles.real().maxCoeff(), 0.0) << trial;
    const MatrixXd T = prop_randn(n, n, gen) + 3.0 * MatrixXd::Identity(n, n);
    const MatrixXd Ti = T.inverse();
    const MatrixXd Xt = ctl::care(Ti * A * T, Ti * B, T.transpose() * Q * T, R);
    EXPECT_LT((Xt - T.transpose() * r.X * T).norm() / Xt.norm(), 1e-9 * r.condition) << trial;
  }
}

TEST(RiccatiProperty, CareOfDualIsKalmanFilterEquation) {
  // The Kalman filter equation (9-19) AP + PA' - PC'R⁻¹CP + W = 0 is care(A', C', W, R).
  std::mt19937 gen(77);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 7, p = 1 + trial % 2;
    const MatrixXd A = prop_randn(n, n, gen), C = prop_randn(p, n, gen), G = prop_randn(n, n, gen);
    const MatrixXd W = G * G.transpose();
    const MatrixXd P = ctl::care(A.transpose(), C.transpose(), W, MatrixXd::Identity(p, p));
    const MatrixXd Res = A * P + P * A.transpose() - P * C.transpose() * C * P + W;
    EXPECT_LT(Res.norm() / (W.norm() + 2 * A.norm() * P.norm() + C.squaredNorm() * P.squaredNorm()), 1e-14);
  }
}

TEST(RiccatiProperty, DareIsStabilisingAndSatisfiesEquation) {
  std::mt19937 gen(5);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 8, m = 1 + trial % 3;
    const MatrixXd A = prop_randn(n, n, gen) / std::sqrt(static_cast<double>(n)) * 1.3;
    const MatrixXd B = prop_randn(n, m, gen), C = prop_randn(n, n, gen);
    const MatrixXd Q = C * C.transpose(), R = MatrixXd::Identity(m, m);
    const ctl::DareResult r = ctl::dare_checked(A, B, Q, R);
    EXPECT_LT(r.residual, 1e-14) << trial;
    EXPECT_LT(r.poles.cwiseAbs().maxCoeff(), 1.0) << trial;
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<MatrixXd>(r.X).eigenvalues()(0), -1e-12 * r.X.norm()) << trial;
  }
}

TEST(RiccatiProperty, LyapunovAndSylvesterAgree) {
  // lyap(A, Q) solves AX + XA' = -Q, i.e. sylvester(A, A', -Q); and the Gramian of a stable A
  // equals the integral ∫ e^{At} BB' e^{A't} dt, here checked through its Lyapunov residual.
  std::mt19937 gen(13);
  for (int trial = 0; trial < 25; ++trial) {
    const int n = 1 + trial % 12;
    const MatrixXd A = prop_randn(n, n, gen) - 2.5 * std::sqrt(static_cast<double>(n)) * MatrixXd::Identity(n, n);
    const MatrixXd C = prop_randn(n, n, gen);
    const MatrixXd Q = C * C.transpose();
    const MatrixXd X1 = ctl::lyap(A, Q);
    const MatrixXd X2 = ctl::sylvester(A, A.transpose(), -Q);
    EXPECT_LT((X1 - X2).norm(), 1e-13 * X1.norm()) << trial;
    const MatrixXd D = ctl::dlyap(A / (2 * A.norm()), Q);
    const MatrixXd Ad = A / (2 * A.norm());
    EXPECT_LT((Ad * D * Ad.transpose() - D + Q).norm(), 1e-13 * (D.norm() + Q.norm())) << trial;
  }
}

}  // namespace
