// Unit tests of the margin extensions and the bandwidth (frequency.hpp): the stability margin
// (closed forms, the sensitivity peak by the H∞ route, dense grids), all phase crossovers of a
// loop with two of them, margins from frequency-response data against margin(L) and closed forms,
// and bandwidth against closed forms and MATLAB's documented values.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>

#include "ctl/errors.hpp"
#include "ctl/frequency.hpp"
#include "ctl/linalg.hpp"
#include "ctl/norms.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::VectorXd;
using ctl::vec;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// min over a dense grid of |1 + L(jω)| (ω in [lo, hi] decades, 2000 points a decade).
double grid_distance_to_minus_one(const ctl::TransferFunction& L, double lo, double hi) {
  const VectorXd w = ctl::logspace(lo, hi, static_cast<int>(2000 * (hi - lo)) + 1);
  const Eigen::VectorXcd g = ctl::freqresp(L, w);
  return (g.array() + 1.0).abs().minCoeff();
}

// ---------------------------------------------------------------- stability margin ---------------

TEST(StabilityMargin, TypeOneSecondOrderClosedForm) {
  // L = K/(s(s + a)): |1 + L|² = 1 + (K² - 2Kx)/(x² + a²x), x = ω², stationary where
  // 2x² - 2Kx - Ka² = 0: x* = (K + √(K² + 2Ka²))/2.
  for (double K : {0.5, 1.0, 4.0})
    for (double a : {0.5, 1.0, 3.0}) {
      const ctl::TransferFunction L = ctl::tf(vec({K}), vec({1, a, 0}));
      const double x = 0.5 * (K + std::sqrt(K * K + 2 * K * a * a));
      const double sm = std::sqrt(1.0 + (K * K - 2 * K * x) / (x * x + a * a * x));
      const ctl::Margins m = ctl::margin(L);
      EXPECT_NEAR(m.sm, sm, 1e-13) << "K = " << K << ", a = " << a;
      EXPECT_NEAR(m.wms, std::sqrt(x), 1e-7 * std::sqrt(x)) << "K = " << K << ", a = " << a;
      const ctl::AllMargins all = ctl::allmargin(L);
      EXPECT_EQ(all.sm, m.sm);
      EXPECT_EQ(all.wms, m.wms);
    }
}

TEST(StabilityMargin, MinimumAtTheEndsOfTheAxis) {
  // L = K/(s + 1): |1 + L|² = ((1 + K)² + ω²)/(1 + ω²): for K > 0 the infimum 1 as ω → ∞, for
  // -1 < K < 0 the minimum 1 + K at ω = 0.
  const ctl::Margins high = ctl::margin(ctl::tf(vec({2}), vec({1, 1})));
  EXPECT_DOUBLE_EQ(high.sm, 1.0);
  EXPECT_EQ(high.wms, kInf);
  const ctl::Margins low = ctl::margin(ctl::tf(vec({-0.5}), vec({1, 1})));
  EXPECT_DOUBLE_EQ(low.sm, 0.5);
  EXPECT_EQ(low.wms, 0.0);
}

TEST(StabilityMargin, IsTheInversePeakOfTheSensitivity) {
  // sm = 1/‖S‖∞ with S = 1/(1 + L) = D/(D + N): the Hamiltonian route of hinfnorm, and no grid
  // point comes closer to -1.
  for (double K : {0.5, 2.0, 4.0}) {
    const ctl::TransferFunction L1 = ctl::tf(vec({K}), vec({1, 3, 2, 0}));  // K/(s(s+1)(s+2))
    const ctl::TransferFunction L2 = ctl::tf(vec({K}), vec({1, 3, 3, 1}));  // K/(s+1)³
    for (const ctl::TransferFunction& L : {L1, L2}) {
      const ctl::Margins m = ctl::margin(L);
      const ctl::TransferFunction S = ctl::tf(L.den, ctl::polyadd(L.den, L.num));
      const ctl::HinfNorm peak = ctl::hinfnorm(S);
      EXPECT_NEAR(m.sm, 1.0 / peak.value, 1e-9 * m.sm) << "K = " << K;
      EXPECT_NEAR(m.wms, peak.fpeak, 1e-5 * m.wms) << "K = " << K;
      const double grid = grid_distance_to_minus_one(L, -3, 3);
      EXPECT_LE(m.sm, grid + 1e-14) << "K = " << K;
      EXPECT_NEAR(m.sm, grid, 1e-6) << "K = " << K;
    }
  }
}

TEST(StabilityMargin, DiscreteLoopAgainstDenseGrid) {
  // ZOH samples of 2/(s + 1)³ at 0.1 s (the benchmark's loop), ω up to π/Ts.
  const ctl::TransferFunction L = ctl::tf(vec({0.0003093061405303743, 0.0011480410404556274, 0.00026622170771206655}),
                                          vec({1.0, -2.7145122541078797, 2.4561922592339474, -0.7408182206817185}), 0.1);
  const ctl::Margins m = ctl::margin(L);
  const VectorXd w = VectorXd::LinSpaced(200001, 0.0, kPi / 0.1);
  const Eigen::VectorXcd g = ctl::freqresp(L, w);
  Eigen::Index k = 0;
  const double grid = (g.array() + 1.0).abs().minCoeff(&k);
  EXPECT_LE(m.sm, grid + 1e-14);
  EXPECT_NEAR(m.sm, grid, 1e-8);
  EXPECT_NEAR(m.wms, w(k), 2 * (w(1) - w(0)));
}

TEST(StabilityMargin, TwentiethOrderLoopAgainstDenseGrid) {
  // The benchmark's loop K·∏(s + i)/∏(s + k/2), i = 1..5, k = 1..20, L(0) = 10: the roots of the
  // stationarity polynomial alone miss the minimum here (a peer's NumPy roots give 0.9161).
  Eigen::VectorXcd zeros(5), poles(20);
  for (int i = 0; i < 5; ++i) zeros(i) = -(i + 1.0);
  for (int k = 0; k < 20; ++k) poles(k) = -(k + 1.0) / 2.0;
  const VectorXd num = ctl::poly(zeros), den = ctl::poly(poles);
  const ctl::TransferFunction L = ctl::tf(10.0 * den(20) / num(5) * num, den);
  const ctl::Margins m = ctl::margin(L);
  const double grid = grid_distance_to_minus_one(L, -3, 3);
  EXPECT_LE(m.sm, grid + 1e-12);
  EXPECT_NEAR(m.sm, grid, 1e-6);
  EXPECT_NEAR(m.sm, 0.9161, 1e-4);
  EXPECT_NEAR(std::abs(1.0 + ctl::freqresp(L, vec({m.wms}))(0)), m.sm, 1e-12);
}

// ---------------------------------------------------------------- all phase crossovers ------------

TEST(PhaseCrossovers, TenfoldLagHasTwo) {
  // L = 1/(s + 1)¹⁰: ∠L = -10·atan ω = -180° at ω = tan 18°, -540° at ω = tan 54°;
  // gm = (1 + ω²)⁵ at each.
  const ctl::TransferFunction L = ctl::tf(vec({1}), ctl::poly(Eigen::VectorXcd::Constant(10, -1.0)));
  const ctl::AllMargins a = ctl::allmargin(L);
  ASSERT_EQ(a.gm_frequencies.size(), 2);
  int k = 0;
  for (double deg : {18.0, 54.0}) {
    const double w = std::tan(deg * kPi / 180.0);
    EXPECT_NEAR(a.gm_frequencies(k), w, 1e-12 * w);
    EXPECT_NEAR(a.gain_margins(k), std::pow(1 + w * w, 5), 1e-10 * std::pow(1 + w * w, 5));
    ++k;
  }
}

// ---------------------------------------------------------------- margins from data --------------

TEST(MarginFromData, AgreesWithClosedFormsAndMarginOfTheLoop) {
  // On 1000 points a decade the interpolation error is O((ln 10/1000)²) ≈ 5e-6 relative.
  const VectorXd w = ctl::logspace(-3, 3, 6001);
  struct Loop {
    ctl::TransferFunction L;
    double wcg, gm;  // closed forms of the phase crossover
  };
  const double K = 2.0;
  const Loop loops[] = {
      {ctl::tf(vec({K}), vec({1, 3, 2, 0})), std::sqrt(2.0), 6.0 / K},  // K/(s(s+1)(s+2))
      {ctl::tf(vec({3 * K}), vec({1, 3, 3, 1})), std::sqrt(3.0), 8.0 / (3 * K)},  // 3K/(s+1)³
  };
  for (const Loop& loop : loops) {
    const ctl::BodeData b = ctl::bode(loop.L, w);
    const VectorXd mag = (b.mag_db.array() / 20.0 * std::log(10.0)).exp().matrix();
    const ctl::Margins data = ctl::margin(mag, b.phase_deg, w);
    const ctl::Margins exact = ctl::margin(loop.L);
    EXPECT_NEAR(exact.wcg, loop.wcg, 1e-12 * loop.wcg);
    EXPECT_NEAR(exact.gm, loop.gm, 1e-12 * loop.gm);
    EXPECT_NEAR(data.wcg, exact.wcg, 1e-5 * exact.wcg);
    EXPECT_NEAR(data.gm, exact.gm, 1e-5 * exact.gm);
    EXPECT_NEAR(data.wcp, exact.wcp, 1e-5 * exact.wcp);
    EXPECT_NEAR(data.pm, exact.pm, 1e-4);
    // sm is the smallest sample: above the true minimum, by O(spacing²) (relative spacing 0.23 %).
    EXPECT_GE(data.sm, exact.sm - 1e-15);
    EXPECT_NEAR(data.sm, exact.sm, 1e-5 * exact.sm);
    EXPECT_NEAR(data.wms, exact.wms, 2.5e-3 * exact.wms);
  }
}

TEST(MarginFromData, ChoosesAmongCrossoversAsMarginOfTheLoop) {
  // 1/(s + 1)¹⁰ scaled so that the first phase crossover has gm = 2 and both are in the data:
  // the margin closest to 0 dB is reported, as margin(L) does.
  const double w1 = std::tan(18.0 * kPi / 180.0);
  const double K = std::pow(1 + w1 * w1, 5) / 2.0;
  const ctl::TransferFunction L = ctl::tf(vec({K}), ctl::poly(Eigen::VectorXcd::Constant(10, -1.0)));
  const VectorXd w = ctl::logspace(-2, 2, 4001);
  const ctl::BodeData b = ctl::bode(L, w);
  const VectorXd mag = (b.mag_db.array() / 20.0 * std::log(10.0)).exp().matrix();
  const ctl::Margins data = ctl::margin(mag, b.phase_deg, w), exact = ctl::margin(L);
  EXPECT_NEAR(exact.gm, 2.0, 1e-10);
  EXPECT_NEAR(data.gm, exact.gm, 1e-4);
  EXPECT_NEAR(data.wcg, exact.wcg, 1e-4 * exact.wcg);
}

TEST(MarginFromData, ExactAtTheSamplesOfAPiecewiseLinearResponse) {
  // Data whose log-gain and phase are linear in log ω between the samples: the interpolant is
  // exact. log|L| from log 4 to -log 4 over [1, 10] crosses 0 at ω = √10; the phase -170° → -190°
  // crosses -180° at the same place; gm and pm are read there.
  const VectorXd w = vec({1.0, 10.0}), mag = vec({4.0, 0.25}), phase = vec({-170.0, -190.0});
  const ctl::Margins m = ctl::margin(mag, phase, w);
  EXPECT_NEAR(m.wcp, std::sqrt(10.0), 1e-14);
  EXPECT_NEAR(m.pm, 0.0, 1e-12);
  EXPECT_NEAR(m.wcg, std::sqrt(10.0), 1e-14);
  EXPECT_NEAR(m.gm, 1.0, 1e-14);
  // sm: the nearer of the two samples to -1, |1 + 0.25·e^{-j190°}| at ω = 10.
  EXPECT_NEAR(m.sm, std::abs(1.0 + std::polar(0.25, -190.0 * kPi / 180.0)), 1e-15);
  EXPECT_EQ(m.wms, 10.0);
}

TEST(MarginFromData, ErrorPaths) {
  const VectorXd w = vec({1, 2, 3}), mag = vec({2, 1, 0.5}), ph = vec({-90, -120, -200});
  EXPECT_THROW_MESSAGE(ctl::margin(vec({2, 1}), ph, w), ctl::DimensionError, "margin", "same length");
  EXPECT_THROW_MESSAGE(ctl::margin(vec({2}), vec({1}), vec({1})), ctl::DimensionError, "margin", "w", "2");
  EXPECT_THROW_MESSAGE(ctl::margin(vec({2, 0, 1}), ph, w), ctl::ValueError, "margin", "mag", "> 0");
  EXPECT_THROW_MESSAGE(ctl::margin(mag, ph, vec({1, 1, 3})), ctl::ValueError, "margin", "w", "increasing");
  EXPECT_THROW_MESSAGE(ctl::margin(mag, ph, vec({-1, 1, 3})), ctl::ValueError, "margin", "w", ">= 0");
}

// ---------------------------------------------------------------- bandwidth ----------------------

TEST(Bandwidth, FirstOrderClosedForm) {
  // 1/(s + a): a²/(a² + ω²) = 10^(dbdrop/10) → ω = a·√(10^(-dbdrop/10) - 1) (MATLAB: 0.9976).
  for (double a : {0.1, 1.0, 50.0})
    for (double drop : {-1.0, -3.0, -10.0}) {
      const double expected = a * std::sqrt(std::pow(10.0, -drop / 10.0) - 1.0);
      EXPECT_NEAR(ctl::bandwidth(ctl::tf(vec({a}), vec({1, a})), drop), expected, 1e-13 * expected);
    }
  EXPECT_NEAR(ctl::bandwidth(ctl::tf(vec({1}), vec({1, 1}))), 0.9976, 5e-5);
}

TEST(Bandwidth, SecondOrderClosedFormAndMatlabValues) {
  // ωn²/(s² + 2ζωn s + ωn²): u² = (1 - 2ζ²) + √((1 - 2ζ²)² - 1 + 10^(-dbdrop/10)), ω = u·ωn.
  // MATLAB's documentation: m/(s² + s + m), m = 1..5 → 1.2712 1.9991 2.5298 2.9678 3.3493.
  const double matlab[] = {1.2712, 1.9991, 2.5298, 2.9678, 3.3493};
  for (int m = 1; m <= 5; ++m) {
    const double wn = std::sqrt(m), zeta = 1.0 / (2.0 * wn), c = 1 - 2 * zeta * zeta;
    const double u = std::sqrt(c + std::sqrt(c * c - 1 + std::pow(10.0, 0.3)));
    const double fb = ctl::bandwidth(ctl::tf(vec({double(m)}), vec({1, 1, double(m)})));
    EXPECT_NEAR(fb, u * wn, 1e-12 * u * wn);
    EXPECT_NEAR(fb, matlab[m - 1], 5e-5);
  }
}

TEST(Bandwidth, StateSpaceMatlabExample) {
  // MATLAB's documentation: A = [-2 -1; 1 0], B = [1; 0], C = [1 2], D = 1, dbdrop -3.5 → 0.8348.
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << -2, -1, 1, 0;
  B << 1, 0;
  C << 1, 2;
  const ctl::StateSpace sys = ctl::ss(A, B, C, ctl_test::m1(1));
  const double fb = ctl::bandwidth(sys, -3.5);
  EXPECT_NEAR(fb, 0.8348, 5e-5);
  EXPECT_NEAR(std::abs(ctl::freqresp(ctl::ss2tf(sys), vec({fb}))(0)), std::pow(10.0, -3.5 / 20) * 3.0, 1e-12);
}

TEST(Bandwidth, DiscreteFirstOrderClosedForm) {
  // ZOH of 1/(s + 1) at T: (1 - a)/(z - a), a = e^{-T}; DC gain 1, so 1 - 2a cos θ + a² =
  // (1 - a)²·10^(-dbdrop/10) at θ = ωT.
  const double T = 0.1, a = std::exp(-T);
  const ctl::TransferFunction G = ctl::tf(vec({1 - a}), vec({1, -a}), T);
  const double r = std::pow(10.0, 0.3);
  const double expected = std::acos((1 + a * a - (1 - a) * (1 - a) * r) / (2 * a)) / T;
  EXPECT_NEAR(ctl::bandwidth(G), expected, 1e-11 * expected);
}

TEST(Bandwidth, InfiniteDcGainNaNAndNoDropInf) {
  EXPECT_TRUE(std::isnan(ctl::bandwidth(ctl::tf(vec({1}), vec({1, 1, 0})))));  // 1/(s(s+1))
  EXPECT_EQ(ctl::bandwidth(ctl::tf(vec({1, 0}), vec({1, 1}))), kInf);          // DC gain 0
  EXPECT_EQ(ctl::bandwidth(ctl::tf(vec({1, 1}), vec({1, 2}))), kInf);          // rises from 1/2 to 1
  // A resonance above the DC gain that then falls: the first downward crossing counts, and the
  // gain there is the level.
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 0.2, 1}));
  const double fb = ctl::bandwidth(G);
  EXPECT_GT(fb, 1.0);
  EXPECT_NEAR(std::abs(ctl::freqresp(G, vec({fb}))(0)), std::pow(10.0, -3.0 / 20), 1e-12);
  const VectorXd below = ctl::logspace(-3, std::log10(fb) - 1e-9, 3000);
  EXPECT_GT((ctl::freqresp(G, below).array().abs() - std::pow(10.0, -3.0 / 20)).minCoeff(), 0.0);
}

TEST(Bandwidth, ErrorPaths) {
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 1}));
  EXPECT_THROW_MESSAGE(ctl::bandwidth(G, 0.0), ctl::ValueError, "bandwidth", "dbdrop");
  EXPECT_THROW_MESSAGE(ctl::bandwidth(G, 3.0), ctl::ValueError, "bandwidth", "dbdrop");
  EXPECT_THROW_MESSAGE(ctl::bandwidth(ctl::tf(vec({1, 0, 0}), vec({1, 1}))), ctl::ValueError, "bandwidth", "proper");
  const ctl::StateSpace two = ctl::ss(-Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(2, 2),
                                      Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 2));
  EXPECT_THROW_MESSAGE(ctl::bandwidth(two), ctl::DimensionError, "bandwidth", "one input");
}

}  // namespace
