// Unit tests of minreal (state space), hsvd, balreal, modred and balred (model_reduction.hpp):
// the first-order closed form, the Gramians' Lyapunov residuals and balancedness, the Hankel
// singular values against the eigenvalues of Wc·Wo, the a priori bound 2Σσ and the lower bound
// σ_(r+1) of the reduction error in H∞ for both methods, MatchDC keeping the DC gain, and minreal
// of a model built with known uncontrollable and unobservable states (random, fixed seeds).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <complex>
#include <random>
#include <vector>

#include "ctl/analysis.hpp"
#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/lyapunov.hpp"
#include "ctl/model_reduction.hpp"
#include "ctl/norms.hpp"
#include "ctl/state_space.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using ctl_test::m1;
using ctl_test::randn;
using cd = std::complex<double>;

/// C(sI - A)⁻¹B + D at a complex point, by an LU solve (the test's own evaluation).
Eigen::MatrixXcd at(const ctl::StateSpace& sys, cd s) {
  const Eigen::Index n = sys.states();
  Eigen::MatrixXcd G = sys.D.cast<cd>();
  if (n == 0) return G;
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - sys.A.cast<cd>();
  return G + sys.C.cast<cd>() * M.partialPivLu().solve(sys.B.cast<cd>());
}

/// G1 - G2 as one state-space model.
ctl::StateSpace difference(const ctl::StateSpace& a, const ctl::StateSpace& b) {
  const Eigen::Index n = a.states(), r = b.states();
  MatrixXd A = MatrixXd::Zero(n + r, n + r), B(n + r, a.inputs()), C(a.outputs(), n + r);
  A.topLeftCorner(n, n) = a.A;
  A.bottomRightCorner(r, r) = b.A;
  B << a.B, b.B;
  C << a.C, -b.C;
  return ctl::StateSpace{A, B, C, a.D - b.D, a.Ts};
}

TEST(Hsvd, FirstOrderClosedFormAndEigenvaluesOfWcWo) {
  // 1/(s + a) realised as (-a, 1, 1): Wc = Wo = 1/(2a), σ = 1/(2a).
  for (double a : {0.5, 2.0}) EXPECT_NEAR(ctl::hsvd(ctl::ss(m1(-a), m1(1), m1(1), m1(0)))(0), 1 / (2 * a), 1e-15 / a);
  std::mt19937 gen(2111);
  for (int trial = 0; trial < 10; ++trial) {
    ctl::StateSpace sys = ctl_test::random_stable_model(3 + trial, 1 + trial % 2, 2, gen);
    if (trial % 3 == 2) {
      sys.A = sys.A / (1.0 + ctl::pole(sys).cwiseAbs().maxCoeff());
      sys.Ts = 0.1;
    }
    const VectorXd s = ctl::hsvd(sys);
    const MatrixXd WcWo = ctl::gram(sys, 'c') * ctl::gram(sys, 'o');
    VectorXd lambda = WcWo.eigenvalues().real();
    std::sort(lambda.data(), lambda.data() + lambda.size(), std::greater<double>());
    // σ² against the eigenvalues of Wc·Wo: both accurate to rounding relative to σ₁², so the
    // comparison is on the squares (the square root of a rounding-level eigenvalue is not).
    for (Eigen::Index k = 0; k < s.size(); ++k)
      EXPECT_NEAR(s(k) * s(k), lambda(k), 1e-9 * s(0) * s(0)) << "trial " << trial << " k " << k;
  }
}

TEST(Balreal, BothGramiansAreDiagonalAndEqual) {
  std::mt19937 gen(2112);
  for (int trial = 0; trial < 10; ++trial) {
    ctl::StateSpace sys = ctl_test::random_stable_model(2 + trial, 2, 1 + trial % 3, gen);
    if (trial % 2 == 1) {
      sys.A = sys.A / (1.0 + ctl::pole(sys).cwiseAbs().maxCoeff());
      sys.Ts = 0.2;
    }
    const ctl::BalancedRealization b = ctl::balreal(sys);
    const MatrixXd G = b.g.asDiagonal();
    // Lyapunov residuals of diag(g) as both Gramians of the balanced model.
    const MatrixXd& A = b.sys.A;
    const MatrixXd rc = sys.Ts > 0 ? MatrixXd(A * G * A.transpose() - G + b.sys.B * b.sys.B.transpose())
                                   : MatrixXd(A * G + G * A.transpose() + b.sys.B * b.sys.B.transpose());
    const MatrixXd ro = sys.Ts > 0 ? MatrixXd(A.transpose() * G * A - G + b.sys.C.transpose() * b.sys.C)
                                   : MatrixXd(A.transpose() * G + G * A + b.sys.C.transpose() * b.sys.C);
    const double scale = A.norm() * b.g(0) + b.sys.B.squaredNorm() + b.sys.C.squaredNorm();
    EXPECT_LE(rc.norm(), 1e-10 * scale) << "trial " << trial;
    EXPECT_LE(ro.norm(), 1e-10 * scale) << "trial " << trial;
    // T·Tinv = Σ^(-1/2)U'(Lo'Lc)VΣ^(-1/2) = I up to rounding amplified by σ₁/σₙ.
    const double n = static_cast<double>(sys.states());
    EXPECT_LE((b.T * b.Tinv - MatrixXd::Identity(sys.states(), sys.states())).norm(),
              100 * n * 2.2e-16 * b.g(0) / b.g(sys.states() - 1))
        << "trial " << trial;
    // Same transfer function.
    const cd s = sys.Ts > 0 ? std::polar(1.0, 0.7) : cd(0.3, 1.1);
    EXPECT_LE((at(b.sys, s) - at(sys, s)).norm(), 1e-10 * at(sys, s).norm()) << "trial " << trial;
  }
}

TEST(Balred, ErrorBetweenTheLowerAndTheAPrioriBound) {
  // σ_(r+1) <= ‖G - Gr‖∞ <= 2(σ_(r+1) + ... + σ_n) for Truncate and MatchDC alike.
  std::mt19937 gen(2113);
  for (int trial = 0; trial < 4; ++trial) {
    const int n = 8;
    ctl::StateSpace sys = ctl_test::random_stable_model(n, 1 + trial % 2, 1 + trial / 2, gen);
    if (trial == 3) {
      sys.A = sys.A / (1.0 + ctl::pole(sys).cwiseAbs().maxCoeff());
      sys.Ts = 0.1;
    }
    const VectorXd s = ctl::hsvd(sys);
    for (int r = 1; r < n; ++r)
      for (ctl::StateElimination method : {ctl::StateElimination::Truncate, ctl::StateElimination::MatchDC}) {
        const ctl::StateSpace red = ctl::balred(sys, r, method);
        ASSERT_EQ(red.states(), r);
        const double error = ctl::hinfnorm(difference(sys, red)).value;
        const double bound = 2 * s.tail(n - r).sum();
        EXPECT_LE(error, bound * (1 + 1e-8)) << "trial " << trial << " r " << r;
        EXPECT_GE(error, s(r) * (1 - 1e-8)) << "trial " << trial << " r " << r;
        if (method == ctl::StateElimination::MatchDC) {
          const cd dc = sys.Ts > 0 ? cd(1.0, 0.0) : cd(0.0, 0.0);
          EXPECT_LE((at(red, dc) - at(sys, dc)).norm(), 1e-9 * at(sys, dc).norm()) << "trial " << trial;
        } else {
          EXPECT_EQ(red.D, sys.D);
        }
      }
  }
}

TEST(Modred, TruncateAndMatchDcOnDecoupledModes) {
  // diag(-1, -10) with B = C' = (1, 1): G = 1/(s + 1) + 1/(s + 10). Eliminating the fast state:
  // Truncate keeps 1/(s + 1); MatchDC adds its DC value 1/10 to D.
  MatrixXd A = MatrixXd::Zero(2, 2);
  A.diagonal() << -1, -10;
  const ctl::StateSpace sys = ctl::ss(A, MatrixXd::Ones(2, 1), MatrixXd::Ones(1, 2), m1(0));
  const ctl::StateSpace t = ctl::modred(sys, {1}, ctl::StateElimination::Truncate);
  EXPECT_EQ(t.A, m1(-1));
  EXPECT_EQ(t.D, m1(0));
  const ctl::StateSpace m = ctl::modred(sys, {1});
  EXPECT_EQ(m.A, m1(-1));
  EXPECT_NEAR(m.D(0, 0), 0.1, 1e-16);
  // Discrete: x₂[k+1] = x₂[k] at steady state; 1/(z - 0.5) eliminated leaves D = 1/(1 - 0.5).
  const ctl::StateSpace d = ctl::modred(ctl::ss(A.cwiseAbs() / 20, MatrixXd::Ones(2, 1), MatrixXd::Ones(1, 2), m1(0), 1.0), {1});
  EXPECT_NEAR(d.D(0, 0), 1 / (1 - 0.5), 1e-15);
  EXPECT_THROW_MESSAGE(ctl::modred(sys, {2}), ctl::ValueError, "modred", "elim");
  EXPECT_THROW_MESSAGE(ctl::modred(sys, {0, 0}), ctl::ValueError, "modred", "twice");
}

TEST(MinrealStateSpace, RemovesExactlyTheUncontrollableAndUnobservableStates) {
  // x = (x_co, x_c̄o, x_cō, x_c̄ō) in Kalman's form with random blocks, hidden by a random
  // similarity: minreal keeps n_co states and the transfer function.
  std::mt19937 gen(2114);
  for (int trial = 0; trial < 12; ++trial) {
    const int nco = 1 + trial % 4, nuo = 1 + trial % 2, nco_bar = trial % 3, nuu = trial % 2;
    const int n = nco + nuo + nco_bar + nuu, m = 1 + trial % 2, p = 1 + (trial / 2) % 2;
    // Block order (co, c̄o, cō, c̄ō): controllable states first, observable ones see C.
    MatrixXd A = randn(n, n, gen);
    const int c = nco + nco_bar;  // controllable: co and cō
    std::vector<int> idx_co, idx_cu, idx_uo, idx_uu;
    for (int i = 0; i < nco; ++i) idx_co.push_back(i);
    for (int i = 0; i < nco_bar; ++i) idx_cu.push_back(nco + i);           // controllable, unobservable
    for (int i = 0; i < nuo; ++i) idx_uo.push_back(c + i);                 // uncontrollable, observable
    for (int i = 0; i < nuu; ++i) idx_uu.push_back(c + nuo + i);           // neither
    // Zero the couplings that Kalman's decomposition forbids: the uncontrollable states are not
    // driven by the controllable ones, the observable ones do not see the unobservable ones.
    for (int i : idx_uo) for (int j : idx_co) A(i, j) = 0;
    for (int i : idx_uo) for (int j : idx_cu) A(i, j) = 0;
    for (int i : idx_uu) for (int j : idx_co) A(i, j) = 0;
    for (int i : idx_uu) for (int j : idx_cu) A(i, j) = 0;
    for (int i : idx_co) for (int j : idx_cu) A(i, j) = 0;
    for (int i : idx_co) for (int j : idx_uu) A(i, j) = 0;
    for (int i : idx_uo) for (int j : idx_uu) A(i, j) = 0;
    MatrixXd B = randn(n, m, gen), C = randn(p, n, gen);
    for (int i = c; i < n; ++i) B.row(i).setZero();
    for (int j : idx_cu) C.col(j).setZero();
    for (int j : idx_uu) C.col(j).setZero();
    // An orthogonal hiding transform times a diagonal scaling in [1/2, 2] (cond <= 4): the
    // staircase's documented limits (analysis.hpp) stay out of the way of what is tested here.
    const MatrixXd Q = Eigen::HouseholderQR<MatrixXd>(randn(n, n, gen)).householderQ();
    const VectorXd scaling = (randn(n, 1, gen).array().tanh() * std::log(2.0)).exp().matrix();
    const MatrixXd T = scaling.asDiagonal() * Q;
    const ctl::StateSpace hidden = ctl::ss2ss(ctl::ss(A, B, C, randn(p, m, gen)), T);
    const ctl::StateSpace r = ctl::minreal(hidden);
    EXPECT_EQ(r.states(), nco) << "trial " << trial;
    EXPECT_EQ(ctl::controllable_rank(r.A, r.B), nco) << "trial " << trial;
    EXPECT_EQ(ctl::observable_rank(r.A, r.C), nco) << "trial " << trial;
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 5; ++k) {
      const cd s(u(gen), u(gen));
      const Eigen::MatrixXcd g = at(hidden, s);
      EXPECT_LE((at(r, s) - g).norm(), 1e-8 * (1 + g.norm())) << "trial " << trial << " s " << s;
    }
  }
}

TEST(MinrealStateSpace, NothingControllableLeavesTheFeedthrough) {
  const ctl::StateSpace sys = ctl::ss(m1(-1), m1(0), m1(1), m1(2));
  const ctl::StateSpace r = ctl::minreal(sys);
  EXPECT_EQ(r.states(), 0);
  EXPECT_EQ(r.D, m1(2));
}

TEST(ModelReduction, ErrorPaths) {
  const ctl::StateSpace unstable = ctl::ss(m1(1), m1(1), m1(1), m1(0));
  EXPECT_THROW_MESSAGE(ctl::hsvd(unstable), ctl::StructureError, "hsvd", "stable");
  EXPECT_THROW_MESSAGE(ctl::balred(ctl::ss(m1(-1), m1(1), m1(1), m1(0)), 2), ctl::ValueError, "balred", "order");
  MatrixXd A = MatrixXd::Zero(2, 2);
  A.diagonal() << -1, -2;
  const ctl::StateSpace nonminimal = ctl::ss(A, ctl::vec({1, 0}), MatrixXd::Ones(1, 2), m1(0));
  EXPECT_THROW_MESSAGE(ctl::balreal(nonminimal), ctl::StructureError, "balreal", "minimal");
  // Truncation to the nonzero part of a non-minimal model works and is exact.
  const ctl::StateSpace t = ctl::balred(nonminimal, 1, ctl::StateElimination::Truncate);
  EXPECT_NEAR(std::abs(at(t, cd(0, 1))(0, 0) - 1.0 / cd(1, 1)), 0.0, 1e-12);
}

}  // namespace
