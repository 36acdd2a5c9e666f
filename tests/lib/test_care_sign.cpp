// The sign-function path of care() for small systems (n <= 8): agreement with the ordered Schur
// method on seeded random systems, the fall-back near the imaginary axis, the reported method.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "ctl/errors.hpp"
#include "ctl/riccati.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
constexpr double kEps = std::numeric_limits<double>::epsilon();

using ctl_test::m1;
using ctl_test::randn;

// The same CARE solved by the ordered Schur method: (A, B, Q) embedded in a system with 9 more,
// decoupled states (A = -I, B = 0, Q = I there, so X = diag(X₀, I/2)), too large for the sign
// function. Returns the report of the embedded equation; X₀ is its leading block.
ctl::CareResult schur_report(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  const Index n = A.rows(), e = 9;
  MatrixXd Ae = MatrixXd::Zero(n + e, n + e), Be = MatrixXd::Zero(n + e, B.cols()), Qe = MatrixXd::Zero(n + e, n + e);
  Ae.topLeftCorner(n, n) = A;
  Ae.bottomRightCorner(e, e) = -MatrixXd::Identity(e, e);
  Be.topRows(n) = B;
  Qe.topLeftCorner(n, n) = Q;
  Qe.bottomRightCorner(e, e).setIdentity();
  return ctl::care_checked(Ae, Be, Qe, R);
}

TEST(CareSign, AgreesWithSchurOnRandomSystems) {
  // Random systems (unscaled A, Q = C'C) take the sign path unless a closed-loop eigenvalue
  // comes within 1e-2·‖H‖₁ of the axis; either way the answer must match the Schur method's.
  std::mt19937 gen(4711);
  int sign_path = 0, total = 0;
  for (int n = 1; n <= 8; ++n) {
    for (int trial = 0; trial < 3; ++trial) {
      const Index m = 1 + trial % 2;
      const MatrixXd A = randn(n, n, gen), B = randn(n, m, gen), C = randn(n, n, gen);
      const MatrixXd Q = C.transpose() * C, R = MatrixXd::Identity(m, m);
      const ctl::CareResult sign = ctl::care_checked(A, B, Q, R);
      const ctl::CareResult schur = schur_report(A, B, Q, R);
      ASSERT_EQ(schur.method, "hamiltonian-schur");
      ASSERT_TRUE(sign.method == "hamiltonian-sign" || sign.method == "hamiltonian-schur") << sign.method;
      sign_path += sign.method == "hamiltonian-sign";
      ++total;
      const MatrixXd Xschur = schur.X.topLeftCorner(n, n);
      const double schur_res = ctl::care_residual(A, B, Q, R, Xschur);
      const bool agree = (sign.X - Xschur).norm() <= 1e-10 * Xschur.norm();
      EXPECT_TRUE(agree || sign.residual <= 4 * std::max(schur_res, kEps))
          << "n = " << n << ", trial " << trial << ": ‖ΔX‖/‖X‖ = " << (sign.X - Xschur).norm() / Xschur.norm()
          << ", residual " << sign.residual << " vs Schur " << schur_res;
      EXPECT_NEAR(sign.residual, ctl::care_residual(A, B, Q, R, sign.X), 1e-30);
      EXPECT_EQ((sign.X - sign.X.transpose()).norm(), 0.0);
      EXPECT_LT(sign.poles.real().maxCoeff(), 0.0);
    }
  }
  std::printf("[ riccati  ] sign path taken in %d of %d random systems\n", sign_path, total);
  EXPECT_GE(2 * sign_path, total);
}

TEST(CareSign, ReportsThePathAndTheAxisMargin) {
  // Scalar a = 2, b = q = r = 1: H = [2 -1; -1 -2] needs no balancing, ‖H‖₁ = 3, the closed
  // loop is -√5, so the axis margin is √5/3 and X = 2 + √5.
  const ctl::CareResult r = ctl::care_checked(m1(2), m1(1), m1(1), m1(1));
  EXPECT_EQ(r.method, "hamiltonian-sign");
  EXPECT_NEAR(r.X(0, 0), 2 + std::sqrt(5.0), 4 * kEps * r.X(0, 0));
  EXPECT_NEAR(r.axis_margin, std::sqrt(5.0) / 3, 1e-14);
  // The shapes of BM_lqr/4 take the sign path; above 8 states the Schur method solves.
  std::mt19937 gen(2004);
  for (int n : {4, 8, 9}) {
    const MatrixXd A = randn(n, n, gen) / std::sqrt(static_cast<double>(n)), B = randn(n, 1, gen);
    const ctl::CareResult rn = ctl::care_checked(A, B, MatrixXd::Identity(n, n), m1(1));
    EXPECT_EQ(rn.method, n <= 8 ? "hamiltonian-sign" : "hamiltonian-schur") << "n = " << n;
    EXPECT_LT(rn.residual, 1e-15) << "n = " << n;
  }
}

TEST(CareSign, NearTheImaginaryAxisTheSchurMethodSolves) {
  // a = 0, q = 1e-20: H has eigenvalues ±1e-10 (relative margin about 1e-10 < 1e-2): the sign
  // iteration converges, its solution is not trusted, the Schur method returns X = √q.
  const ctl::CareResult r = ctl::care_checked(m1(0), m1(1), m1(1e-20), m1(1));
  EXPECT_EQ(r.method, "hamiltonian-schur");
  EXPECT_NEAR(r.X(0, 0), 1e-10, 1e-10 * 1e-12);
  EXPECT_LT(r.axis_margin, 1e-8);
  // An undamped oscillator, controllable, but unobservable by Q = 0: H = [A -G; 0 -A'] keeps
  // the eigenvalues ±i on the axis, the sign iteration cannot converge and care() throws the
  // Schur path's error.
  MatrixXd A(2, 2), Bc(2, 1);
  A << 0, 1, -1, 0;
  Bc << 0, 1;
  const MatrixXd Q = MatrixXd::Zero(2, 2);
  EXPECT_THROW_MESSAGE(ctl::care(A, Bc, Q, m1(1)), ctl::StructureError,
                       "care: no stabilizing solution (Hamiltonian has eigenvalues on the imaginary axis");
}

}  // namespace
