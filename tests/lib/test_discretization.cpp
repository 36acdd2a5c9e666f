// Unit tests of c2d / d2c (discretization.hpp) and of the frequency response of sampled models:
// round trips for every method, closed forms of first-order models, the pole map z = e^{sTs},
// Tustin's exact match at the prewarp frequency, MATLAB's matched example, discrete margins
// against their closed forms.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <ctl/ctl.hpp>
#include <random>
#include <string>

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using ctl::vec;
using ctl_test::randn;
using ctl_test::rel_err;
using cd = std::complex<double>;
using Method = ctl::C2dMethod;

const double kPi = std::acos(-1.0);

// A random stable model with a fixed seed: eigenvalues of randn(n, n) shifted to Re <= -0.3.
ctl::StateSpace random_stable(unsigned seed, Eigen::Index n, Eigen::Index m, Eigen::Index p, bool with_d) {
  std::mt19937 gen(seed);
  MatrixXd A = randn(n, n, gen);
  const double shift = A.eigenvalues().real().maxCoeff() + 0.3;
  A -= shift * MatrixXd::Identity(n, n);
  const MatrixXd B = randn(n, m, gen), C = randn(p, n, gen);
  const MatrixXd D = with_d ? randn(p, m, gen) : MatrixXd::Zero(p, m);
  return ctl::ss(A, B, C, D);
}

double model_error(const ctl::StateSpace& a, const ctl::StateSpace& b) {
  return std::max({rel_err(a.A, b.A), rel_err(a.B, b.B), rel_err(a.C, b.C), rel_err(a.D, b.D)});
}

// Coefficients of p with leading zeros up to length n.
VectorXd padded(const VectorXd& p, Eigen::Index n) {
  VectorXd q = VectorXd::Zero(std::max(n, p.size()));
  q.tail(p.size()) = p;
  return q;
}

// num and den of a against those of b (tf() normalizes den to monic); a leading coefficient
// that is rounding in one (a biproper D of 1e-17 from a cancellation) counts as its size.
double tf_error(const ctl::TransferFunction& a, const ctl::TransferFunction& b) {
  if (a.den.size() != b.den.size()) return INFINITY;
  const Eigen::Index n = std::max(a.num.size(), b.num.size());
  return std::max(rel_err(padded(a.num, n), padded(b.num, n)), rel_err(a.den, b.den));
}

const char* method_name(Method m) {
  switch (m) {
    case Method::ZOH: return "ZOH";
    case Method::FOH: return "FOH";
    case Method::Tustin: return "Tustin";
    case Method::Matched: return "Matched";
    case Method::Impulse: return "Impulse";
  }
  return "?";
}

// ---------------------------------------------------------------- round trips --------------------

TEST(Discretization, C2dThenD2cReturnsTheStateSpaceModel) {
  const double Ts = 0.1;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const ctl::StateSpace sys = random_stable(seed, 4, 2, 3, true), strict = random_stable(seed, 4, 2, 3, false);
    for (const Method m : {Method::ZOH, Method::FOH, Method::Tustin}) {
      const ctl::StateSpace d = ctl::c2d(sys, Ts, m);
      EXPECT_DOUBLE_EQ(d.Ts, Ts);
      EXPECT_LT(model_error(ctl::d2c(d, m), sys), 1e-10) << method_name(m) << ", seed " << seed;
    }
    const ctl::C2dOptions prewarp{4.0};
    EXPECT_LT(model_error(ctl::d2c(ctl::c2d(sys, Ts, Method::Tustin, prewarp), Method::Tustin, prewarp), sys), 1e-10)
        << "prewarped Tustin, seed " << seed;
    EXPECT_LT(model_error(ctl::d2c(ctl::c2d(strict, Ts, Method::Impulse), Method::Impulse), strict), 1e-10)
        << "Impulse, seed " << seed;
  }
}

TEST(Discretization, C2dThenD2cReturnsTheTransferFunction) {
  // (s + 2)/((s + 1)(s² + s + 4)) and, with an integrator, 11/(s(s + 1)).
  const ctl::TransferFunction G = ctl::tf(vec({1, 2}), ctl::conv(vec({1, 1}), vec({1, 1, 4})));
  const ctl::TransferFunction I = ctl::tf(vec({11}), vec({1, 1, 0}));
  for (const Method m : {Method::ZOH, Method::FOH, Method::Tustin, Method::Matched, Method::Impulse}) {
    // The integrator's pole maps to z = 1, whose real logarithm is 0 (s = 0) again.
    for (const ctl::TransferFunction& g : {G, I}) {
      const ctl::TransferFunction d = ctl::c2d(g, 0.1, m);
      EXPECT_DOUBLE_EQ(d.Ts, 0.1);
      EXPECT_LT(tf_error(ctl::d2c(d, m), g), 1e-9) << method_name(m) << ", order " << g.order();
    }
  }
}

// ---------------------------------------------------------------- closed forms --------------------

TEST(Discretization, FirstOrderClosedForms) {
  const double a = 3.0, Ts = 0.2, e = std::exp(-a * Ts);
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, a}));
  // ZOH (4-8): (1 - e^{-aTs})/a / (z - e^{-aTs}).
  EXPECT_LT(tf_error(ctl::c2d(G, Ts), ctl::tf(vec({(1 - e) / a}), vec({1, -e}), Ts)), 1e-14);
  // Tustin: s = (2/Ts)(z - 1)/(z + 1) gives (z + 1)/((2/Ts + a)z + (a - 2/Ts)).
  const double c = 2 / Ts;
  EXPECT_LT(tf_error(ctl::c2d(G, Ts, Method::Tustin), ctl::tf(vec({1, 1}), vec({c + a, a - c}), Ts)), 1e-14);
  // Impulse invariant: Ts·Σ e^{-akTs} z^{-k} = Ts·z/(z - e^{-aTs}).
  EXPECT_LT(tf_error(ctl::c2d(G, Ts, Method::Impulse), ctl::tf(vec({Ts, 0}), vec({1, -e}), Ts)), 1e-14);
  // Matched: the pole to e^{-aTs}, relative degree 1 adds no zero, DC gain 1/a kept.
  EXPECT_LT(tf_error(ctl::c2d(G, Ts, Method::Matched), ctl::tf(vec({(1 - e) / a}), vec({1, -e}), Ts)), 1e-14);
}

TEST(Discretization, MatchedOfMatlabsExample) {
  // MATLAB: c2d(tf(11, [1 1 0]), 0.1, 'matched') = 0.052339 (z + 1)/((z - 1)(z - 0.9048)): one
  // of the two zeros at s = ∞ to z = -1, the gain of the integrator's asymptote 11 kept:
  // lim ((z - 1)/Ts)·Gd = K·2/(Ts(1 - e^{-Ts})) = 11.
  const double Ts = 0.1, e = std::exp(-Ts);
  const ctl::TransferFunction d = ctl::c2d(ctl::tf(vec({11}), vec({1, 1, 0})), Ts, Method::Matched);
  const double K = 11 * Ts * (1 - e) / 2;
  EXPECT_NEAR(K, 0.052339, 5e-7);
  EXPECT_LT(tf_error(d, ctl::tf(vec({K, K}), vec({1, -(1 + e), e}), Ts)), 1e-14);
  // The state-space overload is the same model (through ss2tf and tf2ss).
  const ctl::StateSpace ds = ctl::c2d(ctl::tf2ss(ctl::tf(vec({11}), vec({1, 1, 0}))), Ts, Method::Matched);
  EXPECT_LT(tf_error(ctl::ss2tf(ds), d), 1e-12);
}

TEST(Discretization, PolesMapByTheExponential) {
  // ZOH, FOH and Impulse keep Ad = e^{ATs}; Matched maps poles and finite zeros by e^{sTs}.
  const double Ts = 0.15;
  const ctl::StateSpace sys = random_stable(11, 5, 1, 1, false);
  const Eigen::VectorXcd p = ctl::sort_roots(sys.A.eigenvalues());
  Eigen::VectorXcd expected(p.size());
  for (Eigen::Index i = 0; i < p.size(); ++i) expected(i) = std::exp(p(i) * Ts);
  expected = ctl::sort_roots(expected);
  for (const Method m : {Method::ZOH, Method::FOH, Method::Impulse, Method::Matched}) {
    const Eigen::VectorXcd z = ctl::sort_roots(ctl::pole(ctl::c2d(sys, Ts, m)));
    ASSERT_EQ(z.size(), expected.size()) << method_name(m);
    EXPECT_LT((z - expected).cwiseAbs().maxCoeff(), 1e-9) << method_name(m);
  }
  const ctl::TransferFunction G = ctl::ss2tf(sys);
  const Eigen::VectorXcd zeros = ctl::zero(G);
  const Eigen::VectorXcd zd = ctl::zero(ctl::c2d(G, Ts, Method::Matched));
  // Relative degree 5 - zeros.size(): that many minus one zeros at z = -1.
  const Eigen::Index at_minus_one = 5 - zeros.size() - 1;
  ASSERT_EQ(zd.size(), zeros.size() + at_minus_one);
  for (Eigen::Index i = 0; i < zeros.size(); ++i) {
    const cd target = std::exp(zeros(i) * Ts);
    double nearest = INFINITY;
    for (Eigen::Index j = 0; j < zd.size(); ++j) nearest = std::min(nearest, std::abs(zd(j) - target));
    EXPECT_LT(nearest, 1e-7) << "zero " << zeros(i);
  }
}

// ---------------------------------------------------------------- frequency responses ------------

TEST(Discretization, TustinIsExactAtThePrewarpFrequency) {
  const ctl::TransferFunction G = ctl::tf(vec({2, 1}), ctl::conv(vec({1, 0.4, 9}), vec({1, 3})));
  const double Ts = 0.2;
  for (const double wp : {0.5, 3.0, 10.0}) {
    const ctl::TransferFunction Gd = ctl::c2d(G, Ts, Method::Tustin, ctl::C2dOptions{wp});
    const cd gd = ctl::freqresp(Gd, vec({wp}))(0), gc = ctl::freqresp(G, vec({wp}))(0);
    EXPECT_LT(std::abs(gd - gc), 1e-13 * std::abs(gc)) << "wp = " << wp;
  }
  // Without prewarping the frequency axis is warped: Gd(e^{jωTs}) = G(j(2/Ts)tan(ωTs/2)).
  const ctl::TransferFunction Gd = ctl::c2d(G, Ts, Method::Tustin);
  for (const double w : {0.1, 1.0, 3.0, 10.0, 15.0}) {
    const cd gd = ctl::freqresp(Gd, vec({w}))(0), gc = ctl::freqresp(G, vec({2 / Ts * std::tan(w * Ts / 2)}))(0);
    EXPECT_LT(std::abs(gd - gc), 1e-12 * std::abs(gc)) << "w = " << w;
  }
}

TEST(Discretization, DiscreteBodeIsTheTransferFunctionOnTheUnitCircle) {
  // bode of a sampled model against num(z)/den(z) evaluated directly at z = e^{jωTs}.
  const double Ts = 0.05;
  const ctl::TransferFunction Gd = ctl::c2d(ctl::tf(vec({5, 10}), vec({1, 1.2, 16, 4})), Ts);
  const ctl::BodeData b = ctl::bode(Gd);
  EXPECT_NEAR(b.w(b.w.size() - 1), kPi / Ts, 1e-9 * kPi / Ts);  // the grid ends at Nyquist
  for (Eigen::Index k = 0; k < b.w.size(); k += 7) {
    const cd z = std::polar(1.0, b.w(k) * Ts);
    const cd g = ctl::polyval(Gd.num, z) / ctl::polyval(Gd.den, z);
    EXPECT_NEAR(b.mag_db(k), 20 * std::log10(std::abs(g)), 1e-9) << "w = " << b.w(k);
    const double wrapped = std::remainder(b.phase_deg(k) - std::arg(g) * 180 / kPi, 360.0);
    EXPECT_NEAR(wrapped, 0.0, 1e-9) << "w = " << b.w(k);
  }
}

TEST(Discretization, DiscreteMarginsOfADelayedIntegrator) {
  // L(z) = K/(z(z - 1)): on z = e^{jθ}, |L| = K/(2 sin(θ/2)) and ∠L = -(90° + 3θ/2). The phase
  // crosses -180° at θ = π/3, where |L| = K (gm = 1/K); |L| = 1 at θc = 2 asin(K/2), where
  // pm = 90° - 1.5·θc.
  const double Ts = 0.01;
  for (const double K : {0.25, 0.5, 0.9}) {
    const ctl::Margins m = ctl::margin(ctl::tf(vec({K}), vec({1, -1, 0}), Ts));
    const double thc = 2 * std::asin(K / 2);
    EXPECT_NEAR(m.gm, 1 / K, 1e-10) << "K = " << K;
    EXPECT_NEAR(m.wcg, kPi / 3 / Ts, 1e-8) << "K = " << K;
    EXPECT_NEAR(m.wcp, thc / Ts, 1e-8) << "K = " << K;
    EXPECT_NEAR(m.pm, 90 - 1.5 * thc * 180 / kPi, 1e-8) << "K = " << K;
  }
}

// ---------------------------------------------------------------- errors --------------------------

TEST(Discretization, ArgumentErrorsNameTheFunction) {
  const ctl::StateSpace sys = random_stable(3, 2, 1, 1, true);
  EXPECT_THROW_MESSAGE(ctl::c2d(sys, 0.0, Method::Tustin), ctl::ValueError, "c2d: Ts");
  EXPECT_THROW_MESSAGE(ctl::c2d(sys, 0.1, Method::Tustin, ctl::C2dOptions{40.0}), ctl::ValueError, "c2d: options.prewarp");
  EXPECT_THROW_MESSAGE(ctl::c2d(sys, 0.1, Method::ZOH, ctl::C2dOptions{1.0}), ctl::ValueError, "c2d: options.prewarp");
  EXPECT_THROW_MESSAGE(ctl::c2d(sys, 0.1, Method::Impulse), ctl::ValueError, "c2d: the impulse-invariant method needs D = 0");
  EXPECT_THROW_MESSAGE(ctl::c2d(random_stable(3, 2, 2, 1, false), 0.1, Method::Matched), ctl::DimensionError,
                       "c2d: the matched method");
  EXPECT_THROW_MESSAGE(ctl::d2c(sys), ctl::ValueError, "d2c: sys must be discrete");
  // Ad with a negative real eigenvalue has no real logarithm (ZOH); Ad = -I has no Tustin preimage.
  const ctl::StateSpace flip = ctl::ss(ctl_test::m1(-0.5), ctl_test::m1(1), ctl_test::m1(1), ctl_test::m1(0), 0.1);
  EXPECT_THROW_MESSAGE(ctl::d2c(flip), ctl::ValueError, "d2c: sys.A has the eigenvalue");
  const ctl::StateSpace nyquist = ctl::ss(ctl_test::m1(-1), ctl_test::m1(1), ctl_test::m1(1), ctl_test::m1(0), 0.1);
  EXPECT_THROW_MESSAGE(ctl::d2c(nyquist, Method::Tustin), ctl::ValueError, "d2c: Ad + I is singular");
  EXPECT_THROW_MESSAGE(ctl::d2c(ctl::tf(vec({1}), vec({1, 0.5}), 0.1), Method::Matched), ctl::ValueError,
                       "d2c: G has a root");
  EXPECT_THROW_MESSAGE(ctl::c2d(ctl::tf(vec({1, 0, 0}), vec({1, 1})), 0.1), ctl::ValueError, "c2d: ");
}

}  // namespace
