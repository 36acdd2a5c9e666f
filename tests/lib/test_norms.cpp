// Unit tests of h2norm, hinfnorm and sigma (norms.hpp): closed forms of first- and second-order
// models (continuous and discrete), the H2 norm by the observability Gramian as a second route,
// the H∞ norm attained on sigma and not exceeded by sigma on a dense grid (random MIMO models,
// fixed seeds), sigma against the singular values of the transfer matrix built channel by channel
// from ss2tf, and the infinite cases.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <random>

#include "ctl/analysis.hpp"
#include "ctl/errors.hpp"
#include "ctl/frequency.hpp"
#include "ctl/linalg.hpp"
#include "ctl/lyapunov.hpp"
#include "ctl/norms.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using ctl::vec;
using ctl_test::m1;
using ctl_test::randn;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(H2Norm, FirstAndSecondOrderClosedForms) {
  // 1/(s + a): √(1/(2a)); ωn²/(s² + 2ζωn s + ωn²): √(ωn/(4ζ)).
  for (double a : {0.1, 1.0, 40.0}) EXPECT_NEAR(ctl::h2norm(ctl::tf(vec({1}), vec({1, a}))), 1 / std::sqrt(2 * a), 1e-14 / std::sqrt(a));
  for (double wn : {0.5, 3.0})
    for (double zeta : {0.05, 0.7, 3.0}) {
      const double expected = std::sqrt(wn / (4 * zeta));
      EXPECT_NEAR(ctl::h2norm(ctl::tf(vec({wn * wn}), vec({1, 2 * zeta * wn, wn * wn}))), expected, 1e-12 * expected);
    }
}

TEST(H2Norm, DiscreteClosedForm) {
  // b/(z - a) + d: impulse response d, b, ab, a²b, ... → ‖G‖₂² = d² + b²/(1 - a²).
  for (double a : {-0.9, 0.2, 0.95})
    for (double d : {0.0, 0.5}) {
      const double b = 1.5;
      const ctl::StateSpace sys = ctl::ss(m1(a), m1(1), m1(b), m1(d), 0.01);
      EXPECT_NEAR(ctl::h2norm(sys), std::sqrt(d * d + b * b / (1 - a * a)), 1e-13 / (1 - a * a));
    }
}

TEST(H2Norm, ObservabilityGramianRouteOnRandomModels) {
  // ‖G‖₂² = trace(C Wc C') = trace(B' Wo B).
  std::mt19937 gen(2101);
  for (int trial = 0; trial < 20; ++trial) {
    const ctl::StateSpace sys = ctl_test::random_stable_model(2 + trial % 9, 1 + trial % 3, 1 + trial % 2, gen, false);
    const MatrixXd Wo = ctl::gram(sys, ctl::GramType::Observability);
    const double other = std::sqrt((sys.B.transpose() * Wo * sys.B).trace());
    EXPECT_NEAR(ctl::h2norm(sys), other, 1e-10 * other) << "trial " << trial;
  }
}

TEST(H2Norm, InfiniteCases) {
  EXPECT_EQ(ctl::h2norm(ctl::tf(vec({1, 0}), vec({1, 1}))), kInf);   // D = 1, continuous
  EXPECT_EQ(ctl::h2norm(ctl::tf(vec({1}), vec({1, -1}))), kInf);     // unstable
  EXPECT_EQ(ctl::h2norm(ctl::tf(vec({1}), vec({1, 0}))), kInf);      // integrator
  EXPECT_EQ(ctl::h2norm(ctl::tf(vec({0}), vec({1, 1}))), 0.0);
}

TEST(HinfNorm, FirstOrderAndResonantSecondOrderClosedForms) {
  for (double a : {0.1, 1.0, 40.0}) {
    const ctl::HinfNorm h = ctl::hinfnorm(ctl::tf(vec({1}), vec({1, a})));
    EXPECT_NEAR(h.value, 1 / a, 1e-12 / a);
    EXPECT_EQ(h.fpeak, 0.0);
  }
  // Peak 1/(2ζ√(1 - ζ²)) at ωr = ωn√(1 - 2ζ²) for ζ < 1/√2; 1 at ω = 0 above.
  for (double wn : {0.5, 3.0})
    for (double zeta : {0.01, 0.1, 0.5, 0.69}) {
      const ctl::HinfNorm h = ctl::hinfnorm(ctl::tf(vec({wn * wn}), vec({1, 2 * zeta * wn, wn * wn})));
      const double peak = 1 / (2 * zeta * std::sqrt(1 - zeta * zeta)), wr = wn * std::sqrt(1 - 2 * zeta * zeta);
      EXPECT_NEAR(h.value, peak, 1e-9 * peak) << "zeta " << zeta;
      EXPECT_NEAR(h.fpeak, wr, 1e-4 * wr) << "zeta " << zeta;
    }
  const ctl::HinfNorm flat = ctl::hinfnorm(ctl::tf(vec({1}), vec({1, 2, 1})));  // ζ = 1
  EXPECT_NEAR(flat.value, 1.0, 1e-12);
}

TEST(HinfNorm, HighFrequencyPeakIsTheFeedthrough) {
  // (2s + 1)/(s + 1): |G| rises from 1 to 2 as ω → ∞.
  const ctl::HinfNorm h = ctl::hinfnorm(ctl::tf(vec({2, 1}), vec({1, 1})));
  EXPECT_NEAR(h.value, 2.0, 1e-12);
  EXPECT_EQ(h.fpeak, kInf);
}

TEST(HinfNorm, DiscreteClosedForm) {
  // 1/(z - a): the peak 1/(1 - |a|) at θ = 0 (a > 0) or θ = π (a < 0).
  const double Ts = 0.1;
  const ctl::HinfNorm hp = ctl::hinfnorm(ctl::ss(m1(0.8), m1(1), m1(1), m1(0), Ts));
  EXPECT_NEAR(hp.value, 5.0, 1e-10);
  EXPECT_NEAR(hp.fpeak, 0.0, 1e-6);
  const ctl::HinfNorm hn = ctl::hinfnorm(ctl::ss(m1(-0.8), m1(1), m1(1), m1(0), Ts));
  EXPECT_NEAR(hn.value, 5.0, 1e-10);
  EXPECT_NEAR(hn.fpeak, kPi / Ts, 1e-6);
}

TEST(HinfNorm, AttainedAndNeverExceededOnRandomMimoModels) {
  std::mt19937 gen(2102);
  for (int trial = 0; trial < 24; ++trial) {
    const bool discrete = trial % 4 == 3;
    ctl::StateSpace sys = ctl_test::random_stable_model(2 + trial % 10, 1 + trial % 3, 1 + (trial / 3) % 3, gen, trial % 2 == 0);
    if (discrete) {
      sys.A = sys.A / (1.0 + ctl::pole(sys).cwiseAbs().maxCoeff());  // inside the unit circle
      sys.Ts = 0.05;
    }
    const ctl::HinfNorm h = ctl::hinfnorm(sys);
    const double wmax = discrete ? kPi / sys.Ts : 1e3;
    const VectorXd w = discrete ? VectorXd(VectorXd::LinSpaced(20001, 0.0, wmax)) : ctl::logspace(-3, 3, 20001);
    const double grid = ctl::sigma(sys, w).sv.row(0).maxCoeff();
    EXPECT_GE(h.value * (1 + 1e-9), grid) << "trial " << trial;
    if (std::isfinite(h.fpeak)) {
      // attained: σ_max at fpeak is the value, and a fine grid around it finds nothing larger
      EXPECT_NEAR(ctl::sigma(sys, vec({h.fpeak})).sv(0, 0), h.value, 1e-12 * h.value) << "trial " << trial;
      const double lo = std::max(0.0, h.fpeak * 0.99), hi = std::min(wmax, h.fpeak * 1.01 + 1e-9);
      const double local = ctl::sigma(sys, VectorXd::LinSpaced(4001, lo, hi)).sv.row(0).maxCoeff();
      EXPECT_LE(local, h.value * (1 + 3e-10)) << "trial " << trial;
      EXPECT_GE(h.value, grid * (1 - 1e-9)) << "trial " << trial;
    }
  }
}

TEST(HinfNorm, PoleOnTheAxisIsInfinite) {
  const ctl::HinfNorm h = ctl::hinfnorm(ctl::tf(vec({1}), vec({1, 0, 4})));  // 1/(s² + 4)
  EXPECT_EQ(h.value, kInf);
  EXPECT_NEAR(h.fpeak, 2.0, 1e-12);
  EXPECT_EQ(ctl::hinfnorm(ctl::ss(m1(1), m1(1), m1(1), m1(0), 0.1)).value, kInf);  // z = 1
}

TEST(Sigma, SingularValuesOfTheChannelByChannelTransferMatrix) {
  std::mt19937 gen(2103);
  const ctl::StateSpace sys = ctl_test::random_stable_model(5, 3, 2, gen, true);
  const VectorXd w = vec({0.0, 0.3, 1.0, 7.0});
  const ctl::SigmaData s = ctl::sigma(sys, w);
  ASSERT_EQ(s.sv.rows(), 2);
  ASSERT_EQ(s.sv.cols(), 4);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    Eigen::MatrixXcd G(2, 3);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) G(i, j) = ctl::freqresp(ctl::ss2tf(sys, j, i), vec({w(k)}))(0);
    // σ² are the eigenvalues of G Gᴴ
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(G * G.adjoint());
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(s.sv(i, k), std::sqrt(es.eigenvalues()(1 - i)), 1e-9 * s.sv(0, k)) << "w " << w(k);
  }
}

TEST(Sigma, PoleOnTheAxisAndErrors) {
  const ctl::StateSpace sys = ctl::ss(m1(0), m1(1), m1(1), m1(0));
  EXPECT_EQ(ctl::sigma(sys, vec({0.0})).sv(0, 0), kInf);
  EXPECT_THROW_MESSAGE(ctl::sigma(sys, vec({-1.0})), ctl::ValueError, "sigma", "w");
  EXPECT_THROW_MESSAGE(ctl::hinfnorm(sys, 0.0), ctl::ValueError, "hinfnorm", "tol");
}

}  // namespace
