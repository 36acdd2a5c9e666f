// lyap, sylvester, dlyap, gram: closed forms by hand, residuals, error paths.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "ctl/errors.hpp"
#include "ctl/riccati.hpp"
#include "ctl/state_space.hpp"

#include "expect_error.hpp"

namespace {

using Eigen::MatrixXd;
constexpr double kEps = std::numeric_limits<double>::epsilon();

MatrixXd lyap_random(int r, int c, std::mt19937& gen) {
  std::normal_distribution<double> nd;
  MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = nd(gen);
  return M;
}

TEST(Lyapunov, ScalarClosedForm) {
  // a x + x a + q = 0  ->  x = -q / (2a).
  for (double a : {-5.0, -1.0, -0.01, 0.3, 2.0})
    for (double q : {-1.0, 0.5, 3.0}) {
      const MatrixXd X = ctl::lyap(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, q));
      EXPECT_NEAR(X(0, 0), -q / (2 * a), 2 * kEps * std::abs(q / a));
    }
}

TEST(Lyapunov, DiagonalClosedForm) {
  // A = diag(aᵢ): xᵢⱼ = -qᵢⱼ / (aᵢ + aⱼ).
  const Eigen::VectorXd a = (Eigen::VectorXd(4) << -1, -2, -0.5, 3).finished();
  MatrixXd Q(4, 4);
  Q << 1, 2, 3, 4, 2, 5, 6, 7, 3, 6, 8, 9, 4, 7, 9, 10;
  const MatrixXd X = ctl::lyap(a.asDiagonal(), Q);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(X(i, j), -Q(i, j) / (a(i) + a(j)), 4 * kEps * std::abs(X(i, j)) + 1e-16);
}

TEST(Lyapunov, TwoByTwoByHand) {
  // A = [0 1; -2 -3], Q = I: AX + XA' + I = 0 with X = [x y; y z]:
  //   (1,1): 2y + 1 = 0; (1,2): z - 2x - 3y = 0; (2,2): -4y - 6z + 1 = 0
  //   -> y = -1/2, z = 1/2, x = (z - 3y)/2 = 1.
  MatrixXd A(2, 2), Xe(2, 2);
  A << 0, 1, -2, -3;
  Xe << 1, -0.5, -0.5, 0.5;
  EXPECT_LT((ctl::lyap(A, MatrixXd::Identity(2, 2)) - Xe).norm(), 8 * kEps);
  // The controllability Gramian of (A, [0; 1]): AW + WA' + bb' = 0 by hand:
  //   2y = 0; z - 2x - 3y = 0; -4y - 6z + 1 = 0 -> y = 0, z = 1/6, x = 1/12.
  MatrixXd We(2, 2);
  We << 1.0 / 12, 0, 0, 1.0 / 6;
  MatrixXd b(2, 1);
  b << 0, 1;
  EXPECT_LT((ctl::gram(A, b, ctl::GramType::Controllability) - We).norm(), 8 * kEps);
  const ctl::StateSpace sys{A, b, b.transpose(), MatrixXd::Zero(1, 1)};
  EXPECT_LT((ctl::gram(sys, 'c') - We).norm(), 8 * kEps);
  // Observability Gramian = controllability Gramian of the dual (7-21).
  EXPECT_LT((ctl::gram(sys, 'o') - ctl::lyap(A.transpose(), b * b.transpose())).norm(), 8 * kEps);
}

TEST(Lyapunov, ComplexEigenvaluesAndResidual) {
  std::mt19937 gen(5);
  for (int n : {2, 3, 7, 20, 60}) {
    const MatrixXd A = lyap_random(n, n, gen) - 2.0 * std::sqrt(static_cast<double>(n)) * MatrixXd::Identity(n, n);
    const MatrixXd C = lyap_random(n, n, gen);
    const MatrixXd Q = C * C.transpose();
    const MatrixXd X = ctl::lyap(A, Q);
    const double res = (A * X + X * A.transpose() + Q).norm() / (2 * A.norm() * X.norm() + Q.norm());
    EXPECT_LT(res, 1e-15) << n;
    EXPECT_EQ((X - X.transpose()).norm(), 0.0);
    // A stable, Q ≻ 0: X ≻ 0.
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(X).eigenvalues()(0), 0.0);
  }
}

TEST(Sylvester, ClosedFormAndResidual) {
  // Diagonal A, B: xᵢⱼ = cᵢⱼ / (aᵢ + bⱼ).
  const Eigen::VectorXd a = (Eigen::VectorXd(3) << 1, 2, -4).finished();
  const Eigen::VectorXd b = (Eigen::VectorXd(2) << 0.5, 7).finished();
  MatrixXd C(3, 2);
  C << 1, 2, 3, 4, 5, 6;
  const MatrixXd X = ctl::sylvester(a.asDiagonal(), b.asDiagonal(), C);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(X(i, j), C(i, j) / (a(i) + b(j)), 4 * kEps * std::abs(X(i, j)));
  std::mt19937 gen(9);
  for (int n : {1, 4, 15, 40}) {
    const int m = n / 2 + 1;
    const MatrixXd A = lyap_random(n, n, gen) + 3.0 * std::sqrt(static_cast<double>(n)) * MatrixXd::Identity(n, n);
    const MatrixXd B = lyap_random(m, m, gen);
    const MatrixXd Cr = lyap_random(n, m, gen);
    const MatrixXd Xr = ctl::sylvester(A, B, Cr);
    EXPECT_LT((A * Xr + Xr * B - Cr).norm() / ((A.norm() + B.norm()) * Xr.norm() + Cr.norm()), 1e-15) << n;
  }
}

TEST(DiscreteLyapunov, ClosedFormsAndResidual) {
  // Scalar: a²x - x + q = 0 -> x = q / (1 - a²).
  for (double a : {-0.9, 0.0, 0.5, 2.0}) {
    const MatrixXd X = ctl::dlyap(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, 1.0));
    EXPECT_NEAR(X(0, 0), 1 / (1 - a * a), 4 * kEps * std::abs(X(0, 0)));
  }
  std::mt19937 gen(3);
  for (int n : {2, 5, 30}) {
    const MatrixXd A = 0.9 * lyap_random(n, n, gen) / (2 * std::sqrt(static_cast<double>(n)));
    const MatrixXd C = lyap_random(n, n, gen);
    const MatrixXd Q = C * C.transpose();
    const MatrixXd X = ctl::dlyap(A, Q);
    EXPECT_LT((A * X * A.transpose() - X + Q).norm() / (Q.norm() + X.norm() * (1 + A.squaredNorm())), 1e-15) << n;
  }
  // Discrete Gramian of x[k+1] = 0.5x[k] + u[k]: w = 1 / (1 - 0.25).
  const ctl::StateSpace sd{MatrixXd::Constant(1, 1, 0.5), MatrixXd::Ones(1, 1), MatrixXd::Ones(1, 1),
                           MatrixXd::Zero(1, 1), 0.1};
  EXPECT_NEAR(ctl::gram(sd, ctl::GramType::Controllability)(0, 0), 4.0 / 3.0, 4 * kEps);
}

TEST(DiscreteLyapunov, ATinyEigenvaluePairOfALargeMatrixIsSolvable) {
  // λ = 0.5 and 1e-30 with ‖A‖ = 1e9: no product λᵢλⱼ is near 1 (0.25, 5e-31, 1e-60), but a tolerance
  // of eps·‖A‖² for every pair (22) refused it as "λμ = 1". X by the Kronecker form, exactly:
  // x22 = 1/(1 - λ2²), x12 = (a12 λ2 x22)/(1 - λ1 λ2), x11 = (1 + a12² x22 + 2 λ1 a12 x12)/(1 - λ1²).
  MatrixXd A(2, 2);
  A << 0.5, 1e9, 0.0, 1e-30;
  const MatrixXd Q = MatrixXd::Identity(2, 2);
  const MatrixXd X = ctl::dlyap(A, Q);
  const double x22 = 1.0 / (1.0 - 1e-60), x12 = 1e9 * 1e-30 * x22 / (1.0 - 0.5e-30),
               x11 = (1.0 + 1e18 * x22 + 2 * 0.5 * 1e9 * x12) / (1.0 - 0.25);
  EXPECT_NEAR(X(0, 0), x11, 1e-12 * x11);
  EXPECT_NEAR(X(1, 1), x22, 1e-12);
  EXPECT_LT((A * X * A.transpose() - X + Q).norm() / (X.norm() * (1 + A.squaredNorm())), 1e-15);
}

TEST(Lyapunov, ErrorPaths) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  MatrixXd A(2, 2);
  A << 1, 0, 0, -1;  // λ₁ + λ₂ = 0: AX + XA' + Q = 0 is singular
  EXPECT_THROW_MESSAGE(ctl::lyap(A, I2), ctl::StructureError, "lyap: A has eigenvalues");
  EXPECT_THROW_MESSAGE(ctl::sylvester(I2, -I2, I2), ctl::StructureError,
                       "sylvester: A and -B have a common eigenvalue");
  EXPECT_THROW_MESSAGE(ctl::lyap(I2, MatrixXd::Identity(3, 3)), ctl::DimensionError, "lyap: Q");
  EXPECT_THROW_MESSAGE(ctl::sylvester(I2, I2, MatrixXd::Ones(3, 2)), ctl::DimensionError, "sylvester: C must be 2x2");
  EXPECT_THROW_MESSAGE(ctl::lyap(MatrixXd::Ones(2, 3), I2), ctl::DimensionError, "lyap: A must be square");
  MatrixXd An = I2;
  An(1, 0) = std::nan("");
  EXPECT_THROW_MESSAGE(ctl::lyap(An, I2), ctl::ValueError, "lyap: A must be finite");
  EXPECT_THROW_MESSAGE(ctl::sylvester(I2, I2, An), ctl::ValueError, "sylvester: C must be finite");
  EXPECT_THROW_MESSAGE(ctl::dlyap(I2, I2), ctl::StructureError, "dlyap: A has eigenvalues");
  EXPECT_THROW_MESSAGE(ctl::gram(A, MatrixXd::Ones(2, 1), ctl::GramType::Controllability), ctl::StructureError,
                       "gram: A must be stable");
  const ctl::StateSpace sys{-I2, MatrixXd::Ones(2, 1), MatrixXd::Ones(1, 2), MatrixXd::Zero(1, 1)};
  EXPECT_THROW_MESSAGE(ctl::gram(sys, 'x'), ctl::ValueError, "gram: type must be");
}

}  // namespace
