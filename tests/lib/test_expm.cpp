// Unit tests of expm / expm_taylor (4-2)-(4-8): closed forms, the lecture's matrices, the
// benchmark collection copied into tests/data/expm_cases.json, and the error paths.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "ctl/errors.hpp"
#include "ctl/expm.hpp"

#include "benchmark_cases.hpp"
#include "expect_error.hpp"
#include "json_values.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
constexpr double kEps = std::numeric_limits<double>::epsilon();

using ctl_test::rel_err;

double factorial(int k) {
  double f = 1.0;
  for (int j = 2; j <= k; ++j) f *= j;
  return f;
}

MatrixXd rotation_generator(double theta) {
  MatrixXd A(2, 2);
  A << 0.0, theta, -theta, 0.0;
  return A;
}

// The lecture's 演習5-3 / 演習7 matrix (eigenvalues 1, -1 (double), -2).
MatrixXd lecture_A4() {
  MatrixXd A(4, 4);
  A << 0, 1, 3, -1,  //
      0, -1, -2, 2,  //
      -1, 0, -2, -1, //
      -1, 0, -3, 0;
  return A;
}

// 演習4-1: A = [0 1; -1 -1].
MatrixXd exercise41_A() {
  MatrixXd A(2, 2);
  A << 0, 1, -1, -1;
  return A;
}

// Closed form of e^{At} for 演習4-1: eigenvalues σ ± iω with σ = -1/2, ω = √3/2, so
// e^{At} = e^{σt} [cos(ωt) I + sin(ωt)/ω (A - σI)].
MatrixXd exercise41_closed_form(double t) {
  const double sigma = -0.5, omega = std::sqrt(3.0) / 2.0;
  const MatrixXd I = MatrixXd::Identity(2, 2);
  return std::exp(sigma * t) *
         (std::cos(omega * t) * I + std::sin(omega * t) / omega * (exercise41_A() - sigma * I));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Error paths.

TEST(Expm, RejectsEmptyNonSquareAndNonFinite) {
  EXPECT_THROW(ctl::expm(MatrixXd()), ctl::DimensionError);
  EXPECT_THROW(ctl::expm(MatrixXd::Zero(2, 3)), ctl::DimensionError);
  MatrixXd A = MatrixXd::Identity(3, 3);
  A(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ctl::expm(A), ctl::ValueError);
  A(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ctl::expm(A), ctl::ValueError);
  EXPECT_THROW_MESSAGE(ctl::expm(MatrixXd::Zero(2, 3)), ctl::DimensionError, "^expm: A must be square (got 2x3)$");
}

TEST(ExpmTaylor, RejectsBadArguments) {
  EXPECT_THROW(ctl::expm_taylor(MatrixXd::Zero(2, 3), 3), ctl::DimensionError);
  EXPECT_THROW(ctl::expm_taylor(MatrixXd(), 3), ctl::DimensionError);
  EXPECT_THROW(ctl::expm_taylor(MatrixXd::Identity(2, 2), -1), ctl::ValueError);
  MatrixXd A = MatrixXd::Identity(2, 2);
  A(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ctl::expm_taylor(A, 3), ctl::ValueError);
}

// ---------------------------------------------------------------------------------------------
// Exact special cases.

TEST(Expm, ZeroMatrixIsIdentity) {
  for (int n : {1, 3, 7}) EXPECT_EQ(ctl::expm(MatrixXd::Zero(n, n)), MatrixXd::Identity(n, n));
}

TEST(Expm, OneByOneAndDiagonalAreExact) {
  MatrixXd a(1, 1);
  a << 2.5;
  EXPECT_EQ(ctl::expm(a)(0, 0), std::exp(2.5));
  a << -745.0;  // e^-745 is subnormal: no underflow to zero through scaling
  EXPECT_EQ(ctl::expm(a)(0, 0), std::exp(-745.0));
  const Eigen::VectorXd d = (Eigen::VectorXd(4) << -3.0, 0.0, 1e-3, 40.0).finished();
  const MatrixXd E = ctl::expm(d.asDiagonal().toDenseMatrix());
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(E(i, j), i == j ? std::exp(d(i)) : 0.0);
}

// ---------------------------------------------------------------------------------------------
// Closed forms.

TEST(Expm, RotationsMatchCosSin) {
  // e^{[0 θ; -θ 0]} = [cos θ  sin θ; -sin θ  cos θ]; the squarings amplify rounding, so the best
  // attainable relative error is about θ·u (the condition number is θ).
  for (double theta : {1.0, 100.0, 1e4}) {
    MatrixXd ref(2, 2);
    ref << std::cos(theta), std::sin(theta), -std::sin(theta), std::cos(theta);
    const double err = rel_err(ctl::expm(rotation_generator(theta)), ref);
    EXPECT_LE(err, 4 * kEps * theta) << "theta = " << theta;
  }
}

TEST(Expm, NilpotentIsTheFiniteSeries) {
  // Strictly upper triangular N (integers, so the powers are exact): N^4 = 0 and
  // e^N = I + N + N²/2 + N³/6.
  MatrixXd N(4, 4);
  N << 0, 3, -2, 7,  //
      0, 0, 5, -1,   //
      0, 0, 0, 4,    //
      0, 0, 0, 0;
  const MatrixXd N2 = N * N, N3 = N2 * N;
  const MatrixXd ref = MatrixXd::Identity(4, 4) + N + N2 / 2.0 + N3 / 6.0;
  const MatrixXd E = ctl::expm(N);
  EXPECT_LE(rel_err(E, ref), 4 * kEps);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j) EXPECT_EQ(E(i, j), 0.0);
  // The transpose (strictly lower triangular) gives the transposed result.
  EXPECT_LE(rel_err(ctl::expm(N.transpose()), ref.transpose()), 4 * kEps);
}

TEST(Expm, JordanBlocksAreEntrywiseAccurate) {
  // J = λI + N (n = 6): e^{Jt} has entries e^{λt} t^k / k! on the k-th superdiagonal.
  const int n = 6;
  for (double lambda : {-50.0, 20.0}) {
    for (double t : {1.0, 0.3}) {
      MatrixXd J = lambda * MatrixXd::Identity(n, n);
      for (int i = 0; i + 1 < n; ++i) J(i, i + 1) = 1.0;
      const MatrixXd E = ctl::expm(J * t);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          if (j < i) {
            EXPECT_EQ(E(i, j), 0.0);
            continue;
          }
          const int k = j - i;
          const double ref = std::exp(lambda * t) * std::pow(t, k) / factorial(k);
          EXPECT_NEAR(E(i, j), ref, 100 * kEps * std::abs(ref)) << "lambda " << lambda << " t " << t << " k " << k;
        }
      }
    }
  }
}

TEST(Expm, LectureFourByFourRepeatedEigenvalue) {
  // 演習5-3 / 演習7: eigenvalues 1, -1, -1, -2. Reference: mpmath 1.2.1 mp.expm at 50 digits
  // (printed to 20 significant digits); entry (2,1) is exactly zero (the structure of A keeps
  // it so; mpmath gives 7e-58).
  MatrixXd ref(4, 4);
  ref << 0.60042359910627195134, 0.50321472440805501349, 1.5967410640836954910, -1.1316527482140362316,
      0.0, 0.36787944117144232160, -2.3504023872876029138, 2.3504023872876029138,
      -0.23254415793482962970, -0.13533528323661269189, 0.31421901190299060906, -0.41142788660120754687,
      -0.23254415793482962970, -0.13533528323661269189, -2.4040628165560546263, 2.3068539418578376885;
  const MatrixXd A = lecture_A4();
  const MatrixXd E = ctl::expm(A);
  EXPECT_LE(rel_err(E, ref), 8 * kEps) << E;
  // (4-5): e^{A} e^{-A} = I.
  EXPECT_LE((E * ctl::expm(-A) - MatrixXd::Identity(4, 4)).norm(), 50 * kEps);
  // The (2,2) entry is e^{-1} (mpmath above).
  EXPECT_NEAR(E(1, 1), std::exp(-1.0), 4 * kEps);
}

TEST(Expm, Exercise41AtZeroAndAtOneTenth) {
  const MatrixXd A = exercise41_A();
  // 1) t = 0: e^{A·0} = I exactly (4-4).
  EXPECT_EQ(ctl::expm(0.0 * A), MatrixXd::Identity(2, 2));
  // e^{At} against the closed form at t = 0.1 and at a few other times.
  for (double t : {0.1, 1.0, 5.0}) EXPECT_LE(rel_err(ctl::expm(A * t), exercise41_closed_form(t)), 8 * kEps) << t;
  // 3) (e^{At})^{-1} = e^{-At} (4-5).
  const MatrixXd E = ctl::expm(0.1 * A);
  EXPECT_LE((E.partialPivLu().solve(MatrixXd::Identity(2, 2)) - ctl::expm(-0.1 * A)).norm(), 8 * kEps);
}

TEST(ExpmTaylor, Exercise41TermsForFivePercent) {
  // 演習4-1 2): the truncated series I + At + ... + (At)^n/n! at t = 0.1 against e^{At}.
  // Smallest n with error ≤ 5 %: n = 1 for the relative Frobenius error (0.63 %), n = 2 for
  // the largest entrywise relative error (n = 1 misses the (1,2) entry, 0.1 against 0.09500,
  // by 5.26 %). Derived independently with mpmath (errors 0.1242, 0.00635, 0.000173 in norm;
  // 1.0, 0.0526, 0.000181 entrywise, for n = 0, 1, 2).
  const MatrixXd At = 0.1 * exercise41_A();
  const MatrixXd E = ctl::expm(At);
  int n_norm = -1, n_entry = -1;
  for (int n = 0; n <= 10 && (n_norm < 0 || n_entry < 0); ++n) {
    const MatrixXd T = ctl::expm_taylor(At, n);
    const double norm_err = rel_err(T, E);
    const double entry_err = ((T - E).array() / E.array()).abs().maxCoeff();
    if (n_norm < 0 && norm_err <= 0.05) n_norm = n;
    if (n_entry < 0 && entry_err <= 0.05) n_entry = n;
    if (n == 1) {
      EXPECT_NEAR(norm_err, 0.00634879, 1e-7);
      EXPECT_NEAR(entry_err, 0.0525863, 1e-6);
    }
  }
  EXPECT_EQ(n_norm, 1);
  EXPECT_EQ(n_entry, 2);
}

TEST(ExpmTaylor, SeriesTermsAreExactForSmallCases) {
  const MatrixXd A = exercise41_A();
  EXPECT_EQ(ctl::expm_taylor(A, 0), MatrixXd::Identity(2, 2));
  EXPECT_EQ(ctl::expm_taylor(A, 1), MatrixXd::Identity(2, 2) + A);
  EXPECT_EQ(ctl::expm_taylor(A, 2), MatrixXd::Identity(2, 2) + A + A * A / 2.0);
  // High order at a small argument converges to e^{At}.
  EXPECT_LE(rel_err(ctl::expm_taylor(0.5 * A, 30), exercise41_closed_form(0.5)), 4 * kEps);
}

TEST(Expm, DerivativeIsAExpAt) {
  // (4-7) d/dt e^{At} = A e^{At}, by a central difference with step h (error O(h²) + O(u/h)).
  const double h = 1e-5;
  for (const MatrixXd& A : {exercise41_A(), lecture_A4()}) {
    for (double t : {0.1, 1.0}) {
      const MatrixXd dE = (ctl::expm(A * (t + h)) - ctl::expm(A * (t - h))) / (2 * h);
      const MatrixXd AE = A * ctl::expm(A * t);
      EXPECT_LE(rel_err(dE, AE), 1e-8) << "t = " << t;
    }
  }
}

TEST(Expm, IntegralByAugmentedMatrix) {
  // (4-8) A ∫₀ᵗ e^{Aτ} dτ = e^{At} - I. The integral is the (1,2) block of
  // exp([A I; 0 0] t) = [e^{At}  ∫₀ᵗ e^{Aτ}dτ; 0  I] (Van Loan 1978).
  for (const MatrixXd& A : {exercise41_A(), lecture_A4()}) {
    const Eigen::Index n = A.rows();
    for (double t : {0.1, 2.0}) {
      MatrixXd M = MatrixXd::Zero(2 * n, 2 * n);
      M.topLeftCorner(n, n) = A * t;
      M.topRightCorner(n, n) = MatrixXd::Identity(n, n) * t;
      const MatrixXd X = ctl::expm(M);
      const MatrixXd Eat = ctl::expm(A * t);
      EXPECT_LE(rel_err(X.topLeftCorner(n, n), Eat), 20 * kEps);
      EXPECT_LE((X.bottomRightCorner(n, n) - MatrixXd::Identity(n, n)).norm(), 4 * kEps);
      EXPECT_LE((X.bottomLeftCorner(n, n)).norm(), 4 * kEps);
      EXPECT_LE(rel_err(A * X.topRightCorner(n, n), Eat - MatrixXd::Identity(n, n)), 50 * kEps) << "t = " << t;
    }
  }
  // For 演習4-1's A (invertible) the integral also equals A⁻¹(e^{At} - I).
  const MatrixXd A = exercise41_A();
  MatrixXd M = MatrixXd::Zero(4, 4);
  M.topLeftCorner(2, 2) = A;
  M.topRightCorner(2, 2) = MatrixXd::Identity(2, 2);
  const MatrixXd integral = ctl::expm(M).topRightCorner(2, 2);
  EXPECT_LE(rel_err(integral, A.partialPivLu().solve(exercise41_closed_form(1.0) - MatrixXd::Identity(2, 2))),
            20 * kEps);
}

TEST(Expm, StiffLowerTriangularDoesNotOverflow) {
  // SciPy issue 19584 (SciPy 1.9-1.11 return NaN): exact e^{-247.04...} ≈ 5e-108 entries.
  MatrixXd A(2, 2);
  A << -247.044225955, 0.0, 6283.1853, -6283.1853;
  const MatrixXd E = ctl::expm(A);
  const double l1 = A(0, 0), l2 = A(1, 1);
  MatrixXd ref(2, 2);  // lower triangular closed form: (2,1) = a21 (e^{l1} - e^{l2}) / (l1 - l2)
  ref << std::exp(l1), 0.0, A(1, 0) * (std::exp(l1) - std::exp(l2)) / (l1 - l2), std::exp(l2);
  ASSERT_TRUE(E.allFinite());
  EXPECT_LE(rel_err(E, ref), 4 * kEps);
}

// A badly scaled similarity D R D⁻¹ of a well-scaled R with a closed-form exponential,
// R = aI + K with K skew-symmetric (Rodrigues: e^K = I + sin φ/φ K + (1 - cos φ)/φ² K², φ = ‖ω‖),
// D = diag(1, 2^30, 2^-30): the entries span 1e-9 .. 1e18. The balancing inside expm undoes D
// exactly (powers of 2), so D⁻¹ e^{DRD⁻¹} D comes out at the rounding level of e^R; without it
// the extra squarings leave a relative error of 3.4e-12 (measured before the balancing was added).
TEST(Expm, BalancingUndoesAnExactBadScaling) {
  const double a = -0.3, w1 = 0.7, w2 = -1.1, w3 = 0.4;
  MatrixXd K(3, 3);
  K << 0.0, -w3, w2, w3, 0.0, -w1, -w2, w1, 0.0;
  const double phi = std::sqrt(w1 * w1 + w2 * w2 + w3 * w3);
  const MatrixXd ref = std::exp(a) * (MatrixXd::Identity(3, 3) + std::sin(phi) / phi * K +
                                      (1 - std::cos(phi)) / (phi * phi) * (K * K));
  const MatrixXd R = a * MatrixXd::Identity(3, 3) + K;
  const Eigen::Vector3d d(1.0, std::ldexp(1.0, 30), std::ldexp(1.0, -30));
  const MatrixXd A = d.asDiagonal() * R * d.cwiseInverse().asDiagonal();  // exact
  const MatrixXd E = ctl::expm(A);
  ASSERT_TRUE(E.allFinite());
  const MatrixXd back = d.cwiseInverse().asDiagonal() * E * d.asDiagonal();  // exact
  EXPECT_LE(rel_err(back, ref), 50 * kEps);
  EXPECT_LE(rel_err(ctl::expm(R), ref), 50 * kEps);  // the well-scaled route, for comparison
}

// ---------------------------------------------------------------------------------------------
// The benchmark collection (Burkardt, Moler-Van Loan, Ward, Al-Mohy-Higham, SciPy issues,
// SLICOT), copied with its high-precision references into tests/data/expm_cases.json by
// scripts/expm_cases_from_benchmarks.py.

// One test per case: ‖E - E_ref‖_F / ‖E_ref‖_F (the collection's rel_err) held to
// max(2 × the better peer, 1e-14), or to the case's entry in tests/data/known_limits.json.
class ExpmBenchmark : public ::testing::TestWithParam<std::string> {};

TEST_P(ExpmBenchmark, AsAccurateAsTheBetterPeer) {
  const std::string name = GetParam();
  const nlohmann::json& c = ctl_test::benchmark_case("expm", name);
  const MatrixXd A = ctl_test::mat(c.at("A"));
  const MatrixXd ref = ctl_test::mat(c.at("E"));
  ASSERT_TRUE(ref.allFinite()) << name;
  const double scipy_err = c.at("scipy_rel_err").is_null() ? -1.0 : c.at("scipy_rel_err").get<double>();
  const double octave_err = ctl_test::octave_figure("expm", name, "rel_err");
  const nlohmann::json& limit = ctl_test::known_limit("expm", name);
  const MatrixXd E = ctl::expm(A);
  EXPECT_TRUE(E.allFinite()) << name << ": non-finite result where the reference is finite";
  const double err = rel_err(E, ref);
  // No peer figure (SciPy returns NaN on gh19584): the first-order bound 50 · cond · eps.
  const double bar = ctl_test::peer_bar(scipy_err, octave_err, 50 * kEps * std::max(1.0, c.at("cond").get<double>()));
  std::printf("%-42s %4d  error %9.2e (SciPy %9.2e, Octave %9.2e, bar %9.2e)  cond %9.2e\n", name.c_str(),
              static_cast<int>(A.rows()), err, scipy_err, octave_err, bar, c.at("cond").get<double>());
  if (!limit.is_null()) {
    EXPECT_LE(err, 2.0 * limit["ours"].get<double>()) << name << ": above the documented limit";
  } else {
    EXPECT_LE(err, bar) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Collection, ExpmBenchmark, ::testing::ValuesIn(ctl_test::benchmark_case_names("expm")),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return ctl_test::gtest_case_name(info.param);
                         });
