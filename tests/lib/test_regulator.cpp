// Unit tests of lqr / dlqr / lqe / dlqe (8-12)-(8-19), (9-17)-(9-20): closed forms (scalar, double
// integrator, the lecture's x' = x + u), the optimal cost (8-19) against an independent Lyapunov
// evaluation, the cross term, duality of filter and regulator, random systems up to n = 50, and
// every error path.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "ctl/errors.hpp"
#include "ctl/regulator.hpp"
#include "ctl/response.hpp"
#include "ctl/riccati.hpp"
#include "ctl/state_space.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kEps = std::numeric_limits<double>::epsilon();

using ctl_test::m1;
using ctl_test::randn;

// ---------------------------------------------------------------- closed forms --------------------

TEST(Lqr, LectureScalarExample8_12) {
  // x' = x + u (8-12), J = ∫(q x² + r u²): 2S - S²/r + q = 0 → S = r + √(r² + qr), k = S/r,
  // closed loop x' = (1 - k)x (8-14) with 1 - k = -√(1 + q/r).
  for (double q : {0.1, 1.0, 100.0})
    for (double r : {0.01, 1.0, 10.0}) {
      const ctl::LqrResult d = ctl::lqr(m1(1), m1(1), m1(q), m1(r));
      const double S = r + std::sqrt(r * r + q * r);
      EXPECT_NEAR(d.S(0, 0), S, 16 * kEps * S);
      EXPECT_NEAR(d.K(0, 0), S / r, 16 * kEps * S / r);
      EXPECT_NEAR(d.poles(0).real(), -std::sqrt(1 + q / r), 1e-13 * std::sqrt(1 + q / r));
      EXPECT_EQ(d.poles(0).imag(), 0.0);
    }
}

TEST(Lqr, DoubleIntegratorClosedForm) {
  // A = [0 1; 0 0], b = [0; 1], Q = diag(q1, q2), r: K = [√(q1/r), √(q2/r + 2√(q1/r))].
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  for (double q1 : {1.0, 9.0})
    for (double q2 : {0.0, 1.0})
      for (double r : {0.25, 1.0}) {
        MatrixXd Q = MatrixXd::Zero(2, 2);
        Q.diagonal() << q1, q2;
        const ctl::LqrResult d = ctl::lqr(A, B, Q, m1(r));
        const double k1 = std::sqrt(q1 / r), k2 = std::sqrt(q2 / r + 2 * k1);
        EXPECT_NEAR(d.K(0, 0), k1, 1e-14 * k1);
        EXPECT_NEAR(d.K(0, 1), k2, 1e-14 * k2);
      }
}

TEST(Lqr, OptimalCostIsX0SX0) {
  // (8-19): J = x₀'Sx₀. Independently J = x₀'Wx₀ with W = ∫e^{Ac't}(Q + K'RK)e^{Act}dt, the
  // solution of the Lyapunov equation Ac'W + WAc + Q + K'RK = 0 (Ac = A - BK), and by
  // integrating the simulated cost with the trapezoidal rule.
  MatrixXd A(4, 4), b(4, 1);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;  // 演習8-2
  b << 0, 0, 1, 0;
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = m1(1);
  const ctl::LqrResult d = ctl::lqr(A, b, Q, R);
  const MatrixXd Ac = A - b * d.K;
  const MatrixXd W = ctl::lyap(Ac.transpose(), Q + d.K.transpose() * R * d.K);
  EXPECT_LT((W - d.S).norm() / d.S.norm(), 1e-12);
  const VectorXd x0 = (VectorXd(4) << 1, -0.5, 0.25, 2).finished();
  const ctl::StateSpace cl = ctl::ss(Ac, MatrixXd::Zero(4, 1), MatrixXd::Identity(4, 4), MatrixXd::Zero(4, 1));
  const VectorXd t = VectorXd::LinSpaced(40001, 0.0, 40.0);
  const ctl::Response z = ctl::initial(cl, x0, t);
  double J = 0.0;
  for (Eigen::Index k = 0; k + 1 < t.size(); ++k) {
    auto cost = [&](Eigen::Index i) {
      const VectorXd x = z.y.row(i).transpose();
      const double u = -(d.K * x)(0);
      return x.dot(Q * x) + R(0, 0) * u * u;
    };
    J += 0.5 * (t(k + 1) - t(k)) * (cost(k) + cost(k + 1));
  }
  const double J_star = x0.dot(d.S * x0);
  EXPECT_NEAR(J, J_star, 1e-6 * J_star);
}

TEST(Lqr, CrossTermMatchesTheReducedProblem) {
  // J = ∫(x'Qx + u'Ru + 2x'Nu): with u = v - R⁻¹N'x it is the N-free problem of
  // (A - BR⁻¹N', B, Q - NR⁻¹N', R), so K = K̃ + R⁻¹N' and the same S.
  std::mt19937 gen(5);
  const int n = 5, m = 2;
  const MatrixXd A = randn(n, n, gen), B = randn(n, m, gen);
  const MatrixXd N = 0.3 * randn(n, m, gen);
  MatrixXd R = randn(m, m, gen);
  R = R * R.transpose() + MatrixXd::Identity(m, m);
  const MatrixXd Q = MatrixXd::Identity(n, n) + N * R.inverse() * N.transpose();
  const ctl::LqrResult d = ctl::lqr(A, B, Q, R, N);
  const MatrixXd RiNt = R.llt().solve(N.transpose());
  const ctl::LqrResult e = ctl::lqr(A - B * RiNt, B, Q - N * RiNt, R);
  EXPECT_LT((d.S - e.S).norm() / e.S.norm(), 1e-12);
  EXPECT_LT((d.K - (e.K + RiNt)).norm() / d.K.norm(), 1e-12);
  EXPECT_LT(d.poles.real().maxCoeff(), 0.0);
}

TEST(Lqr, RandomSystemsResidualAndStability) {
  std::mt19937 gen(2024);
  for (int n : {2, 5, 10, 20, 50}) {
    const int m = std::max(1, n / 4);
    const MatrixXd A = randn(n, n, gen) / std::sqrt(static_cast<double>(n)), B = randn(n, m, gen);
    const MatrixXd Q = MatrixXd::Identity(n, n), R = MatrixXd::Identity(m, m);
    const ctl::LqrResult d = ctl::lqr(A, B, Q, R);
    EXPECT_LT(ctl::care_residual(A, B, Q, R, d.S), 1e-14) << n;
    EXPECT_LT((d.K - B.transpose() * d.S).norm(), 1e-12 * d.K.norm()) << n;
    EXPECT_LT(d.poles.real().maxCoeff(), 0.0) << n;
    // The poles are eig(A - BK), sorted by real part.
    for (Eigen::Index i = 1; i < d.poles.size(); ++i) EXPECT_LE(d.poles(i - 1).real(), d.poles(i).real());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(d.S).eigenvalues()(0), 0.0) << n;
  }
}

TEST(Lqr, StateSpaceOverloadDispatchesOnSampleTime) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -2, -3;
  B << 0, 1;
  const MatrixXd Q = MatrixXd::Identity(2, 2);
  const ctl::StateSpace sc = ctl::ss(A, B, MatrixXd::Identity(2, 2), MatrixXd::Zero(2, 1));
  EXPECT_LT((ctl::lqr(sc, Q, m1(1)).K - ctl::lqr(A, B, Q, m1(1)).K).norm(), 1e-15);
  const ctl::StateSpace sd = ctl::c2d(sc, 0.1);
  EXPECT_LT((ctl::lqr(sd, Q, m1(1)).K - ctl::dlqr(sd.A, sd.B, Q, m1(1)).K).norm(), 1e-15);
}

// ---------------------------------------------------------------- discrete LQR --------------------

TEST(Dlqr, StateSpaceOverloadSolvesTheDare) {
  // A sampled unstable plant (poles 0.5 ± 1.5j, continuous), ZOH at Ts = 0.05, two inputs.
  MatrixXd A(3, 3), B(3, 2);
  A << 0, 1, 0, -2.5, 1, 0.3, 0.2, 0, -4;
  B << 0, 0, 1, 0, 0.5, 1;
  const ctl::StateSpace sd = ctl::c2d(ctl::ss(A, B, MatrixXd::Identity(3, 3), MatrixXd::Zero(3, 2)), 0.05);
  MatrixXd Q(3, 3), R(2, 2);
  Q << 2, 0.5, 0, 0.5, 1, 0, 0, 0, 0.1;
  R << 1, 0.2, 0.2, 0.5;
  const ctl::LqrResult d = ctl::dlqr(sd, Q, R);
  const MatrixXd& S = d.S;
  const MatrixXd& F = sd.A;
  const MatrixXd& G = sd.B;
  // DARE residual S = F'SF - F'SG(R + G'SG)⁻¹G'SF + Q and the gain K = (R + G'SG)⁻¹G'SF.
  const MatrixXd H = R + G.transpose() * S * G;
  const MatrixXd GSF = G.transpose() * S * F;
  const MatrixXd residual = F.transpose() * S * F - GSF.transpose() * H.ldlt().solve(GSF) + Q - S;
  EXPECT_LT(residual.norm(), 1e-11 * S.norm());
  EXPECT_LT((d.K - H.ldlt().solve(GSF)).norm(), 1e-11 * d.K.norm());
  EXPECT_LT((S - S.transpose()).norm(), 1e-12 * S.norm());
  // Closed loop inside the unit circle, and the same answer as the (A, B) form and lqr(sys).
  for (Eigen::Index i = 0; i < d.poles.size(); ++i) EXPECT_LT(std::abs(d.poles(i)), 1.0);
  EXPECT_LT((d.K - ctl::dlqr(F, G, Q, R).K).norm(), 1e-14 * d.K.norm());
  EXPECT_LT((d.K - ctl::lqr(sd, Q, R).K).norm(), 1e-14 * d.K.norm());
  // A continuous model is refused (lqr designs for it).
  EXPECT_THROW_MESSAGE(ctl::dlqr(ctl::ss(A, B, MatrixXd::Identity(3, 3), MatrixXd::Zero(3, 2)), Q, R), ctl::ValueError,
                       "dlqr: sys must be discrete");
}

TEST(Dlqr, ScalarClosedForm) {
  // S = a²S - a²b²S²/(r + b²S) + q ⇔ b²S² + (r(1 - a²) - qb²)S - qr = 0; k = abS/(r + b²S).
  for (double a : {-1.5, 0.5, 1.0, 2.0})
    for (double b : {0.5, 2.0})
      for (double q : {0.1, 1.0})
        for (double r : {0.2, 3.0}) {
          const double p = r * (1 - a * a) - q * b * b;
          const double w = std::sqrt(p * p + 4 * b * b * q * r);  // the positive root, without cancellation:
          const double S = p > 0 ? 2 * q * r / (p + w) : (w - p) / (2 * b * b);
          const ctl::LqrResult d = ctl::dlqr(m1(a), m1(b), m1(q), m1(r));
          EXPECT_NEAR(d.S(0, 0), S, 64 * kEps * S);
          EXPECT_NEAR(d.K(0, 0), a * b * S / (r + b * b * S), 64 * kEps * std::abs(a * b * S / (r + b * b * S)));
          EXPECT_LT(std::abs(d.poles(0)), 1.0);
        }
}

TEST(Dlqr, SampledLqrApproachesContinuousAsTsShrinks) {
  // The DARE of the ZOH-sampled plant with weights Q·Ts, R·Ts tends to the CARE as Ts → 0.
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 1, 2;  // (8-6)
  B << 0, 1;
  const MatrixXd Q = MatrixXd::Identity(2, 2);
  const ctl::LqrResult c = ctl::lqr(A, B, Q, m1(1));
  double previous = 1e9;
  for (double Ts : {0.1, 0.01, 0.001}) {
    const ctl::StateSpace sd = ctl::c2d(ctl::ss(A, B, MatrixXd::Identity(2, 2), MatrixXd::Zero(2, 1)), Ts);
    const ctl::LqrResult d = ctl::dlqr(sd.A, sd.B, Q * Ts, m1(Ts));
    const double gap = (d.K - c.K).norm() / c.K.norm();
    EXPECT_LT(gap, previous);
    EXPECT_LT(gap, 5 * Ts);
    previous = gap;
  }
}

// ---------------------------------------------------------------- Kalman gains --------------------

TEST(Lqe, ScalarClosedForm) {
  // x' = ax + v, y = x + w: 2aP - P²/r + q = 0 → P = ar + √(a²r² + qr), L = P/r (9-19), (9-20).
  for (double a : {-2.0, 0.0, 1.0})
    for (double q : {0.5, 4.0})
      for (double r : {0.1, 1.0}) {
        const double s = std::sqrt(a * a * r * r + q * r);
        const double P = a < 0 ? q * r / (s - a * r) : a * r + s;
        const ctl::LqeResult f = ctl::lqe(m1(a), m1(1), m1(1), m1(q), m1(r));
        EXPECT_NEAR(f.P(0, 0), P, 16 * kEps * P);
        EXPECT_NEAR(f.L(0, 0), P / r, 16 * kEps * P / r);
        EXPECT_NEAR(f.poles(0).real(), a - P / r, 1e-13 * std::abs(a - P / r));
      }
}

TEST(Lqe, DualOfTheRegulator) {
  // (9-20) is (8-18) for (A', C', GQG', R): L = K', P = S.
  std::mt19937 gen(9);
  const int n = 6, p = 2, q = 3;
  const MatrixXd A = randn(n, n, gen) / std::sqrt(6.0), G = randn(n, q, gen), C = randn(p, n, gen);
  MatrixXd Qn = randn(q, q, gen);
  Qn = Qn * Qn.transpose();
  const MatrixXd Rn = (VectorXd(2) << 0.5, 2.0).finished().asDiagonal();
  const ctl::LqeResult f = ctl::lqe(A, G, C, Qn, Rn);
  const ctl::LqrResult d = ctl::lqr(A.transpose(), C.transpose(), G * Qn * G.transpose(), Rn);
  // Two routes to the same P with rounding at the residual level: they may differ by about
  // twice the condition number times eps (here cond ≈ 870).
  const double cond = ctl::care_checked(A.transpose(), C.transpose(), G * Qn * G.transpose(), Rn).condition;
  ASSERT_LT(cond, 1e4);
  EXPECT_LT((f.L - d.K.transpose()).norm() / f.L.norm(), 4 * cond * kEps);
  EXPECT_LT((f.P - d.S).norm() / f.P.norm(), 4 * cond * kEps);
  // Residual of (9-20) evaluated here.
  const MatrixXd Res = A * f.P + f.P * A.transpose() - f.P * C.transpose() * Rn.inverse() * C * f.P +
                       G * Qn * G.transpose();
  EXPECT_LT(Res.norm() / (f.P.norm() * A.norm()), 1e-13);
  EXPECT_LT(f.poles.real().maxCoeff(), 0.0);
}

TEST(Lqe, CorrelatedNoise) {
  // With E[vw'] = N: L = (PC' + GN)R⁻¹, P from the CARE of (A', C', GQG', R, GN).
  MatrixXd A(2, 2), G = MatrixXd::Identity(2, 2), C(1, 2);
  A << 0, 1, -1, -0.2;
  C << 1, 0;
  const MatrixXd Qn = MatrixXd::Identity(2, 2), Rn = m1(1.0);
  MatrixXd N(2, 1);
  N << 0.2, 0.1;
  const ctl::LqeResult f = ctl::lqe(A, G, C, Qn, Rn, N);
  const MatrixXd X = ctl::care(A.transpose(), C.transpose(), G * Qn * G.transpose(), Rn, G * N);
  EXPECT_LT((f.P - X).norm() / X.norm(), 1e-14);
  EXPECT_LT((f.L - (X * C.transpose() + G * N) * Rn.inverse()).norm() / f.L.norm(), 1e-14);
}

TEST(Dlqe, ScalarClosedFormAndCovariances) {
  // x[k+1] = a x[k] + v, y = x + w: P = a²Z + q, Z = P - P²/(P + r), M = P/(P + r).
  const double a = 0.9, q = 0.5, r = 2.0;
  const ctl::DlqeResult f = ctl::dlqe(m1(a), m1(1), m1(1), m1(q), m1(r));
  // P² + (r(1 - a²) - q)P - qr = 0.
  const double p = r * (1 - a * a) - q, P = (-p + std::sqrt(p * p + 4 * q * r)) / 2;
  EXPECT_NEAR(f.P(0, 0), P, 1e-14 * P);
  EXPECT_NEAR(f.M(0, 0), P / (P + r), 1e-14);
  EXPECT_NEAR(f.Z(0, 0), P * r / (P + r), 1e-14);
  EXPECT_NEAR(f.L(0, 0), a * P / (P + r), 1e-14);
  EXPECT_NEAR(f.poles(0).real(), a * r / (P + r), 1e-14);
  EXPECT_NEAR(a * a * f.Z(0, 0) + q, f.P(0, 0), 1e-14);
}

// ---------------------------------------------------------------- errors --------------------------

TEST(RegulatorErrors, NotStabilizable) {
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;  // the unstable mode 1 is not reached by B
  B << 0, 1;
  EXPECT_THROW_MESSAGE(ctl::lqr(A, B, MatrixXd::Identity(2, 2), m1(1)), ctl::StructureError, "lqr", "not stabilizable");
  EXPECT_THROW(ctl::dlqr(2 * A, B, MatrixXd::Identity(2, 2), m1(1)), ctl::StructureError);
}

TEST(RegulatorErrors, NotDetectableNamesTheFilterPair) {
  MatrixXd A(2, 2), C(1, 2);
  A << 1, 0, 0, -1;
  C << 0, 1;  // the unstable mode is unobservable
  EXPECT_THROW_MESSAGE(ctl::lqe(A, MatrixXd::Identity(2, 2), C, MatrixXd::Identity(2, 2), m1(1)), ctl::StructureError,
                       "lqe: (C, A) is not detectable");
  EXPECT_THROW_MESSAGE(ctl::dlqe(2 * A, MatrixXd::Identity(2, 2), C, MatrixXd::Identity(2, 2), m1(1)),
                       ctl::StructureError, "dlqe: (C, A) is not detectable");
}

TEST(RegulatorErrors, Weights) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  EXPECT_THROW_MESSAGE(ctl::lqr(A, B, I2, m1(-1)), ctl::ValueError, "lqr: R must be");
  EXPECT_THROW_MESSAGE(ctl::lqr(A, B, -I2, m1(1)), ctl::ValueError, "lqr: Q must be symmetric positive semidefinite");
  MatrixXd Qns = I2;
  Qns(0, 1) = 1;
  EXPECT_THROW(ctl::lqr(A, B, Qns, m1(1)), ctl::ValueError);
  EXPECT_THROW(ctl::lqe(A, I2, B.transpose(), -I2, m1(1)), ctl::ValueError);
  EXPECT_THROW(ctl::dlqr(A, B, -I2, m1(1)), ctl::ValueError);
  MatrixXd N(2, 1);
  N << 5, 5;  // [Q N; N' R] indefinite
  EXPECT_THROW(ctl::lqr(A, B, I2, m1(1), N), ctl::ValueError);
}

TEST(RegulatorErrors, SizesAndNaN) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  EXPECT_THROW(ctl::lqr(A, B, MatrixXd::Identity(3, 3), m1(1)), ctl::DimensionError);
  EXPECT_THROW(ctl::lqr(A, MatrixXd::Ones(3, 1), I2, m1(1)), ctl::DimensionError);
  EXPECT_THROW(ctl::lqr(A, B, I2, I2), ctl::DimensionError);
  EXPECT_THROW(ctl::lqe(A, I2, MatrixXd::Ones(1, 3), I2, m1(1)), ctl::DimensionError);
  EXPECT_THROW(ctl::lqe(A, I2, B.transpose(), m1(1), m1(1)), ctl::DimensionError);
  EXPECT_THROW(ctl::dlqe(A, I2, B.transpose(), I2, I2), ctl::DimensionError);
  MatrixXd An = A;
  An(1, 1) = std::nan("");
  EXPECT_THROW(ctl::lqr(An, B, I2, m1(1)), ctl::ValueError);
  EXPECT_THROW(ctl::dlqe(An, I2, B.transpose(), I2, m1(1)), ctl::ValueError);
  EXPECT_THROW(ctl::lqr(A, B, I2, m1(std::numeric_limits<double>::infinity())), ctl::ValueError);
}

}  // namespace
