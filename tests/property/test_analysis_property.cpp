// Seeded randomised properties of the structural tests and of the zeros.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include <ctl/ctl.hpp>

namespace {

Eigen::MatrixXd gaussian(std::mt19937& gen, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < M.size(); ++i) M(i) = g(gen);
  return M;
}

// A well-conditioned random transform: orthogonal times a diagonal in [0.5, 2].
Eigen::MatrixXd random_transform(std::mt19937& gen, Eigen::Index n) {
  std::uniform_real_distribution<double> u(0.5, 2.0);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(gaussian(gen, n, n)).householderQ();
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) d(i) = u(gen);
  return Q * d.asDiagonal();
}

TEST(AnalysisProperty, RandomPairsAreControllableAndObservable) {
  std::mt19937 gen(20240701);
  std::uniform_int_distribution<int> nd(1, 12), md(1, 3);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = nd(gen), m = md(gen);
    const Eigen::MatrixXd A = gaussian(gen, n, n), B = gaussian(gen, n, m), C = gaussian(gen, m, n);
    EXPECT_TRUE(ctl::is_controllable(A, B)) << "trial " << trial;
    EXPECT_TRUE(ctl::is_observable(A, C)) << "trial " << trial;
    EXPECT_TRUE(ctl::is_stabilizable(A, B));
    EXPECT_TRUE(ctl::is_detectable(A, C));
    // Staircase: a similarity with T·Tinv = I whose blocks sum to n; B̃ below the first block is 0.
    const ctl::ControllabilityStaircase st = ctl::controllability_staircase(A, B);
    EXPECT_LT((st.T * st.Tinv - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-13 * n);
    const double scale = std::max(1.0, A.norm());
    EXPECT_LT((st.T * A * st.Tinv - st.A).norm(), 1e-13 * n * scale);
    int sum = 0;
    for (int b : st.blocks) sum += b;
    EXPECT_EQ(sum, n);
    EXPECT_EQ(st.B.bottomRows(n - st.blocks[0]).norm(), 0.0);
    // (7-19): ctrb(A, B)ᵀ = obsv(Aᵀ, Bᵀ), bit for bit.
    EXPECT_EQ(ctl::ctrb(A, B).transpose(), ctl::obsv(A.transpose(), B.transpose()));
  }
}

TEST(AnalysisProperty, PlantedUncontrollableModeIsFoundAndClassified) {
  // A = T·[A_c A_12; 0 A_u]·T⁻¹, B = T·[B_c; 0]: the controllable subspace has dimension n_c and
  // the uncontrollable modes are eig(A_u): stabilizable exactly when they are stable.
  // (A_c, B_c) is drawn already in staircase form with well-conditioned steps (B_c = β₁e₁ (+β₂e₂),
  // A_c upper Hessenberg with subdiagonal ±[0.5, 1.5], other entries 0.3·N(0,1)) and the planted
  // mode has |λ| <= 1.4: the decision is then unambiguous in double precision. A fully random
  // A_c (or a dominant planted mode) lets the staircase residual grow like eps·‖A‖·∏‖A‖/hₖ, up to
  // ~1e-12 for n = 8, which no fixed threshold separates from controllable pairs (analysis.hpp).
  std::mt19937 gen(7106);
  std::uniform_int_distribution<int> ncd(1, 6), md(1, 2), kind(0, 3), coin(0, 1);
  std::uniform_real_distribution<double> mag(0.1, 1.0), step(0.5, 1.5);
  int stabilizable = 0, not_stabilizable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int nc = ncd(gen), m = md(gen);
    const int k = kind(gen);
    // Planted block: a real mode ±λ (k = 0, 1) or a complex pair σ ± iω with σ = ±λ (k = 2, 3).
    const bool stable = (k % 2 == 0);
    const double sigma = (stable ? -1.0 : 1.0) * mag(gen);
    Eigen::MatrixXd Au;
    if (k < 2) {
      Au = Eigen::MatrixXd::Constant(1, 1, sigma);
    } else {
      const double w = mag(gen);
      Au.resize(2, 2);
      Au << sigma, w, -w, sigma;
    }
    const int nu = static_cast<int>(Au.rows()), n = nc + nu;
    Eigen::MatrixXd Ac = 0.3 * gaussian(gen, nc, nc);
    for (int i = 2; i < nc; ++i) Ac.row(i).head(i - 1).setZero();
    for (int i = 1; i < nc; ++i) Ac(i, i - 1) = (coin(gen) ? 1.0 : -1.0) * step(gen);
    Eigen::MatrixXd Ab = Eigen::MatrixXd::Zero(n, n), Bb = Eigen::MatrixXd::Zero(n, m);
    Ab.topLeftCorner(nc, nc) = Ac;
    Ab.topRightCorner(nc, nu) = gaussian(gen, nc, nu);
    Ab.bottomRightCorner(nu, nu) = Au;
    Bb(0, 0) = step(gen);
    if (m == 2) Bb(nc >= 2 ? 1 : 0, 1) = step(gen);
    const Eigen::MatrixXd T = random_transform(gen, n);
    // A = T Ab T⁻¹ by a solve: Tᵀ Aᵀ = (T Ab)ᵀ.
    const Eigen::MatrixXd A = Eigen::PartialPivLU<Eigen::MatrixXd>(T.transpose()).solve((T * Ab).transpose()).transpose();
    const Eigen::MatrixXd B = T * Bb;
    EXPECT_EQ(ctl::controllable_rank(A, B), nc) << "trial " << trial;
    EXPECT_FALSE(ctl::is_controllable(A, B));
    EXPECT_EQ(ctl::is_stabilizable(A, B), stable) << "trial " << trial << " sigma " << sigma;
    // Duality: the transposed model has a planted unobservable mode.
    EXPECT_EQ(ctl::observable_rank(A.transpose(), B.transpose()), nc);
    EXPECT_EQ(ctl::is_detectable(A.transpose(), B.transpose()), stable);
    // Discrete classification of the same mode: |σ ± iω| against 1.
    const double radius = Au.rows() == 1 ? std::abs(sigma) : std::hypot(sigma, Au(0, 1));
    if (std::abs(radius - 1.0) > 1e-6) {
      const ctl::StateSpace sampled = ctl::ss(A, B, Eigen::MatrixXd::Zero(1, A.rows()), Eigen::MatrixXd::Zero(1, B.cols()), 0.1);
      EXPECT_EQ(ctl::is_stabilizable(sampled), radius < 1.0) << "trial " << trial;
    }
    (stable ? stabilizable : not_stabilizable)++;
  }
  EXPECT_GT(stabilizable, 100);
  EXPECT_GT(not_stabilizable, 100);
}

TEST(AnalysisProperty, ControllabilityDoesNotDependOnStateUnits) {
  // x̂ = D x with D log-uniform in [1e-6, 1e6]: the same answer as for the unscaled pair, both
  // for controllable pairs and for pairs with a planted uncontrollable state.
  std::mt19937 gen(1000000u);
  std::uniform_real_distribution<double> expo(-6.0, 6.0);
  std::uniform_int_distribution<int> nd(2, 8);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = nd(gen);
    Eigen::MatrixXd A = gaussian(gen, n, n), B = gaussian(gen, n, 1);
    const bool plant = trial % 2 == 1;
    if (plant) {  // the last state is not reached: A(n-1, 0:n-1) = 0 and B(n-1) = 0
      A.row(n - 1).head(n - 1).setZero();
      B(n - 1, 0) = 0.0;
    }
    Eigen::VectorXd d(n);
    for (int i = 0; i < n; ++i) d(i) = std::pow(10.0, expo(gen));
    const Eigen::MatrixXd As = d.asDiagonal() * A * d.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd Bs = d.asDiagonal() * B;
    EXPECT_EQ(ctl::controllable_rank(As, Bs), ctl::controllable_rank(A, B)) << "trial " << trial;
    EXPECT_EQ(ctl::controllable_rank(A, B), plant ? n - 1 : n) << "trial " << trial;
  }
}

TEST(AnalysisProperty, ZerosMakeTheSystemMatrixSingular) {
  // Square random models (m = p = 1, 2, 3, D = 0): generically CB is invertible and there are
  // exactly n - m finite zeros; at each, σ_min([A - zI, B; C, 0]) vanishes to rounding.
  std::mt19937 gen(5150);
  std::uniform_int_distribution<int> nd(1, 8), md(1, 3);
  for (int trial = 0; trial < 100; ++trial) {
    const int m = md(gen), n = std::max(m, nd(gen));
    const Eigen::MatrixXd A = gaussian(gen, n, n), B = gaussian(gen, n, m), C = gaussian(gen, m, n);
    const ctl::StateSpace sys = ctl::ss(A, B, C, Eigen::MatrixXd::Zero(m, m));
    const Eigen::VectorXcd z = ctl::zero(sys);
    EXPECT_EQ(z.size(), n - m) << "trial " << trial;
    Eigen::MatrixXcd P = Eigen::MatrixXcd::Zero(n + m, n + m);
    P.topLeftCorner(n, n) = A.cast<std::complex<double>>();
    P.topRightCorner(n, m) = B.cast<std::complex<double>>();
    P.bottomLeftCorner(m, n) = C.cast<std::complex<double>>();
    for (Eigen::Index i = 0; i < z.size(); ++i) {
      Eigen::MatrixXcd Pz = P;
      Pz.topLeftCorner(n, n).diagonal().array() -= z(i);
      // σ of the complex Pz through its real embedding [Re -Im; Im Re] (each σ twice).
      Eigen::MatrixXd E(2 * Pz.rows(), 2 * Pz.cols());
      E << Pz.real(), -Pz.imag(), Pz.imag(), Pz.real();
      const Eigen::VectorXd s = ctl::singular_values(E);
      EXPECT_LT(s(s.size() - 1), 1e-9 * s(0) * std::max(1.0, std::abs(z(i)))) << "trial " << trial << " zero " << z(i);
    }
    // Zeros are invariant under state similarity (3-26).
    const Eigen::MatrixXd T = random_transform(gen, n);
    const Eigen::VectorXcd zt = ctl::zero(ctl::ss2ss(sys, T));
    ASSERT_EQ(zt.size(), z.size());
    for (Eigen::Index i = 0; i < z.size(); ++i) {
      double best = 1e300;
      for (Eigen::Index j = 0; j < zt.size(); ++j) best = std::min(best, std::abs(z(i) - zt(j)));
      EXPECT_LT(best, 1e-7 * std::max(1.0, std::abs(z(i)))) << "trial " << trial;
    }
  }
}

}  // namespace
