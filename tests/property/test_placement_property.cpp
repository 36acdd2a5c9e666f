// Seeded randomised properties of place / acker / observers: for random controllable systems and
// random stable pole sets (real, complex pairs, repeated up to rank B), the characteristic
// polynomial of the closed loop matches the desired one; single-input place agrees with acker
// where acker is well conditioned; duality and the separation principle hold.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <random>

#include "ctl/analysis.hpp"
#include "ctl/linalg.hpp"
#include "ctl/observer.hpp"
#include "ctl/placement.hpp"
#include "pole_checks.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/state_space.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using cd = std::complex<double>;

using ctl_test::charpoly_distance;

constexpr double kEps = 2.220446049250313e-16;

// Tolerance for the characteristic-polynomial error of a closed loop F with eigenvector
// condition κ: a backward-stable gain and eigensolver are exact for F + E, ‖E‖ ≲ n·eps·scale;
// Bauer-Fike moves each pole by ≤ κ‖E‖, and a coefficient of ∏(s - pᵢ) by at most n such
// moves relative to ∏(s + max(|pᵢ|, 1)). Factor 10 for the constants.
double tolerance(Eigen::Index n, double kappa, double scale) {
  return 10.0 * static_cast<double>(n * n) * kEps * kappa * std::max(1.0, scale);
}

MatrixXd randn(std::mt19937_64& rng, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> normal;
  MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j) M(i, j) = normal(rng);
  return M;
}

// Random stable poles in [-4, -0.5] (real parts), about a third in conjugate pairs; with
// repeat > 1 the first pole is repeated that many times.
VectorXcd random_poles(std::mt19937_64& rng, Eigen::Index n, int repeat = 1) {
  std::uniform_real_distribution<double> re(-4.0, -0.5), im(0.2, 3.0), coin(0.0, 1.0);
  VectorXcd p(n);
  Eigen::Index k = 0;
  const double first = re(rng);
  for (; k < repeat && k < n; ++k) p(k) = first;
  while (k < n) {
    if (k + 1 < n && coin(rng) < 0.35) {
      const cd z(re(rng), im(rng));
      p(k++) = z;
      p(k++) = std::conj(z);
    } else {
      p(k++) = re(rng);
    }
  }
  return p;
}

TEST(PlacementProperty, MultiInputRandom) {
  std::mt19937_64 rng(20240601);
  double worst = 0.0;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Index n = 3 + trial % 10, m = 2 + trial % 3;
    const MatrixXd A = randn(rng, n, n) / std::sqrt(static_cast<double>(n)), B = randn(rng, n, m);
    const VectorXcd p = random_poles(rng, n, 1 + trial % 2);
    const ctl::PlaceResult r = ctl::place_checked(A, B, p);
    worst = std::max(worst, r.charpoly_error);
    const double tol = tolerance(n, r.eigvec_cond, A.norm() + B.norm() * r.K.norm());
    EXPECT_LT(r.charpoly_error, tol) << "trial " << trial << " n " << n << " m " << m;
    // Well-conditioned eigenvectors: the individual poles are accurate too.
    EXPECT_LT(r.pole_error, 1e-13 * r.eigvec_cond * (1.0 + (B * r.K).norm())) << trial;
    EXPECT_EQ(r.method, "robust (KNV method 0)");
  }
  std::printf("multi-input random: worst charpoly error %.2e\n", worst);
}

// A real pole repeated k > m = rank B times: m Jordan chains of lengths ⌈k/m⌉, ⌊k/m⌋, so
// rank(F − λI) = n − m and (F − λI)^⌈k/m⌉ (times the other poles' factors) vanishes.
TEST(PlacementProperty, RepeatedBeyondRankRandom) {
  std::mt19937_64 rng(515);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Index m = 2 + trial % 2, n = 4 + trial % 5;
    const int k = static_cast<int>(m) + 1 + trial % 2;  // k > m, k <= n
    const MatrixXd A = randn(rng, n, n) / std::sqrt(static_cast<double>(n)), B = randn(rng, n, m);
    VectorXcd p = random_poles(rng, n, k);
    for (Eigen::Index i = k; i < n; ++i) p(i) = -5.0 - static_cast<double>(i);  // distinct, real, apart
    const double lambda = p(0).real();
    const ctl::PlaceResult r = ctl::place_checked(A, B, p);
    ASSERT_EQ(r.method, "multi-input Jordan chains") << trial;
    const MatrixXd F = A - B * r.K, I = MatrixXd::Identity(n, n), N = F - lambda * I;
    const VectorXd sv = N.jacobiSvd().singularValues();
    EXPECT_LT(sv(n - m), 1e-11 * F.norm()) << trial;
    EXPECT_GT(sv(n - m - 1), 1e-6 * F.norm()) << trial;
    const int longest = (k + static_cast<int>(m) - 1) / static_cast<int>(m);
    MatrixXd P = I;
    for (int t = 0; t < longest; ++t) P = (P * N / N.norm()).eval();
    for (Eigen::Index i = k; i < n; ++i) {
      const MatrixXd Fi = F - p(i).real() * I;
      P = (P * Fi / Fi.norm()).eval();
    }
    EXPECT_LT(P.norm(), 1e-10) << trial;
  }
}

// Complex pairs close to the real axis (−1 ± δi, δ = 1e-4 ... 1e-8, beside real poles): the
// eigenvectors x, x̄ of the pair stay independent, so the conditioning tends to that of the
// double real pole −1 (δ = 0, two eigenvectors of one admissible subspace) instead of growing
// like 1/δ (KNV's own start alone gave 7e6 on the collection's scipy_car_near_zero_complex, δ = 1e-6).
TEST(PlacementProperty, PairsNearTheRealAxisRandom) {
  std::mt19937_64 rng(616);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Index n = 4 + trial % 4, m = 2;
    const MatrixXd A = randn(rng, n, n) / std::sqrt(static_cast<double>(n)), B = randn(rng, n, m);
    const double delta = std::pow(10.0, -4.0 - trial % 5);
    VectorXcd pair(n), twice(n);
    pair(0) = cd(-1.0, delta);
    pair(1) = cd(-1.0, -delta);
    twice(0) = twice(1) = -1.0;
    for (Eigen::Index i = 2; i < n; ++i) pair(i) = twice(i) = -2.0 - static_cast<double>(i);
    const ctl::PlaceResult r = ctl::place_checked(A, B, pair), r0 = ctl::place_checked(A, B, twice);
    EXPECT_LT(r.eigvec_cond, 3.0 * r0.eigvec_cond) << "trial " << trial << " delta " << delta;
    EXPECT_LT(r.pole_error, 1e-13 * r.eigvec_cond * (1.0 + (B * r.K).norm())) << trial;
  }
}

TEST(PlacementProperty, SingleInputAgreesWithAckerWhenSmall) {
  std::mt19937_64 rng(77);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Index n = 2 + trial % 5;
    const MatrixXd A = randn(rng, n, n), b = randn(rng, n, 1);
    const VectorXcd p = random_poles(rng, n, 1 + trial % 3);
    const ctl::PlaceResult r = ctl::place_checked(A, b, p);
    const MatrixXd Ka = ctl::acker(A, b, p);
    const double tol = tolerance(n, r.eigvec_cond, A.norm() + b.norm() * r.K.norm());
    EXPECT_LT(r.charpoly_error, tol) << trial;
    EXPECT_LT(charpoly_distance(A - b * r.K, p), tol) << trial;  // unbalanced evaluation too
    // Ackermann solves with 𝒞 (7-5): both agree to about eps·cond(𝒞) (times n for φ(A)).
    const double kc = ctl::cond(ctl::ctrb(A, b));
    EXPECT_LT((r.K - Ka).norm() / Ka.norm(), 100.0 * n * kEps * kc) << trial;
  }
}

TEST(PlacementProperty, ObserverDualityAndSeparation) {
  std::mt19937_64 rng(4242);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Index n = 3 + trial % 6, m = 1 + trial % 2, p = 1 + trial % 3;
    const MatrixXd A = randn(rng, n, n) / std::sqrt(static_cast<double>(n)), B = randn(rng, n, m),
                   C = randn(rng, p, n);
    const VectorXcd pk = random_poles(rng, n), pl = random_poles(rng, n);
    const MatrixXd K = ctl::place(A, B, pk), L = ctl::observer_gain(A, C, pl);
    // Duality: the observer error equals the placement error of the dual pair.
    const ctl::PlaceResult dual = ctl::placement_errors(A.transpose(), C.transpose(), L.transpose(), pl);
    EXPECT_LT(dual.charpoly_error, tolerance(n, dual.eigvec_cond, A.norm() + C.norm() * L.norm())) << trial;
    const ctl::StateSpace cl = ctl::observer_regulator(ctl::ss(A, B, C, MatrixXd::Zero(p, m)), K, L);
    VectorXcd all(2 * n);
    all << pk, pl;
    // (9-16) for the augmented matrix itself (no gain: B = 0, K = 0).
    const ctl::PlaceResult sep =
        ctl::placement_errors(cl.A, MatrixXd::Zero(2 * n, 1), MatrixXd::Zero(1, 2 * n), all);
    EXPECT_LT(sep.charpoly_error, tolerance(2 * n, sep.eigvec_cond, cl.A.norm())) << trial;
    if (p < n) {
      const ctl::MinimalObserver ob = ctl::minimal_observer(A, B, C, random_poles(rng, n - p));
      EXPECT_LT(ob.residual, 1e-12) << trial;
    }
  }
}

}  // namespace
