// Unit tests of linalg.hpp (the SVD from LAPACK and what is built on it): singular values, rank,
// null space, orth and cond of matrices made with known singular values M = U·diag(σ)·Vᵀ (U, V
// orthogonal from Householder QR of random matrices), ‖M‖_F² = Σσᵢ², closed forms, and the
// shapes at the edges (empty, one row, wide, tall). The complex SVD (zgesvd, private to lib) is
// tested through its callers: the PBH tests of care and servo_design, place's eigvec_cond.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "ctl/linalg.hpp"

#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kEps = std::numeric_limits<double>::epsilon();
using ctl_test::randn;

// An n x n orthogonal matrix (Q of the QR of a random matrix).
MatrixXd random_orthogonal(Eigen::Index n, std::mt19937& gen) {
  return Eigen::HouseholderQR<MatrixXd>(randn(n, n, gen)).householderQ();
}

// rows x cols with the given singular values (decreasing, min(rows, cols) of them).
MatrixXd with_singular_values(Eigen::Index rows, Eigen::Index cols, const VectorXd& s, std::mt19937& gen) {
  MatrixXd S = MatrixXd::Zero(rows, cols);
  S.diagonal().head(s.size()) = s;
  return random_orthogonal(rows, gen) * S * random_orthogonal(cols, gen).transpose();
}

TEST(Linalg, SingularValuesOfAConstructedMatrix) {
  std::mt19937 gen(7);
  const VectorXd s = ctl::vec({10.0, 3.0, 1.0, 1e-3});
  for (const auto& shape : std::vector<std::pair<int, int>>{{4, 4}, {6, 4}, {4, 7}}) {
    const MatrixXd M = with_singular_values(shape.first, shape.second, s, gen);
    const VectorXd got = ctl::singular_values(M);
    ASSERT_EQ(got.size(), 4);
    // Backward stable: each σᵢ within a small multiple of eps·σ₁.
    EXPECT_LT((got - s).cwiseAbs().maxCoeff(), 20 * kEps * s(0)) << shape.first << "x" << shape.second;
    EXPECT_NEAR(got.squaredNorm(), M.squaredNorm(), 20 * kEps * M.squaredNorm());
  }
}

TEST(Linalg, SingularValuesOfSmallClosedForms) {
  // [3 0; 4 5]: σ² are the eigenvalues of MᵀM = [25 20; 20 25], so σ = √45, √5.
  const MatrixXd M = (MatrixXd(2, 2) << 3, 0, 4, 5).finished();
  const VectorXd s = ctl::singular_values(M);
  EXPECT_NEAR(s(0), std::sqrt(45.0), 1e-14);
  EXPECT_NEAR(s(1), std::sqrt(5.0), 1e-14);
  // One row: σ₁ = its 2-norm.
  EXPECT_NEAR(ctl::singular_values(MatrixXd(MatrixXd::Constant(1, 4, 2.0)))(0), 4.0, 1e-15);
  // Empty: no values, rank 0, and no tolerance.
  EXPECT_EQ(ctl::singular_values(MatrixXd(0, 3)).size(), 0);
  EXPECT_EQ(ctl::rank(MatrixXd(3, 0)), 0);
  EXPECT_EQ(ctl::default_tolerance(MatrixXd(0, 0)), 0.0);
}

TEST(Linalg, RankNullSpaceAndOrthOfARankDeficientMatrix) {
  std::mt19937 gen(3);
  const MatrixXd M = with_singular_values(5, 6, ctl::vec({4.0, 2.0, 1.0, 0.0, 0.0}), gen);
  EXPECT_EQ(ctl::rank(M), 3);
  EXPECT_EQ(ctl::rank(M, 1.5), 2);  // an explicit tolerance counts σ > tol
  const MatrixXd N = ctl::null_space(M);
  ASSERT_EQ(N.cols(), 3);
  EXPECT_LT((M * N).norm(), 1e-14 * 4.0);
  EXPECT_LT((N.transpose() * N - MatrixXd::Identity(3, 3)).norm(), 1e-14);
  const MatrixXd R = ctl::orth(M);
  ASSERT_EQ(R.rows(), 5);
  ASSERT_EQ(R.cols(), 3);
  EXPECT_LT((R.transpose() * R - MatrixXd::Identity(3, 3)).norm(), 1e-14);
  // The range: projecting M's columns onto span(R) leaves them unchanged.
  EXPECT_LT((R * (R.transpose() * M) - M).norm(), 1e-14 * 4.0);
  EXPECT_EQ(ctl::orth(M, 1.5).cols(), 2);
  EXPECT_EQ(ctl::orth(MatrixXd::Zero(3, 2)).cols(), 0);
  EXPECT_EQ(ctl::null_space(MatrixXd::Zero(3, 2)).cols(), 2);
}

TEST(Linalg, CondIsTheRatioOfTheExtremeSingularValues) {
  std::mt19937 gen(5);
  const MatrixXd M = with_singular_values(4, 4, ctl::vec({1e3, 5.0, 2.0, 0.5}), gen);
  EXPECT_NEAR(ctl::cond(M), 2e3, 2e3 * 1e-12);
  EXPECT_EQ(ctl::cond(MatrixXd::Zero(2, 2)), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(ctl::cond(MatrixXd::Identity(3, 3)), 1.0, 1e-15);
}

TEST(Linalg, RankOfAGradedMatrixUsesTheRelativeDefault) {
  // σ = 1, 1e-8, 1e-17: the last is below max(m, n)·eps·σ₁, the second is not.
  std::mt19937 gen(9);
  const MatrixXd M = with_singular_values(3, 3, ctl::vec({1.0, 1e-8, 1e-17}), gen);
  EXPECT_EQ(ctl::rank(M), 2);
  EXPECT_NEAR(ctl::default_tolerance(M), 3 * kEps, 3 * kEps * 1e-12);
}

}  // namespace
