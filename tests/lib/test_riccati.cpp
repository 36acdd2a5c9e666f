// CARE / DARE: closed forms, the lecture's example (8-12)-(8-19), the CAREX / DAREX benchmark
// cases against high-precision references, and the error paths.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "ctl/errors.hpp"
#include "ctl/riccati.hpp"

#include "benchmark_cases.hpp"
#include "expect_error.hpp"
#include "high_precision.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
constexpr double kEps = std::numeric_limits<double>::epsilon();

MatrixXd riccati_matrix(const nlohmann::json& rows) {
  MatrixXd M(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.at(0).size()));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) M(i, j) = rows.at(i).at(j).get<double>();
  return M;
}

using ctl_test::m1;
using ctl_test::rel_err;

// ---------------------------------------------------------------- closed forms ----------------

TEST(RiccatiCare, ScalarClosedForm) {
  // a x + x a - x² b²/r + q = 0, stabilizing root x = (a r + sqrt(a²r² + b²qr))/b², evaluated
  // as q r / (sqrt(a²r² + b²qr) - a r) when a < 0 to avoid cancellation in the reference itself.
  for (double a : {-3.0, -0.5, 0.0, 0.7, 4.0})
    for (double b : {0.3, 1.0, 2.5})
      for (double q : {0.1, 1.0, 10.0})
        for (double r : {0.01, 1.0, 7.0}) {
          const double s = std::sqrt(a * a * r * r + b * b * q * r);
          const double x = a < 0 ? q * r / (s - a * r) : (a * r + s) / (b * b);
          const MatrixXd X = ctl::care(m1(a), m1(b), m1(q), m1(r));
          EXPECT_NEAR(X(0, 0), x, 16 * kEps * x) << a << " " << b << " " << q << " " << r;
        }
}

TEST(RiccatiCare, DoubleIntegrator) {
  // A = [0 1; 0 0], B = [0; 1], Q = I, R = 1: X = [√3 1; 1 √3], K = [1 √3].
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const ctl::CareResult r = ctl::care_checked(A, B, MatrixXd::Identity(2, 2), m1(1));
  MatrixXd Xe(2, 2);
  Xe << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
  EXPECT_LT(rel_err(r.X, Xe), 16 * kEps);
  EXPECT_NEAR(r.K(0, 0), 1.0, 16 * kEps);
  EXPECT_NEAR(r.K(0, 1), std::sqrt(3.0), 16 * kEps);
  // Closed loop s² + √3 s + 1: poles (-√3 ± i)/2.
  EXPECT_NEAR(r.poles(0).real(), -std::sqrt(3.0) / 2, 1e-14);
  EXPECT_NEAR(std::abs(r.poles(0).imag()), 0.5, 1e-14);
  EXPECT_LT(r.residual, 1e-15);
  EXPECT_GT(r.condition, 1.0);
  EXPECT_LT(r.condition, 100.0);
}

TEST(RiccatiCare, DiagonalSystemDecouples) {
  const Eigen::VectorXd a = (Eigen::VectorXd(4) << -2, 0, 1, 5).finished();
  const Eigen::VectorXd q = (Eigen::VectorXd(4) << 1, 3, 0.5, 2).finished();
  const Eigen::VectorXd r = (Eigen::VectorXd(4) << 1, 0.2, 4, 1e-3).finished();
  const MatrixXd X = ctl::care(a.asDiagonal(), MatrixXd::Identity(4, 4), q.asDiagonal(), r.asDiagonal());
  for (int i = 0; i < 4; ++i) {
    const double x = a(i) * r(i) + std::sqrt(a(i) * a(i) * r(i) * r(i) + q(i) * r(i));
    EXPECT_NEAR(X(i, i), x, 8 * kEps * x);
    for (int j = 0; j < 4; ++j)
      if (j != i) {
        EXPECT_NEAR(X(i, j), 0.0, 1e-14 * X.norm());
      }
  }
}

TEST(RiccatiCare, LectureExample8_12) {
  // x' = x + u (8-12), J = ∫ q x² + r u² dt (8-16): (8-18) reads 2P - P²/r + q = 0, so
  // P = r(1 + sqrt(1 + q/r)), k = P/r (8-17), closed loop (8-14) x' = (1 - k)x = -sqrt(1 + q/r) x,
  // and J = P x(0)² (8-19) equals ∫ (q + r k²) x(0)² e^{2(1-k)t} dt = (q + r k²) x(0)² / (2(k - 1)).
  for (double q : {0.01, 1.0, 100.0})
    for (double r : {0.1, 1.0, 10.0}) {
      const ctl::CareResult res = ctl::care_checked(m1(1), m1(1), m1(q), m1(r));
      const double P = r * (1 + std::sqrt(1 + q / r));
      EXPECT_NEAR(res.X(0, 0), P, 4 * kEps * P);
      EXPECT_NEAR(res.K(0, 0), P / r, 8 * kEps * P / r);
      EXPECT_NEAR(res.poles(0).real(), -std::sqrt(1 + q / r), 1e-13);
      const double k = res.K(0, 0);
      EXPECT_NEAR((q + r * k * k) / (2 * (k - 1)), res.X(0, 0), 1e-12 * P);
    }
  // q = r = 1: P = 1 + √2, the closed-loop pole -√2.
  EXPECT_NEAR(ctl::care(m1(1), m1(1), m1(1), m1(1))(0, 0), 1 + std::sqrt(2.0), 4 * kEps);
}

TEST(RiccatiCare, CrossTermMatchesReducedEquation) {
  // With N the equation equals the N-free one for A - BR⁻¹N', Q - NR⁻¹N' (completing the square).
  std::mt19937 gen(7);
  std::normal_distribution<double> nd;
  const int n = 5, m = 2;
  MatrixXd A(n, n), B(n, m), C(n, n), N(n, m);
  for (auto* M : {&A, &B, &C, &N})
    for (Eigen::Index i = 0; i < M->size(); ++i) M->data()[i] = nd(gen);
  const MatrixXd R = MatrixXd::Identity(m, m) * 2.0;
  const MatrixXd Q = C * C.transpose() + N * R.inverse() * N.transpose();  // makes [Q N; N' R] ⪰ 0
  const ctl::CareResult r = ctl::care_checked(A, B, Q, R, N);
  const MatrixXd Res = A.transpose() * r.X + r.X * A -
                       (r.X * B + N) * R.inverse() * (B.transpose() * r.X + N.transpose()) + Q;
  EXPECT_LT(Res.norm() / r.X.norm(), 1e-13);
  const MatrixXd X2 = ctl::care(A - B * R.inverse() * N.transpose(), B, C * C.transpose(), R);
  EXPECT_LT(rel_err(r.X, X2), 1e-13);
  EXPECT_LT(r.poles.real().maxCoeff(), 0.0);
  EXPECT_LT((r.K - R.inverse() * (B.transpose() * r.X + N.transpose())).norm(), 1e-12 * r.K.norm());
}

TEST(RiccatiCare, IllConditionedRUsesThePencil) {
  // CAREX 2.2-like: R = [1+e 1; 1 1] nearly singular. Compare with the solution of the same
  // equation written with G = B R⁻¹ B' in closed form (R⁻¹ exactly known).
  const double e = 1e-10;
  MatrixXd A(2, 2), B = MatrixXd::Identity(2, 2), R(2, 2);
  A << -0.1, 0, 0, -0.02;
  R << 1 + e, 1, 1, 1;
  const MatrixXd Q = MatrixXd::Identity(2, 2);
  const ctl::CareResult r = ctl::care_checked(A, B, Q, R);
  EXPECT_EQ(r.method, "extended-pencil-qz");
  EXPECT_LT(ctl::care_residual(A, B, Q, R, r.X), 1e-12);
  EXPECT_LT(r.poles.real().maxCoeff(), 0.0);
}

// ---------------------------------------------------------------- near the imaginary axis -----

// CAREX 2.8's structure: A = blockdiag([-ε 1; -1 -ε], [ε 1; -1 ε]), B = ones(4, 1), Q = ones(4, 4),
// R = 1. The difference of the two blocks is an undamped mode that the input and the output reach
// only through the ε coupling: the closed loop's slow pair has Re λ = -ε²/2 (to O(ε⁴)) and X ≈ I.
MatrixXd near_axis_a(double eps) {
  MatrixXd A = MatrixXd::Zero(4, 4);
  A.topLeftCorner(2, 2) << -eps, 1, -1, -eps;
  A.bottomRightCorner(2, 2) << eps, 1, -1, eps;
  return A;
}

// The rule of care near the axis, on that family with ε from 1e-3 to 1e-14 against the 256-bit
// solution: while the slow pair is resolvable (|Re λ| > 10 x the Hamiltonian's resolution
// 10·eps·‖H‖₁) care solves it to the first-order bound condition · n · eps and reports the
// distance (axis_margin, the poles) and a condition estimate of order 1/ε²; below a tenth of the
// resolution it refuses with the StructureError, never returning an X that no double-precision
// method determines (X moves by 1/ε² per unit of rounding in the data's mode damping); in between
// either is right, and a returned X is held to the same bound.
TEST(RiccatiCare, NearAxisSolvedWhileResolvableRefusedBeyond) {
  const MatrixXd B = MatrixXd::Ones(4, 1), Q = MatrixXd::Ones(4, 4);
  for (double eps : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-12, 1e-14}) {
    const MatrixXd A = near_axis_a(eps);
    const ctl_test::CareHp ref = ctl_test::care_hp(A, B, Q, m1(1));
    const double abscissa = ref.closed_loop.real().maxCoeff();
    EXPECT_NEAR(abscissa / (-eps * eps / 2), 1.0, 1e-5) << eps;  // the reference against the asymptotics
    const double normH = 5 + eps;  // ‖[A -G; -Q -A']‖₁: a column of A and one of Q
    const double resolution = 10 * kEps * normH;
    if (std::abs(abscissa) < resolution / 10) {
      EXPECT_THROW_MESSAGE(ctl::care_checked(A, B, Q, m1(1)), ctl::StructureError,
                           "care_checked: no stabilizing solution (Hamiltonian has eigenvalues on the imaginary axis")
          << eps;
      continue;
    }
    try {
      const ctl::CareResult r = ctl::care_checked(A, B, Q, m1(1));
      const double err = rel_err(r.X, ref.X);
      std::printf("[ riccati  ] near axis eps %.0e: error %.2e  cond %.2e  axis_margin %.2e (exact %.2e)\n", eps, err,
                  r.condition, r.axis_margin, std::abs(abscissa) / normH);
      EXPECT_LE(err, std::max(r.condition * 4 * kEps, 1e-14)) << eps;
      EXPECT_GT(r.condition, 0.1 / (eps * eps)) << eps;
      EXPECT_NEAR(r.axis_margin, std::abs(abscissa) / normH, 0.1 * std::abs(abscissa) / normH) << eps;
      EXPECT_NEAR(r.poles.real().maxCoeff(), abscissa, 0.1 * std::abs(abscissa)) << eps;
    } catch (const ctl::StructureError& e) {
      EXPECT_LE(std::abs(abscissa), 10 * resolution) << eps << ": refused although resolvable: " << e.what();
    }
  }
}

TEST(RiccatiCare, UndampedUncontrollableModeIsRefused) {
  // ε = 0: the two blocks are equal, their difference an uncontrollable mode at ±i. No
  // stabilizing solution exists.
  EXPECT_THROW_MESSAGE(ctl::care_checked(near_axis_a(0.0), MatrixXd::Ones(4, 1), MatrixXd::Ones(4, 4), m1(1)),
                       ctl::StructureError, "care_checked: (A, B) is not stabilizable (uncontrollable eigenvalue");
}

// ---------------------------------------------------------------- residuals on random data ----

TEST(RiccatiCare, RandomSystemsResidual) {
  std::mt19937 gen(2024);
  std::normal_distribution<double> nd;
  double worst = 0;
  for (int n : {2, 3, 5, 8, 13, 20, 30, 50}) {
    const int m = std::max(1, n / 3);
    MatrixXd A(n, n), B(n, m), C(n, n);
    for (auto* M : {&A, &B, &C})
      for (Eigen::Index i = 0; i < M->size(); ++i) M->data()[i] = nd(gen);
    const MatrixXd Q = C.transpose() * C;
    const ctl::CareResult r = ctl::care_checked(A, B, Q, MatrixXd::Identity(m, m));
    worst = std::max(worst, r.residual);
    EXPECT_LT(r.residual, 1e-14) << "n = " << n;
    EXPECT_LT(r.poles.real().maxCoeff(), 0.0) << "n = " << n;
    EXPECT_LT((r.X - r.X.transpose()).norm(), kEps * r.X.norm());
    EXPECT_NEAR(r.residual, ctl::care_residual(A, B, Q, MatrixXd::Identity(m, m), r.X), 1e-30);
  }
  std::printf("[ riccati  ] worst relative CARE residual, random n = 2..50: %.2e\n", worst);
}

// ---------------------------------------------------------------- CAREX / DAREX ----------------

// One test per case of tests/data/care_cases.json and dare_cases.json (copied by
// tests/data/extract_riccati_cases.py), in the collection's measures: the forward error
// ‖X - X_ref‖_F/‖X_ref‖_F against the high-precision reference and the relative residual of the
// conventions, each held to max(2 × the better peer, 1e-14) (benchmark_cases.hpp); with no
// peer figure (SciPy failed) the forward error is held to the first-order bound cond · n · eps
// (to 1e-14 for the cases the collection marks "no_solution"). A case of
// tests/data/known_limits.json is held to its entry instead: a documented refusal must throw the
// entry's StructureError, a refusal without an entry fails, and so does a solve of a case whose
// entry says it throws (the entry goes when the solve meets the bar).

// A case's data, its reference and SciPy's figures (-1 where SciPy failed).
struct RiccatiCase {
  MatrixXd A, B, Q, R, Xref;
  double scipy_err, scipy_res;
};

RiccatiCase riccati_case(const nlohmann::json& c) {
  const bool scipy_ok = !c.at("scipy_error").is_null();
  return {riccati_matrix(c.at("A")),
          riccati_matrix(c.at("B")),
          riccati_matrix(c.at("Q")),
          riccati_matrix(c.at("R")),
          riccati_matrix(c.at("X_ref")),
          scipy_ok ? c.at("scipy_error").get<double>() : -1.0,
          scipy_ok ? c.at("scipy_residual").get<double>() : -1.0};
}

class CareBenchmark : public ::testing::TestWithParam<std::string> {};

TEST_P(CareBenchmark, AsAccurateAsTheBetterPeer) {
  const std::string name = GetParam();
  const nlohmann::json& c = ctl_test::benchmark_case("care", name);
  const RiccatiCase k = riccati_case(c);
  const double cond = c.at("cond_est");
  const double octave_err = ctl_test::octave_figure("care", name, "fwd_rel_err");
  const nlohmann::json& limit = ctl_test::known_limit("care", name);
  const bool refusal_documented = !limit.is_null() && limit["outcome"] == "throws";
  ctl::CareResult r;
  try {
    r = ctl::care_checked(k.A, k.B, k.Q, k.R);
  } catch (const ctl::StructureError& e) {
    ASSERT_TRUE(refusal_documented) << name << ": refused without an entry in known_limits.json: " << e.what();
    EXPECT_TRUE(ctl_test::check_thrown("care_checked(A, B, Q, R)", "ctl::StructureError",
                                       limit["message"].get<std::vector<std::string>>(), ctl_test::Thrown::Expected, &e))
        << name;
    return;
  }
  EXPECT_FALSE(refusal_documented) << name << ": solved, but known_limits.json says it throws";
  const double err = rel_err(r.X, k.Xref);
  // "no_solution": the collection expects a refusal, the stored data have a stabilizing solution
  // (X_ref); a solve must meet the issue's bar with the floor 1e-14, not the first-order bound,
  // which at these condition numbers (1e16) would pass any X.
  const double fallback = c.at("expect") == "no_solution" ? 1e-14
                                                           : std::max(cond * static_cast<double>(k.A.rows()) * kEps, 1e-14);
  const double bar = ctl_test::peer_bar(k.scipy_err, octave_err, fallback);
  std::printf(
      "%-22s %4d  error %9.2e (SciPy %9.2e, Octave %9.2e, bar %9.2e)  residual %9.2e (SciPy %9.2e)  cond %9.2e  %s\n",
      name.c_str(), static_cast<int>(k.A.rows()), err, k.scipy_err, octave_err, bar, r.residual, k.scipy_res,
      r.condition, r.method.c_str());
  if (!limit.is_null()) {
    EXPECT_LE(err, 2.0 * limit["ours"].get<double>()) << name << ": above the documented limit";
  } else {
    EXPECT_LE(err, bar) << name;
  }
  EXPECT_LE(r.residual, ctl_test::peer_bar(k.scipy_res, -1.0, 1e-14)) << name;
  // "either" (carex_2.5 at eps = 0 and 1e-12): the stored data's Hamiltonian has its eigenvalues
  // on the axis up to rounding; solved, the report must flag it through the condition estimate.
  if (c.at("expect") == "either") {
    EXPECT_GT(r.condition, 1e8) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Collection, CareBenchmark, ::testing::ValuesIn(ctl_test::benchmark_case_names("care")),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return ctl_test::gtest_case_name(info.param);
                         });

class DareBenchmark : public ::testing::TestWithParam<std::string> {};

TEST_P(DareBenchmark, AsAccurateAsTheBetterPeer) {
  const std::string name = GetParam();
  const RiccatiCase k = riccati_case(ctl_test::benchmark_case("dare", name));
  const nlohmann::json& limit = ctl_test::known_limit("dare", name);
  const ctl::DareResult r = ctl::dare_checked(k.A, k.B, k.Q, k.R);
  const double err = rel_err(r.X, k.Xref);
  const double octave_err = ctl_test::octave_figure("dare", name, "fwd_rel_err");
  const double bar = ctl_test::peer_bar(k.scipy_err, octave_err, 1e-14);
  std::printf("%-28s %4d  error %9.2e (SciPy %9.2e, Octave %9.2e, bar %9.2e)  residual %9.2e (SciPy %9.2e)\n",
              name.c_str(), static_cast<int>(k.A.rows()), err, k.scipy_err, octave_err, bar, r.residual, k.scipy_res);
  if (!limit.is_null()) {
    EXPECT_LE(err, 2.0 * limit["ours"].get<double>()) << name << ": above the documented limit";
  } else {
    EXPECT_LE(err, bar) << name;
  }
  EXPECT_LE(r.residual, ctl_test::peer_bar(k.scipy_res, -1.0, 1e-14)) << name;
  EXPECT_LT(r.poles.cwiseAbs().maxCoeff(), 1.0) << name;
}

INSTANTIATE_TEST_SUITE_P(Collection, DareBenchmark, ::testing::ValuesIn(ctl_test::benchmark_case_names("dare")),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return ctl_test::gtest_case_name(info.param);
                         });

// ---------------------------------------------------------------- DARE closed forms ----------

TEST(RiccatiDare, ScalarClosedForm) {
  // x = a²x - a²b²x²/(r + b²x) + q  <=>  b²x² + (r(1 - a²) - qb²)x - qr = 0, positive root.
  for (double a : {-2.0, 0.3, 1.0, 1.5})
    for (double b : {0.5, 1.0, 3.0})
      for (double q : {0.2, 1.0})
        for (double r : {0.1, 1.0, 5.0}) {
          const double p = r * (1 - a * a) - q * b * b;
          const double x = (-p + std::sqrt(p * p + 4 * b * b * q * r)) / (2 * b * b);
          EXPECT_NEAR(ctl::dare(m1(a), m1(b), m1(q), m1(r))(0, 0), x, 16 * kEps * x) << a << b << q << r;
        }
}

TEST(RiccatiDare, CrossTermAndGain) {
  std::mt19937 gen(11);
  std::normal_distribution<double> nd;
  const int n = 4, m = 2;
  MatrixXd A(n, n), B(n, m), C(n, n), N(n, m);
  for (auto* M : {&A, &B, &C, &N})
    for (Eigen::Index i = 0; i < M->size(); ++i) M->data()[i] = 0.7 * nd(gen);
  const MatrixXd R = MatrixXd::Identity(m, m);
  const MatrixXd Q = C * C.transpose() + N * N.transpose();
  const ctl::DareResult r = ctl::dare_checked(A, B, Q, R, N);
  const MatrixXd S = R + B.transpose() * r.X * B;
  const MatrixXd F = B.transpose() * r.X * A + N.transpose();
  const MatrixXd Res = A.transpose() * r.X * A - r.X - F.transpose() * S.inverse() * F + Q;
  EXPECT_LT(Res.norm() / r.X.norm(), 1e-13);
  EXPECT_LT((r.K - S.inverse() * F).norm(), 1e-12 * r.K.norm());
  EXPECT_LT(r.poles.cwiseAbs().maxCoeff(), 1.0);
}

// ---------------------------------------------------------------- error paths ----------------

TEST(RiccatiCare, ErrorPaths) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  EXPECT_THROW_MESSAGE(ctl::care(A, B, I2, m1(-1)), ctl::ValueError, "care: R must be symmetric positive definite");
  EXPECT_THROW_MESSAGE(ctl::care(A, B, I2, m1(0)), ctl::ValueError, "R must be symmetric positive");
  MatrixXd Rind(2, 2);
  Rind << 1, 2, 2, 1;  // symmetric, indefinite
  EXPECT_THROW_MESSAGE(ctl::care(A, I2, I2, Rind), ctl::ValueError, "R must be symmetric positive");
  MatrixXd Qns(2, 2);
  Qns << 1, 0.5, 0, 1;
  EXPECT_THROW_MESSAGE(ctl::care(A, B, Qns, m1(1)), ctl::ValueError, "care: Q must be symmetric");
  // Unstable uncontrollable mode: A = diag(1, -1), B = [0; 1].
  MatrixXd Au(2, 2), Bu(2, 1);
  Au << 1, 0, 0, -1;
  Bu << 0, 1;
  EXPECT_THROW_MESSAGE(ctl::care(Au, Bu, I2, m1(1)), ctl::StructureError, "not stabilizable");
  // Stabilisable but undetectable on the axis: A = 0, Q = 0 -> Hamiltonian eigenvalues 0.
  EXPECT_THROW_MESSAGE(ctl::care(m1(0), m1(1), m1(0), m1(1)), ctl::StructureError,
                       "care: no stabilizing solution (Hamiltonian has eigenvalues on the imaginary axis");
  EXPECT_THROW_MESSAGE(ctl::care(A, MatrixXd::Ones(3, 1), I2, m1(1)), ctl::DimensionError, "care: B");
  EXPECT_THROW_MESSAGE(ctl::care(A, B, MatrixXd::Identity(3, 3), m1(1)), ctl::DimensionError, "care: Q must be 2x2");
  EXPECT_THROW_MESSAGE(ctl::care(A, B, I2, I2), ctl::DimensionError, "care: R must be 1x1");
  MatrixXd An = A;
  An(0, 0) = std::nan("");
  EXPECT_THROW_MESSAGE(ctl::care(An, B, I2, m1(1)), ctl::ValueError, "care: A must be finite");
  // Cross term making [Q N; N' R] indefinite.
  EXPECT_THROW_MESSAGE(ctl::care(A, B, I2, m1(1), MatrixXd::Constant(2, 1, 3.0)), ctl::ValueError,
                       "[Q N; N' R] must be positive semidefinite");
  EXPECT_THROW_MESSAGE(ctl::care(A, B, I2, m1(1), MatrixXd::Ones(2, 2)), ctl::DimensionError, "care: N must be 2x1");
}

TEST(RiccatiDare, ErrorPaths) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  MatrixXd Au(2, 2), Bu(2, 1);
  Au << 2, 0, 0, 0.5;
  Bu << 0, 1;
  EXPECT_THROW_MESSAGE(ctl::dare(Au, Bu, I2, m1(1)), ctl::StructureError, "dare: (A, B) is not stabilizable");
  EXPECT_THROW_MESSAGE(ctl::dare(Au, Bu, I2, m1(-1)), ctl::ValueError,
                       "dare: R must be symmetric positive semidefinite");
  // A on the unit circle with Q = 0: pencil eigenvalues on the circle.
  EXPECT_THROW_MESSAGE(ctl::dare(m1(1), m1(1), m1(0), m1(1)), ctl::StructureError, "unit circle");
}

}  // namespace
