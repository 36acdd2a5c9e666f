// Poles, zeros, stability, controllability and observability (chapter 5 and chapter 7).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <string>

#include <ctl/ctl.hpp>

#include "expect_error.hpp"

namespace {

using cd = std::complex<double>;

Eigen::MatrixXd zero11() { return Eigen::MatrixXd::Zero(1, 1); }

// Compares two sets of complex numbers given sorted by (real, imag) as pole/zero return them.
void expect_same_points(const Eigen::VectorXcd& got, const std::vector<cd>& want, double tol) {
  ASSERT_EQ(got.size(), static_cast<Eigen::Index>(want.size())) << "got " << got.transpose();
  std::vector<cd> w = want;
  std::sort(w.begin(), w.end(), [](cd a, cd b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  for (std::size_t i = 0; i < w.size(); ++i)
    EXPECT_LT(std::abs(got(static_cast<Eigen::Index>(i)) - w[i]), tol) << "point " << i << ": " << got.transpose();
}

// 演習5-3 / 演習7: the 4x4 coefficient matrix.
Eigen::MatrixXd exercise7_A() {
  Eigen::MatrixXd A(4, 4);
  A << 0, 1, 3, -1,  //
      0, -1, -2, 2,  //
      -1, 0, -2, -1, //
      -1, 0, -3, 0;
  return A;
}

// ---------------------------------------------------------------------------------------------
// Lecture examples (7-1), (7-15)-(7-18)

TEST(AnalysisLecture, Example7_1IsUncontrollableAndUnobservable) {
  Eigen::MatrixXd A(2, 2), b(2, 1), c(1, 2);
  A << 1, 1, 0, 2;
  b << 1, 0;
  c << 1, -1;
  // (7-5): (b, Ab) = [1 1; 0 0]; (7-12): (c; cA) = [1 -1; 1 -1].
  Eigen::MatrixXd W(2, 2), O(2, 2);
  W << 1, 1, 0, 0;
  O << 1, -1, 1, -1;
  EXPECT_EQ(ctl::ctrb(A, b), W);
  EXPECT_EQ(ctl::obsv(A, c), O);
  EXPECT_EQ(ctl::controllable_rank(A, b), 1);
  EXPECT_EQ(ctl::observable_rank(A, c), 1);
  EXPECT_FALSE(ctl::is_controllable(A, b));
  EXPECT_FALSE(ctl::is_observable(A, c));
  // The uncontrollable mode is x2' = 2x2 (unstable), and the unobservable direction (1, 1)
  // is the eigenvector of λ = 2 (7-4): neither stabilizable nor detectable.
  EXPECT_FALSE(ctl::is_stabilizable(A, b));
  EXPECT_FALSE(ctl::is_detectable(A, c));
  // The staircase exposes the uncontrollable mode 2 in its last block.
  const ctl::ControllabilityStaircase st = ctl::controllability_staircase(A, b);
  EXPECT_EQ(st.ncont, 1);
  EXPECT_NEAR(st.A(1, 1), 2.0, 1e-14);
  EXPECT_EQ(st.A(1, 0), 0.0);
  EXPECT_EQ(st.B(1, 0), 0.0);
}

TEST(AnalysisLecture, Example7_15NotControllableButStabilizable) {
  Eigen::MatrixXd A(2, 2), b(2, 1), W(2, 2);
  A << 1, 0, 0, -1;
  b << 1, 0;
  W << 1, 1, 0, 0;  // (7-16)
  EXPECT_EQ(ctl::ctrb(A, b), W);
  EXPECT_FALSE(ctl::is_controllable(A, b));
  EXPECT_EQ(ctl::controllable_rank(A, b), 1);
  EXPECT_TRUE(ctl::is_stabilizable(A, b));
  // With the input on the stable state instead, the unstable x1 is out of reach.
  EXPECT_FALSE(ctl::is_stabilizable(A, Eigen::Vector2d(0, 1)));
}

TEST(AnalysisLecture, ClosedLoop7_17Has7_18Poles) {
  Eigen::MatrixXd A(2, 2), b(2, 1);
  A << 1, 0, 0, -1;
  b << 1, 0;
  for (double k1 : {-1.0, 0.5, 1.0, 3.0, 10.0}) {
    Eigen::MatrixXd K(1, 2);
    K << k1, 0;  // (7-17): u = -(k1 0) x
    const ctl::StateSpace cl = ctl::ss(A - b * K, b, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 1));
    expect_same_points(ctl::pole(cl), {cd(1 - k1, 0), cd(-1, 0)}, 1e-14);  // (7-18)
    EXPECT_EQ(ctl::is_stable(cl), k1 > 1.0) << "k1 = " << k1;
  }
}

TEST(AnalysisLecture, CompanionControllabilityMatrixIsUnitAntiTriangular) {
  // (7-10), (7-11): ctrb of (7-7) has ones on the anti-diagonal and zeros above it, so its
  // determinant is the sign of the reversal permutation, (-1)^(n(n-1)/2).
  std::mt19937 gen(711);
  std::uniform_real_distribution<double> coef(-2.0, 2.0);
  for (int n = 1; n <= 8; ++n) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    A.diagonal(1).setOnes();
    for (int j = 0; j < n; ++j) A(n - 1, j) = coef(gen);
    const Eigen::MatrixXd W = ctl::ctrb(A, Eigen::VectorXd::Unit(n, n - 1));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i + j < n - 1) {
          EXPECT_EQ(W(i, j), 0.0) << n << " " << i << " " << j;
        } else if (i + j == n - 1) {
          EXPECT_EQ(W(i, j), 1.0) << n << " " << i << " " << j;
        }
      }
    const double sign = ((n * (n - 1) / 2) % 2 == 0) ? 1.0 : -1.0;
    EXPECT_NEAR(W.determinant(), sign, 1e-9 * std::max(1.0, W.norm())) << "n = " << n;
    // A_{ij} below the anti-diagonal are the polynomials of (7-10): A²B's last entry.
    if (n >= 3) {
      EXPECT_NEAR(W(n - 1, 2), A(n - 1, n - 2) + A(n - 1, n - 1) * A(n - 1, n - 1), 1e-14);
    }
    EXPECT_TRUE(ctl::is_controllable(A, Eigen::VectorXd::Unit(n, n - 1)));
  }
}

TEST(AnalysisLecture, DualityOfControllabilityAndObservabilityMatrices) {
  // (7-19): ctrb(A, B)ᵀ = obsv(Aᵀ, Bᵀ); (7-21): the dual swaps the two properties.
  std::mt19937 gen(719);
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(5, 5), B(5, 2), C(1, 5);
  for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = g(gen);
  for (Eigen::Index i = 0; i < B.size(); ++i) B(i) = g(gen);
  for (Eigen::Index i = 0; i < C.size(); ++i) C(i) = g(gen);
  EXPECT_EQ(ctl::ctrb(A, B).transpose(), ctl::obsv(A.transpose(), B.transpose()));
  const ctl::StateSpace sys = ctl::ss(A, B, C, Eigen::MatrixXd::Zero(1, 2));
  const ctl::StateSpace d = ctl::dual(sys);
  EXPECT_EQ(ctl::obsv(d.A, d.C), ctl::ctrb(A, B).transpose());
  EXPECT_EQ(ctl::controllable_rank(sys.A, sys.B), ctl::observable_rank(d.A, d.C));
  // An uncontrollable pair becomes an unobservable one.
  Eigen::MatrixXd A2(2, 2), b2(2, 1);
  A2 << 1, 1, 0, 2;
  b2 << 1, 0;
  EXPECT_FALSE(ctl::is_observable(A2.transpose(), b2.transpose()));
  EXPECT_FALSE(ctl::is_detectable(A2.transpose(), b2.transpose()));
}

// ---------------------------------------------------------------------------------------------
// 演習7 (and 演習5-3): the characteristic polynomial, by hand / sympy, is
//   det(sI - A) = s⁴ + 3s³ + s² - 3s - 2 = (s - 1)(s + 1)²(s + 2),
// with a 2x2 Jordan block at -1 (so the double pole scatters like sqrt(eps)).

TEST(AnalysisExercise7, CharacteristicPolynomialAndPoles) {
  const Eigen::MatrixXd A = exercise7_A();
  Eigen::VectorXd exact(5);
  exact << 1, 3, 1, -3, -2;
  EXPECT_LT((ctl::charpoly(A) - exact).cwiseAbs().maxCoeff(), 1e-12);
  const ctl::StateSpace sys = ctl::ss(A, Eigen::VectorXd::Unit(4, 0), Eigen::RowVectorXd::Unit(4, 0), zero11());
  const Eigen::VectorXcd p = ctl::pole(sys);
  // Simple poles to 1e-12; the double pole within 1e-6 (≈ sqrt(eps)·‖A‖ scatter).
  ASSERT_EQ(p.size(), 4);
  EXPECT_LT(std::abs(p(0) - cd(-2, 0)), 1e-12);
  EXPECT_LT(std::abs(p(1) - cd(-1, 0)), 1e-6);
  EXPECT_LT(std::abs(p(2) - cd(-1, 0)), 1e-6);
  EXPECT_LT(std::abs(p(3) - cd(1, 0)), 1e-12);
  EXPECT_LT((ctl::poly(p) - exact).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_FALSE(ctl::is_stable(sys));  // the pole at +1
}

TEST(AnalysisExercise7, ControllabilityAndObservability) {
  const Eigen::MatrixXd A = exercise7_A();
  const Eigen::VectorXd b1 = Eigen::VectorXd::Unit(4, 0), b2 = Eigen::VectorXd::Unit(4, 2);
  const Eigen::RowVectorXd c1 = Eigen::RowVectorXd::Unit(4, 1), c2 = Eigen::RowVectorXd::Unit(4, 0);
  // Item 1: (A, b1) has rank 2 (ctrb rows 3 and 4 equal, row 2 zero: computed exactly with
  // sympy), (A, b2) is controllable (det ctrb = 4).
  EXPECT_EQ(ctl::controllable_rank(A, b1), 2);
  EXPECT_FALSE(ctl::is_controllable(A, b1));
  EXPECT_EQ(ctl::controllable_rank(A, b2), 4);
  EXPECT_TRUE(ctl::is_controllable(A, b2));
  EXPECT_NEAR(ctl::ctrb(A, b2).determinant(), 4.0, 1e-12);
  EXPECT_EQ(ctl::rank(ctl::ctrb(A, b1)), 2);
  // Item 2: (c1, A) has rank 2 (obsv rows repeat: c1A² = c1), (c2, A) is observable.
  EXPECT_EQ(ctl::observable_rank(A, c1), 2);
  EXPECT_FALSE(ctl::is_observable(A, c1));
  EXPECT_EQ(ctl::observable_rank(A, c2), 4);
  EXPECT_TRUE(ctl::is_observable(A, c2));
  Eigen::MatrixXd O1(4, 4);
  O1 << 0, 1, 0, 0, 0, -1, -2, 2, 0, 1, 0, 0, 0, -1, -2, 2;
  EXPECT_EQ(ctl::obsv(A, c1), O1);
  // Stabilisable / detectable: the uncontrollable modes of (A, b1) are {1, -1} (the pole at +1
  // cannot be moved: not stabilizable); the unobservable modes of (c1, A) are {-1, -2} (c1 sees
  // exactly the poles ±1 of -2/(s² - 1)): not observable, but detectable.
  EXPECT_FALSE(ctl::is_stabilizable(A, b1));
  EXPECT_TRUE(ctl::is_detectable(A, c1));
  EXPECT_TRUE(ctl::is_stabilizable(A, b2));
  EXPECT_TRUE(ctl::is_detectable(A, c2));
  const ctl::ControllabilityStaircase st = ctl::controllability_staircase(A, b1);
  const Eigen::VectorXcd unc = Eigen::EigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(st.A.bottomRightCorner(2, 2))).eigenvalues();
  EXPECT_LT((ctl::poly(unc) - Eigen::Vector3d(1, 0, -1)).cwiseAbs().maxCoeff(), 1e-12);  // s² - 1
}

TEST(AnalysisExercise7, TransferFunctionsPolesAndZeros) {
  // Item 3 (sympy, c·adj(sI - A)·b over det(sI - A)):
  //   (c1,b1): 0
  //   (c1,b2): -2(s+1)(s+2)/det = -2/(s² - 1)
  //   (c2,b1): (s-1)(s+1)(s+3)/det = (s+3)/(s² + 3s + 2)
  //   (c2,b2): (3s² + 4s - 3)/(s⁴ + 3s³ + s² - 3s - 2)   (nothing cancels)
  const Eigen::MatrixXd A = exercise7_A();
  const Eigen::MatrixXd b[2] = {Eigen::VectorXd::Unit(4, 0), Eigen::VectorXd::Unit(4, 2)};
  const Eigen::MatrixXd c[2] = {Eigen::RowVectorXd::Unit(4, 1), Eigen::RowVectorXd::Unit(4, 0)};
  auto reduced = [](int i, int j, cd s) -> cd {
    if (i == 0 && j == 0) return 0.0;
    if (i == 0 && j == 1) return -2.0 / (s * s - 1.0);
    if (i == 1 && j == 0) return (s + 3.0) / (s * s + 3.0 * s + 2.0);
    return (3.0 * s * s + 4.0 * s - 3.0) / (s * s * s * s + 3.0 * s * s * s + s * s - 3.0 * s - 2.0);
  };
  // The numerators c·adj(sI - A)·b before cancellation (sympy), in the order (c1,b1), (c1,b2),
  // (c2,b1), (c2,b2).
  const Eigen::VectorXd unreduced[4] = {Eigen::VectorXd::Zero(1), Eigen::Vector3d(-2, -6, -4),
                                        Eigen::Vector4d(1, 3, -1, -3), Eigen::Vector3d(3, 4, -3)};
  const cd points[] = {cd(0.3, 0.7), cd(-0.4, 2.0), cd(2.5, -1.0)};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const ctl::StateSpace sys = ctl::ss(A, b[j], c[i], zero11());
      const ctl::TransferFunction G = ctl::ss2tf(sys);
      for (cd s : points)
        EXPECT_LT(std::abs(G(s) - reduced(i, j, s)), 1e-12 * std::max(1.0, std::abs(reduced(i, j, s))))
            << "c" << i + 1 << " b" << j + 1 << " at " << s;
      // ss2tf keeps the unreduced form c·adj(sI - A)·b / det(sI - A): its denominator is the
      // characteristic polynomial, so the poles of item 4 ii) before cancellation are item 4 i).
      EXPECT_LT((G.den - ctl::charpoly(A)).cwiseAbs().maxCoeff(), 1e-12);
      const Eigen::VectorXd num = ctl::trim_leading_zeros(G.num, 1e-12);
      const Eigen::VectorXd& want = unreduced[2 * i + j];
      ASSERT_EQ(num.size(), want.size()) << "c" << i + 1 << " b" << j + 1 << ": " << G.num.transpose();
      EXPECT_LT((num - want).cwiseAbs().maxCoeff(), 1e-12) << "c" << i + 1 << " b" << j + 1;
    }
  // Invariant zeros of the four models: the numerators before cancellation.
  auto zeros = [&](int i, int j) { return ctl::zero(ctl::ss(A, b[j], c[i], zero11())); };
  EXPECT_EQ(zeros(0, 0).size(), 0);  // G ≡ 0: the pencil is singular with no invariant zero
  expect_same_points(zeros(0, 1), {cd(-2, 0), cd(-1, 0)}, 1e-10);
  expect_same_points(zeros(1, 0), {cd(-3, 0), cd(-1, 0), cd(1, 0)}, 1e-10);
  const double r13 = std::sqrt(13.0);
  expect_same_points(zeros(1, 1), {cd((-2 - r13) / 3, 0), cd((-2 + r13) / 3, 0)}, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Poles and stability

TEST(AnalysisPoles, TransferFunctionPolesAreRootsOfDenominator) {
  const ctl::TransferFunction G{Eigen::Vector2d(1, 1), Eigen::Vector4d(1, 4, 6, 4)};  // (s+2)(s²+2s+2)
  expect_same_points(ctl::pole(G), {cd(-2, 0), cd(-1, -1), cd(-1, 1)}, 1e-12);
  EXPECT_TRUE(ctl::is_stable(G));
  expect_same_points(ctl::zero(G), {cd(-1, 0)}, 1e-15);
  // 演習5-2: s³ + s² + s - 1 has one root with Re > 0; s⁵ + s⁴ + s³ + s² + s + 1 has roots on
  // the imaginary axis (±i, and (s+1)(s²+s+1)(s²-s+1)): neither is asymptotically stable.
  EXPECT_FALSE(ctl::is_stable(ctl::TransferFunction{Eigen::VectorXd::Ones(1), Eigen::Vector4d(1, 1, 1, -1)}));
  Eigen::VectorXd d6 = Eigen::VectorXd::Ones(6);
  EXPECT_FALSE(ctl::is_stable(ctl::TransferFunction{Eigen::VectorXd::Ones(1), d6}));
  // Constant and zero numerators have no finite zeros.
  EXPECT_EQ(ctl::zero(ctl::TransferFunction{Eigen::VectorXd::Constant(1, 5.0), Eigen::Vector2d(1, 1)}).size(), 0);
  EXPECT_EQ(ctl::zero(ctl::TransferFunction{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)}).size(), 0);
}

TEST(AnalysisPoles, ComplexPairsSortedAndConjugate) {
  Eigen::MatrixXd A(3, 3);
  A << -1, 2, 0, -2, -1, 0, 0, 0, -0.5;
  const Eigen::VectorXcd p = ctl::pole(ctl::ss(A, Eigen::Vector3d(1, 0, 1), Eigen::RowVector3d(1, 1, 1), zero11()));
  expect_same_points(p, {cd(-1, -2), cd(-1, 2), cd(-0.5, 0)}, 1e-14);
  EXPECT_EQ(p(0), std::conj(p(1)));
  EXPECT_LT(p(0).imag(), 0.0);
}

TEST(AnalysisPoles, StabilityBoundaryTolerance) {
  // Documented boundary: Re p >= -1e-10·max(1, |p|) is "not stable". An undamped oscillator
  // (±i, rounding puts Re at ~1e-16) and a pole at -1e-12 are not stable; -1e-9 is stable.
  Eigen::MatrixXd osc(2, 2);
  osc << 0, 1, -1, 0;
  const Eigen::MatrixXd b = Eigen::Vector2d(0, 1), c = Eigen::RowVector2d(1, 0);
  EXPECT_FALSE(ctl::is_stable(ctl::ss(osc, b, c, zero11())));
  EXPECT_FALSE(ctl::is_stable(ctl::ss(Eigen::MatrixXd::Constant(1, 1, -1e-12), Eigen::MatrixXd::Ones(1, 1),
                                      Eigen::MatrixXd::Ones(1, 1), zero11())));
  EXPECT_TRUE(ctl::is_stable(ctl::ss(Eigen::MatrixXd::Constant(1, 1, -1e-9), Eigen::MatrixXd::Ones(1, 1),
                                     Eigen::MatrixXd::Ones(1, 1), zero11())));
  EXPECT_TRUE(ctl::is_stable(ctl::ss(osc - 0.01 * Eigen::MatrixXd::Identity(2, 2), b, c, zero11())));
  // An uncontrollable mode on the imaginary axis is not stabilizable (closed region of (7-6)).
  Eigen::MatrixXd A3 = Eigen::MatrixXd::Zero(3, 3);
  A3.topLeftCorner(2, 2) = osc;
  A3(2, 2) = -1;
  EXPECT_FALSE(ctl::is_stabilizable(A3, Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(ctl::is_stabilizable(A3, Eigen::Vector3d(0, 1, 1)));
}

TEST(AnalysisPoles, DiscreteStabilityUsesUnitCircle) {
  Eigen::MatrixXd A(2, 2);
  A << 0.5, 1, 0, -0.9;
  const Eigen::MatrixXd b = Eigen::Vector2d(0, 1), c = Eigen::RowVector2d(1, 0);
  EXPECT_TRUE(ctl::is_stable(ctl::ss(A, b, c, zero11(), 0.1)));
  EXPECT_FALSE(ctl::is_stable(ctl::ss(A, b, c, zero11())));  // continuous: +0.5 is unstable
  Eigen::MatrixXd R(2, 2);  // rotation: |z| = 1 up to rounding
  R << std::cos(0.3), -std::sin(0.3), std::sin(0.3), std::cos(0.3);
  EXPECT_FALSE(ctl::is_stable(ctl::ss(R, b, c, zero11(), 0.1)));
  EXPECT_TRUE(ctl::is_stable(ctl::TransferFunction{Eigen::VectorXd::Ones(1), Eigen::Vector3d(1, 0, -0.25), 0.1}));
  EXPECT_FALSE(ctl::is_stable(ctl::TransferFunction{Eigen::VectorXd::Ones(1), Eigen::Vector3d(1, 0, -1.0), 0.1}));
  // Discrete stabilizability: the uncontrollable mode 0.5 is inside the unit circle, 2 is not.
  const Eigen::MatrixXd D1 = Eigen::Vector2d(2.0, 0.5).asDiagonal();
  // A model carries its time (docs/ARCHITECTURE.md): Ts = 0.1 makes |z| < 1 the stable region.
  auto sampled = [&](const Eigen::Vector2d& b, const Eigen::RowVector2d& c) { return ctl::ss(D1, b, c, zero11(), 0.1); };
  EXPECT_TRUE(ctl::is_stabilizable(sampled({1, 0}, {1, 0})));
  EXPECT_FALSE(ctl::is_stabilizable(sampled({0, 1}, {1, 0})));
  EXPECT_FALSE(ctl::is_stabilizable(D1, Eigen::Vector2d(1, 0)));  // 0.5 > 0 is unstable in s
  EXPECT_TRUE(ctl::is_detectable(sampled({1, 0}, {1, 0})));
  EXPECT_FALSE(ctl::is_detectable(sampled({1, 0}, {0, 1})));
  EXPECT_FALSE(ctl::is_detectable(D1, Eigen::RowVector2d(1, 0)));
  // The same matrices as a continuous model agree with the matrix form.
  EXPECT_FALSE(ctl::is_stabilizable(ctl::ss(D1, Eigen::Vector2d(1, 0), Eigen::RowVector2d(1, 0), zero11())));
}

// ---------------------------------------------------------------------------------------------
// Zeros

TEST(AnalysisZeros, SisoZerosAndDirectFeedthrough) {
  // (s+1)(s-2)/((s+3)(s+4)(s+5)) in the controllable canonical form (7-7): numerator
  // s² - s - 2 → C = (b0 b1 b2) = (-2 -1 1); denominator s³ + 12s² + 47s + 60.
  Eigen::MatrixXd A(3, 3);
  A << 0, 1, 0, 0, 0, 1, -60, -47, -12;
  const Eigen::MatrixXd b = Eigen::Vector3d(0, 0, 1), c = Eigen::RowVector3d(-2, -1, 1);
  expect_same_points(ctl::zero(ctl::ss(A, b, c, zero11())), {cd(-1, 0), cd(2, 0)}, 1e-12);
  // Relative degree 3 (c = e1ᵀ): no finite zeros; the infinite ones are removed exactly.
  EXPECT_EQ(ctl::zero(ctl::ss(A, b, Eigen::RowVector3d(1, 0, 0), zero11())).size(), 0);
  // (s+2)/(s+1) = 1 + 1/(s+1): a zero at -2 coming from D.
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  expect_same_points(ctl::zero(ctl::ss(-one, one, one, one)), {cd(-2, 0)}, 1e-14);
  // A complex pair of zeros: s² + 2s + 5 over (s+1)³ (c = (5 2 1) in (7-7)).
  Eigen::MatrixXd A3(3, 3);
  A3 << 0, 1, 0, 0, 0, 1, -1, -3, -3;
  expect_same_points(ctl::zero(ctl::ss(A3, b, Eigen::RowVector3d(5, 2, 1), zero11())), {cd(-1, -2), cd(-1, 2)},
                     1e-10);
  // Zeros are invariant under a similarity transform (3-26).
  Eigen::MatrixXd T(3, 3);
  T << 2, 1, 0, 0, 1, 3, 1, 0, 1;
  const ctl::StateSpace moved = ctl::ss2ss(ctl::ss(A, b, c, zero11()), T);
  expect_same_points(ctl::zero(moved), {cd(-1, 0), cd(2, 0)}, 1e-10);
}

TEST(AnalysisZeros, MimoTransmissionZeroThatNoElementHas) {
  // G(s) = [1/(s+1)  2/(s+3); 1/(s+1)  1/(s+1)]: no element has a finite zero but
  // det G = (1 - s)/((s+1)²(s+3)), so s = 1 is a transmission zero. Minimal realization with
  // states (1/(s+1) of u1, 2/(s+3) of u2, 1/(s+1) of u2).
  Eigen::MatrixXd A = Eigen::Vector3d(-1, -3, -1).asDiagonal(), B(3, 2), C(2, 3);
  B << 1, 0, 0, 1, 0, 1;
  C << 1, 2, 0, 1, 0, 1;
  const ctl::StateSpace sys = ctl::ss(A, B, C, Eigen::MatrixXd::Zero(2, 2));
  ASSERT_TRUE(ctl::is_controllable(A, B));
  ASSERT_TRUE(ctl::is_observable(A, C));
  expect_same_points(ctl::zero(sys), {cd(1, 0)}, 1e-12);
  // The 2x2 Rosenbrock pencil is singular there: σ_min([A - I, B; C, D]) = 0.
  Eigen::MatrixXd P(5, 5);
  P << A - Eigen::MatrixXd::Identity(3, 3), B, C, Eigen::MatrixXd::Zero(2, 2);
  EXPECT_LT(ctl::singular_values(P)(4), 1e-14);
}

TEST(AnalysisZeros, NonSquareModelsAreCompressed) {
  // Tall (2 outputs, 1 input): G = [2(s+2); (s+2)(s+5)] / ((s+1)(s+3)) shares only the zero -2.
  Eigen::MatrixXd A = Eigen::Vector2d(-1, -3).asDiagonal(), C(2, 2), D(2, 1);
  C << 1, 1, 2, 1;
  D << 0, 1;
  const ctl::StateSpace tall = ctl::ss(A, Eigen::Vector2d(1, 1), C, D);
  expect_same_points(ctl::zero(tall), {cd(-2, 0)}, 1e-12);
  // Its dual is wide (1 output, 2 inputs) with the same zero.
  expect_same_points(ctl::zero(ctl::dual(tall)), {cd(-2, 0)}, 1e-12);
  // The example of SLICOT AB08ND (6 states, 2 inputs, 3 outputs): the gcd of the 8x8 minors of
  // the system matrix is 2(s - 2)(s + 1) (sympy), so the invariant zeros are 2 and -1.
  Eigen::MatrixXd A6 = Eigen::MatrixXd::Zero(6, 6), B6(6, 2), C6(3, 6);
  A6.diagonal() << 1, 1, 3, -4, -1, 3;
  B6 << 0, -1, -1, 0, 1, -1, 0, 0, 0, 1, -1, -1;
  C6 << 1, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 0, 0, 1;
  expect_same_points(ctl::zero(ctl::ss(A6, B6, C6, Eigen::MatrixXd::Zero(3, 2))), {cd(-1, 0), cd(2, 0)}, 1e-12);
  // Outputs without a common zero: none.
  Eigen::MatrixXd C2(2, 2);
  C2 << 1, 0, 0, 1;
  EXPECT_EQ(ctl::zero(ctl::ss(A, Eigen::Vector2d(1, 1), C2, Eigen::MatrixXd::Zero(2, 1))).size(), 0);
}

// ---------------------------------------------------------------------------------------------
// Hard cases for the structural tests

TEST(AnalysisHard, NearlyUncontrollablePair) {
  // A = diag(1, 1+δ), b = (1, 1): controllable for every δ ≠ 0, distance to uncontrollability
  // ~δ/2; δ = 1e-6 (and 1e-8) stays well above the threshold (~1e-15), δ = 0 is not.
  for (double delta : {1e-6, 1e-8}) {
    const Eigen::MatrixXd A = Eigen::Vector2d(1, 1 + delta).asDiagonal();
    EXPECT_TRUE(ctl::is_controllable(A, Eigen::Vector2d(1, 1))) << delta;
  }
  EXPECT_FALSE(ctl::is_controllable(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(1, 1)));
  EXPECT_EQ(ctl::controllable_rank(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(1, 1)), 1);
  // The staircase is an orthogonal change of coordinates: T·Tinv = I and T A T⁻¹ = Ã.
  const Eigen::MatrixXd A = Eigen::Vector2d(1, 1 + 1e-6).asDiagonal();
  const ctl::ControllabilityStaircase st = ctl::controllability_staircase(A, Eigen::Vector2d(1, 1));
  EXPECT_LT((st.T * st.Tinv - Eigen::MatrixXd::Identity(2, 2)).norm(), 1e-15);
  EXPECT_LT((st.T * A * st.Tinv - st.A).norm(), 1e-15);
  EXPECT_NEAR(std::abs(st.A(1, 0)), 0.5e-6, 1e-12);  // the coupling that makes it controllable
}

TEST(AnalysisHard, BadlyScaledChainMisjudgedByRankOfCtrb) {
  // Four integrators with slow coupling 0.01 (x_i' = 0.01 x_{i+1}, x4' = u), the states then
  // expressed in units from 1e-6 to 1e6 (km ... mm): x̂ = D x. Then Â has couplings 1e-6 and
  // b̂ = 1e6·e4, so ctrb(Â, b̂) = D·ctrb(A, b) has singular values 1e6, 1, 1e-6, 1e-12 (a span of
  // 1e18 > 1/eps) and rank(ctrb) says 3; the staircase on the balanced pair finds all four.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  A.diagonal(1).setConstant(0.01);
  const Eigen::VectorXd b = Eigen::VectorXd::Unit(4, 3);
  const Eigen::Vector4d d(1e-6, 1e-2, 1e2, 1e6);
  const Eigen::MatrixXd As = d.asDiagonal() * A * d.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd bs = d.asDiagonal() * b;
  EXPECT_LT(ctl::rank(ctl::ctrb(As, bs)), 4);
  EXPECT_EQ(ctl::controllable_rank(As, bs), 4);
  EXPECT_TRUE(ctl::is_controllable(As, bs));
  // Observability of the same chain seen through x̂1 (km): observable; through x̂4: rank 1.
  EXPECT_TRUE(ctl::is_observable(As, Eigen::RowVector4d(1, 0, 0, 0)));
  EXPECT_EQ(ctl::observable_rank(As, Eigen::RowVector4d(0, 0, 0, 1)), 1);
}

TEST(AnalysisHard, LongIntegratorChains) {
  // n = 10 ... 20 integrators x_i' = 0.1·x_{i+1}, x_n' = u: controllable from u, observable
  // from x1, with ctrb singular values 1, 0.1, ..., 0.1^(n-1): rank(ctrb) fails beyond n ≈ 16.
  for (int n : {10, 15, 20}) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    A.diagonal(1).setConstant(0.1);
    const Eigen::VectorXd b = Eigen::VectorXd::Unit(n, n - 1);
    EXPECT_EQ(ctl::controllable_rank(A, b), n);
    EXPECT_EQ(ctl::observable_rank(A, Eigen::RowVectorXd::Unit(n, 0)), n);
    EXPECT_EQ(ctl::observable_rank(A, Eigen::RowVectorXd::Unit(n, n - 1)), 1);
    // After an orthogonal change of coordinates the answer is the same.
    std::mt19937 gen(static_cast<unsigned>(n));
    std::normal_distribution<double> g;
    Eigen::MatrixXd M(n, n);
    for (Eigen::Index i = 0; i < M.size(); ++i) M(i) = g(gen);
    const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(M).householderQ();
    EXPECT_EQ(ctl::controllable_rank(Q * A * Q.transpose(), Q * b), n);
    if (n == 20) {
      EXPECT_LT(ctl::rank(ctl::ctrb(A, b)), n);
    }
    // Staircase blocks of a single-input chain are all of size 1.
    const ctl::ControllabilityStaircase st = ctl::controllability_staircase(A, b);
    EXPECT_EQ(st.blocks, std::vector<int>(static_cast<std::size_t>(n), 1));
  }
}

TEST(AnalysisHard, MultiInputStaircaseBlocks) {
  // Two inputs into a 5-state system with controllability indices (3, 2): blocks (2, 2, 1).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5), B = Eigen::MatrixXd::Zero(5, 2);
  A(0, 1) = 1;
  A(1, 2) = 1;  // chain 1: x3 → x2 → x1
  A(3, 4) = 1;  // chain 2: x5 → x4
  B(2, 0) = 1;
  B(4, 1) = 1;
  const ctl::ControllabilityStaircase st = ctl::controllability_staircase(A, B);
  EXPECT_EQ(st.ncont, 5);
  EXPECT_EQ(st.blocks, (std::vector<int>{2, 2, 1}));
  EXPECT_LT((st.T * A * st.Tinv - st.A).norm(), 1e-14);
  EXPECT_LT((st.T * B - st.B).norm(), 1e-14);
  EXPECT_EQ(st.B.bottomRows(3).norm(), 0.0);
}

TEST(AnalysisHard, RoundingLeftInAReducedPairIsNotRank) {
  // The controllable part (A_c, c_c) of a 4-state 演習7 variant, as a first staircase returns it
  // (bit for bit): one of its two modes is exactly unobservable in exact arithmetic, and the
  // rounding of the first reduction leaves a singular value 1.39e-15 where the dual staircase
  // expects 0. The old absolute threshold 4·eps·‖[C' A']‖_F = 1.32e-15 counted it as rank 2;
  // the relative threshold agrees with rank(obsv) at the linalg.hpp policy: rank 1, and the
  // hidden mode -0.619 is stable, so the pair is detectable.
  Eigen::MatrixXd A(2, 2), c(1, 2);
  A << 0.95125042314211561, 0.45959062177063165, 1.0005712111953138, -0.32673517886587322;
  c << 0.53093353703271462, 0.15534783957965068;
  EXPECT_EQ(ctl::rank(ctl::obsv(A, c)), 1);
  EXPECT_EQ(ctl::observable_rank(A, c), 1);
  EXPECT_FALSE(ctl::is_observable(A, c));
  EXPECT_TRUE(ctl::is_detectable(A, c));
  const ctl::ControllabilityStaircase st = ctl::controllability_staircase(A.transpose(), c.transpose());
  EXPECT_EQ(st.ncont, 1);
  EXPECT_NEAR(st.A(1, 1), -0.6194960710737588, 1e-12);
}

TEST(AnalysisHard, KalmanDecompositionOfExercise7Variants) {
  // The grader's random 演習7 variants (grading/ex07.cpp: A = T·J·T⁻¹ with modes λ₁ < 0, λ₂ > 0 and a
  // pair σ ± jω; b and c with some modes exactly hidden). The controllable part by one staircase,
  // then its observable part by the staircase of the dual (ch07's minimal_part): the order must
  // be the number of modes both reached and seen, and the ranks those of ctrb/obsv. With the old
  // threshold 29 of these rank checks failed (reduced-pair residuals above n²·eps·‖[B A]‖_F).
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(gen); };
  int checked = 0;
  while (checked < 400) {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(4, 4);
    J(0, 0) = uniform(-3.0, -0.3);
    J(1, 1) = uniform(0.2, 1.5);
    J(2, 2) = J(3, 3) = uniform(-1.0, 0.5);
    J(2, 3) = uniform(0.8, 2.0);
    J(3, 2) = -J(2, 3);
    Eigen::MatrixXd T(4, 4);
    for (Eigen::Index i = 0; i < T.size(); ++i) T(i) = uniform(-1.0, 1.0);
    T += 1.5 * Eigen::MatrixXd::Identity(4, 4);
    if (ctl::cond(T) > 10.0) continue;
    Eigen::VectorXd b(4), c(4);
    for (Eigen::Index i = 0; i < 4; ++i) b(i) = uniform(0.5, 1.5);
    for (Eigen::Index i = 0; i < 4; ++i) c(i) = uniform(0.5, 1.5);
    // Hide λ₁ (0), λ₂ (1) or the pair (2) from b, another one of them from c.
    const int hide_b = static_cast<int>(gen() % 3), hide_c = (hide_b + 1 + static_cast<int>(gen() % 2)) % 3;
    auto hide = [](Eigen::VectorXd& v, int which) {
      if (which == 2) v(2) = v(3) = 0.0;
      else v(which) = 0.0;
    };
    hide(b, hide_b);
    hide(c, hide_c);
    auto modes = [](int which) { return which == 2 ? 2 : 1; };
    const int reached = 4 - modes(hide_b), seen = 4 - modes(hide_c), both = 4 - modes(hide_b) - modes(hide_c);
    const Eigen::MatrixXd A = T * J * T.inverse(), B = T * b, C = (T.inverse().transpose() * c).transpose();
    ASSERT_EQ(ctl::controllable_rank(A, B), reached) << "variant " << checked;
    ASSERT_EQ(ctl::observable_rank(A, C), seen) << "variant " << checked;
    const ctl::ControllabilityStaircase sc = ctl::controllability_staircase(A, B);
    const Eigen::MatrixXd Ac = sc.A.topLeftCorner(sc.ncont, sc.ncont), Cc = (C * sc.Tinv).leftCols(sc.ncont);
    ASSERT_EQ(ctl::observable_rank(Ac, Cc), both) << "variant " << checked << "\nA_c =\n" << Ac << "\nc_c = " << Cc;
    ++checked;
  }
}

// ---------------------------------------------------------------------------------------------
// Error paths

TEST(AnalysisErrors, MessagesNameFunctionAndArgument) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_THROW_MESSAGE(ctl::ctrb(Eigen::MatrixXd::Ones(2, 3), Eigen::MatrixXd::Ones(2, 1)), ctl::Error,
                       "ctrb: A must be square");
  EXPECT_THROW_MESSAGE(ctl::ctrb(A, Eigen::MatrixXd::Ones(2, 1)), ctl::Error, "ctrb: B must have 3 rows");
  EXPECT_THROW_MESSAGE(ctl::ctrb(A, Eigen::MatrixXd(3, 0)), ctl::Error, "ctrb: B must have at least one column");
  EXPECT_THROW_MESSAGE(ctl::obsv(A, Eigen::MatrixXd::Ones(1, 2)), ctl::Error, "obsv: C must have 3 columns");
  Eigen::MatrixXd Bn = Eigen::MatrixXd::Ones(3, 1);
  Bn(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW_MESSAGE(ctl::is_controllable(A, Bn), ctl::Error, "is_controllable: B must be finite");
  EXPECT_THROW_MESSAGE(ctl::is_stabilizable(A, Bn), ctl::Error, "is_stabilizable: B must be finite");
  EXPECT_THROW_MESSAGE(ctl::observable_rank(A, Eigen::MatrixXd(0, 3)), ctl::Error,
                       "observable_rank: C must have at least one row");
  EXPECT_THROW_MESSAGE(ctl::is_detectable(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(1, 0)), ctl::Error,
                       "is_detectable: A must not be empty");
  EXPECT_THROW_MESSAGE(ctl::pole(ctl::TransferFunction{Eigen::VectorXd::Ones(1), Eigen::Vector2d(0, 0)}), ctl::Error,
                       "pole: G.den must not be the zero polynomial");
  EXPECT_THROW_MESSAGE(ctl::pole(ctl::TransferFunction{Eigen::VectorXd::Ones(1), Eigen::VectorXd()}), ctl::Error,
                       "pole: G.den must not be empty");
  ctl::StateSpace bad = ctl::ss(A, Eigen::MatrixXd::Ones(3, 1), Eigen::MatrixXd::Ones(1, 3), zero11());
  bad.D = Eigen::MatrixXd::Zero(2, 2);
  EXPECT_THROW_MESSAGE(ctl::zero(bad), ctl::Error, "zero: sys.D must be 1x1");
  bad.D = zero11();
  bad.A(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW_MESSAGE(ctl::pole(bad), ctl::Error, "pole: sys.A must be finite");
  EXPECT_THROW(ctl::is_stable(bad), ctl::ValueError);
  EXPECT_THROW(ctl::zero(bad), ctl::ValueError);
}

}  // namespace
