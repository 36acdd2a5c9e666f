#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <ctl/ctl.hpp>

#include "expect_error.hpp"
#include "test_paths.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;
const double kInf = std::numeric_limits<double>::infinity();

using ctl::vec;

ctl::TransferFunction G(std::initializer_list<double> num, std::initializer_list<double> den, double Ts = 0.0) {
  return ctl::tf(vec(num), vec(den), Ts);
}

// ---------------------------------------------------------------------------------------------
// freqresp, logspace, bode: closed forms.

TEST(Frequency, FirstOrderLagAtCornerFrequency) {
  const ctl::BodeData b = ctl::bode(G({1}, {1, 1}), vec({1.0}));
  EXPECT_NEAR(b.mag_db(0), -10.0 * std::log10(2.0), 1e-12);  // -3.0103 dB
  EXPECT_NEAR(b.mag_db(0), -3.0103, 5e-5);
  EXPECT_NEAR(b.phase_deg(0), -45.0, 1e-12);
  const Eigen::VectorXcd r = ctl::freqresp(G({1}, {1, 1}), vec({1.0}));
  EXPECT_NEAR(r(0).real(), 0.5, 1e-15);
  EXPECT_NEAR(r(0).imag(), -0.5, 1e-15);
}

TEST(Frequency, LogspaceMatchesMatlab) {
  const Eigen::VectorXd w = ctl::logspace(-1, 2, 4);
  ASSERT_EQ(w.size(), 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(w(k), std::pow(10.0, k - 1), 1e-12 * w(k));
  EXPECT_DOUBLE_EQ(ctl::logspace(0, 3, 1)(0), 1000.0);
  EXPECT_THROW(ctl::logspace(0, 1, 0), ctl::ValueError);
  EXPECT_THROW(ctl::logspace(std::nan(""), 1, 5), ctl::ValueError);
}

// 演習6-4: the Bode data of seven elementary transfer functions against their closed forms.
struct Elementary {
  const char* name;
  ctl::TransferFunction G;
  double (*mag)(double);    // |G(jω)|
  double (*phase)(double);  // continuous phase in degrees, from the low-frequency branch
};

TEST(Frequency, Exercise6_4ElementaryBodeDiagrams) {
  const std::vector<Elementary> cases = {
      {"1/s", G({1}, {1, 0}), [](double w) { return 1.0 / w; }, [](double) { return -90.0; }},
      {"s", G({1, 0}, {1}), [](double w) { return w; }, [](double) { return 90.0; }},
      {"1/(s+1)", G({1}, {1, 1}), [](double w) { return 1.0 / std::hypot(1.0, w); },
       [](double w) { return -std::atan(w) * kDeg; }},
      {"s+1", G({1, 1}, {1}), [](double w) { return std::hypot(1.0, w); },
       [](double w) { return std::atan(w) * kDeg; }},
      {"1/(s^2+s+1)", G({1}, {1, 1, 1}), [](double w) { return 1.0 / std::hypot(1.0 - w * w, w); },
       [](double w) { return -std::atan2(w, 1.0 - w * w) * kDeg; }},
      {"(s+1)/(s^2+s+1)", G({1, 1}, {1, 1, 1}),
       [](double w) { return std::hypot(1.0, w) / std::hypot(1.0 - w * w, w); },
       [](double w) { return (std::atan(w) - std::atan2(w, 1.0 - w * w)) * kDeg; }},
      // D(jω) = (2 - ω²) + j(ω - ω³) never crosses the negative real axis for ω > 0 (Im D = 0
      // only at ω = 0, 1 where Re D > 0), so atan2 is the continuous phase: 0° → +90° (two of
      // the three poles are in the right half plane).
      {"1/(s^3+s^2+s+2)", G({1}, {1, 1, 1, 2}),
       [](double w) { return 1.0 / std::hypot(2.0 - w * w, w - w * w * w); },
       [](double w) { return -std::atan2(w - w * w * w, 2.0 - w * w) * kDeg; }},
  };
  const Eigen::VectorXd w = ctl::logspace(-2, 2, 81);
  for (const Elementary& c : cases) {
    SCOPED_TRACE(c.name);
    const ctl::BodeData b = ctl::bode(c.G, w);
    const Eigen::VectorXcd r = ctl::freqresp(c.G, w);
    for (Eigen::Index k = 0; k < w.size(); ++k) {
      EXPECT_NEAR(b.mag_db(k), 20.0 * std::log10(c.mag(w(k))), 1e-11);
      EXPECT_NEAR(b.phase_deg(k), c.phase(w(k)), 1e-10);
      EXPECT_NEAR(std::abs(r(k)), c.mag(w(k)), 1e-13 * c.mag(w(k)));
    }
  }
}

TEST(Frequency, SecondOrderResonance) {
  // ωn²/(s² + 2ζωn s + ωn²): |G(jωn)| = 1/(2ζ), phase -90°; peak 1/(2ζ√(1-ζ²)) at ωn√(1-2ζ²).
  const double z = 0.1, wn = 3.0;
  const ctl::TransferFunction g = G({wn * wn}, {1, 2 * z * wn, wn * wn});
  const ctl::BodeData at = ctl::bode(g, vec({wn}));
  EXPECT_NEAR(at.mag_db(0), -20.0 * std::log10(2 * z), 1e-12);
  EXPECT_NEAR(at.phase_deg(0), -90.0, 1e-12);
  const double wr = wn * std::sqrt(1 - 2 * z * z);
  const ctl::BodeData peak = ctl::bode(g, vec({wr * (1 - 1e-4), wr, wr * (1 + 1e-4)}));
  EXPECT_NEAR(peak.mag_db(1), -20.0 * std::log10(2 * z * std::sqrt(1 - z * z)), 1e-12);
  EXPECT_LT(peak.mag_db(0), peak.mag_db(1));
  EXPECT_LT(peak.mag_db(2), peak.mag_db(1));
  // High frequency: -40 dB/decade, phase → -180° (not +180°).
  const ctl::BodeData hi = ctl::bode(g, vec({1e4}));
  EXPECT_NEAR(hi.phase_deg(0), -180.0, 0.01);
}

TEST(Frequency, LowFrequencyBranchAsMatlab) {
  const Eigen::VectorXd w = vec({1e-3, 1.0, 1e3});
  // Integrator: -90° at every ω; double integrator -180° (the principal arg would say +180°).
  for (Eigen::Index k = 0; k < 3; ++k) {
    EXPECT_NEAR(ctl::bode(G({1}, {1, 0}), w).phase_deg(k), -90.0, 1e-12);
    EXPECT_NEAR(ctl::bode(G({1}, {1, 0, 0}), w).phase_deg(k), -180.0, 1e-12);
    EXPECT_NEAR(ctl::bode(G({1}, {1, 0, 0, 0}), w).phase_deg(k), -270.0, 1e-12);
  }
  // 1/(s-1) = -1/(1-s): starts at -180° and rises to -90°: -180° + atan ω.
  const ctl::BodeData u = ctl::bode(G({1}, {1, -1}), w);
  for (Eigen::Index k = 0; k < 3; ++k) EXPECT_NEAR(u.phase_deg(k), -180.0 + std::atan(w(k)) * kDeg, 1e-10);
  // Negative gain: -180°.
  EXPECT_NEAR(ctl::bode(G({-2}, {1}), vec({1.0})).phase_deg(0), -180.0, 1e-12);
}

TEST(Frequency, PhaseIsContinuousOnAnyGrid) {
  // ((1-s)/(1+s))²: phase -4·atan ω reaches -360° + ..., even on a grid of two points far apart.
  const ctl::TransferFunction g = G({1, -2, 1}, {1, 2, 1});
  const Eigen::VectorXd w = vec({100.0, 0.1, 3.0});
  const ctl::BodeData b = ctl::bode(g, w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    EXPECT_NEAR(b.phase_deg(k), -4.0 * std::atan(w(k)) * kDeg, 1e-10);
    EXPECT_NEAR(b.mag_db(k), 0.0, 1e-12);
  }
  // (s+1)⁴/(s+10)⁵: 4·atan ω - 5·atan(ω/10), from +0.2° at 0.01 rad/s to -87.4° at 1000 rad/s.
  const ctl::TransferFunction h = G({1, 4, 6, 4, 1}, {1, 50, 1000, 10000, 50000, 100000});
  const ctl::BodeData hb = ctl::bode(h, vec({1e3, 1e-2}));
  for (int k = 0; k < 2; ++k) {
    const double ww = hb.w(k);
    EXPECT_NEAR(hb.phase_deg(k), (4 * std::atan(ww) - 5 * std::atan(ww / 10)) * kDeg, 1e-9);
  }
}

TEST(Frequency, AutomaticGrid) {
  // Poles and zeros at 0.5 and 20 rad/s: decades 10^-1 ... 10^2 widened by two on each side.
  const ctl::BodeData b = ctl::bode(G({1, 0.5}, {1, 20}));
  EXPECT_NEAR(b.w(0), 1e-3, 1e-15);
  EXPECT_NEAR(b.w(b.w.size() - 1), 1e4, 1e-8);
  for (Eigen::Index k = 1; k < b.w.size(); ++k) EXPECT_GT(b.w(k), b.w(k - 1));
  // Only an integrator: 10^-2 ... 10^2.
  const ctl::BodeData i = ctl::bode(G({1}, {1, 0}));
  EXPECT_NEAR(i.w(0), 1e-2, 1e-15);
  EXPECT_NEAR(i.w(i.w.size() - 1), 1e2, 1e-10);
  // Discrete: stops at the Nyquist frequency π/Ts.
  const ctl::BodeData d = ctl::bode(G({0.1}, {1, -0.9}, 0.1));
  EXPECT_NEAR(d.w(d.w.size() - 1), kPi / 0.1, 1e-10);
}

TEST(Frequency, DiscreteFrequencyResponse) {
  // Ts/(z-1) at z = e^{jθ}: |·| = Ts/(2 sin(θ/2)), phase -(90° + θ/2) (the half-sample delay).
  const double Ts = 0.2;
  const ctl::TransferFunction g = G({Ts}, {1, -1}, Ts);
  const Eigen::VectorXd w = vec({0.01, 1.0, 5.0, kPi / Ts});
  const ctl::BodeData b = ctl::bode(g, w);
  const Eigen::VectorXcd r = ctl::freqresp(g, w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const double th = w(k) * Ts;
    EXPECT_NEAR(b.mag_db(k), 20 * std::log10(Ts / (2 * std::sin(th / 2))), 1e-11);
    EXPECT_NEAR(b.phase_deg(k), -(90.0 + 0.5 * th * kDeg), 1e-9);
    const std::complex<double> z = std::polar(1.0, th);
    EXPECT_NEAR(std::abs(r(k) - Ts / (z - 1.0)), 0.0, 1e-13 * std::abs(r(k)));
  }
  // A discrete double pole inside the circle at 0.5 and a zero outside at -2: the phase falls
  // continuously to -360° at the Nyquist frequency (G(-1) = 1/2.25 > 0, principal arg 0°).
  const ctl::TransferFunction h = G({1, 2}, {1, -1, 0.25}, 1.0);
  const Eigen::VectorXd wh = ctl::logspace(-3, std::log10(kPi), 400);
  const ctl::BodeData hb = ctl::bode(h, wh);
  for (Eigen::Index k = 0; k < wh.size(); ++k) {
    const std::complex<double> z = std::polar(1.0, wh(k));
    // arg(z + 2) stays in (-90°, 90°); arg(z - 0.5) increases from 0 to 180°.
    const double expected = (std::arg(z + 2.0) - 2.0 * std::arg(z - 0.5)) * kDeg;
    EXPECT_NEAR(hb.phase_deg(k), expected, 1e-9);
  }
  EXPECT_NEAR(hb.phase_deg(wh.size() - 1), -360.0, 1e-9);
}

TEST(Frequency, FreqrespAtPoleIsInfinite) {
  const Eigen::VectorXcd r = ctl::freqresp(G({1}, {1, 0}), vec({0.0, 2.0}));
  EXPECT_TRUE(std::isinf(std::abs(r(0))));
  EXPECT_NEAR(r(1).imag(), -0.5, 1e-15);
}

TEST(Frequency, ErrorPaths) {
  ctl::TransferFunction bad{Eigen::VectorXd(), vec({1, 1}), 0.0};
  EXPECT_THROW(ctl::freqresp(bad, vec({1})), ctl::DimensionError);
  ctl::TransferFunction nan{vec({std::nan("")}), vec({1, 1}), 0.0};
  EXPECT_THROW(ctl::bode(nan), ctl::ValueError);
  EXPECT_THROW(ctl::freqresp(G({1}, {1, 1}), vec({std::nan("")})), ctl::ValueError);
  EXPECT_THROW(ctl::bode(G({1}, {1, 1}), vec({-1.0})), ctl::ValueError);
  EXPECT_THROW(ctl::bode(G({1}, {1, 0.5}, 0.1), vec({40.0})), ctl::ValueError);  // > π/Ts
  ctl::TransferFunction negative_ts{vec({1}), vec({1, 1}), -1.0};
  EXPECT_THROW(ctl::allmargin(negative_ts), ctl::ValueError);
  ctl::TransferFunction zero_den{vec({1}), vec({0, 0}), 0.0};
  EXPECT_THROW(ctl::margin(zero_den), ctl::ValueError);
  // Improper loops have no margins (|L| → ∞).
  EXPECT_THROW(ctl::allmargin(G({1, 0}, {1})), ctl::ValueError);
  EXPECT_THROW_MESSAGE(ctl::margin(G({1, 0, 0}, {1, 1})), ctl::ValueError, "^margin: L must be proper");
}

// ---------------------------------------------------------------------------------------------
// Margins with exact answers.

/// Real roots of x³ + a x² + b x + c with three real roots (trigonometric form of Cardano).
std::vector<double> cubic_real_roots(double a, double b, double c) {
  const double p = b - a * a / 3, q = 2 * a * a * a / 27 - a * b / 3 + c;
  const double r = 2 * std::sqrt(-p / 3), phi = std::acos(3 * q / (p * r));
  std::vector<double> x;
  for (int k = 0; k < 3; ++k) x.push_back(r * std::cos((phi - 2 * kPi * k) / 3) - a / 3);
  return x;
}

TEST(Margins, ThirdOrderTypeOneLoop) {
  // L = 2/(s(s+1)(s+2)): D(jω) = -3ω² + j(2ω - ω³) → phase crossover ω = √2, L = -1/3, gm = 3.
  // |D|² = ω²(ω²+1)(ω²+4) = K² → x³ + 5x² + 4x - 4 = 0 (x = ω²).
  const double K = 2.0;
  const ctl::TransferFunction L = G({K}, {1, 3, 2, 0});
  double x = -1;
  for (double r : cubic_real_roots(5, 4, -K * K))
    if (r > 0) x = r;
  const double wc = std::sqrt(x);
  const double pm = 90.0 - (std::atan(wc) + std::atan(wc / 2)) * kDeg;
  const ctl::AllMargins a = ctl::allmargin(L);
  ASSERT_EQ(a.gm_frequencies.size(), 1);
  EXPECT_NEAR(a.gm_frequencies(0), std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(a.gain_margins(0), 6.0 / K, 1e-13);
  ASSERT_EQ(a.pm_frequencies.size(), 1);
  EXPECT_NEAR(a.pm_frequencies(0), wc, 1e-14);
  EXPECT_NEAR(a.phase_margins(0), pm, 1e-11);
  EXPECT_TRUE(a.stable);  // s³ + 3s² + 2s + 2: 3·2 > 2
  const ctl::Margins m = ctl::margin(L);
  EXPECT_NEAR(m.gm, 3.0, 1e-13);
  EXPECT_NEAR(m.gm_db(), 20 * std::log10(3.0), 1e-12);
  EXPECT_NEAR(m.wcg, std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(m.pm, pm, 1e-11);
  EXPECT_NEAR(m.wcp, wc, 1e-14);
  // K = 6 = the critical gain: gm = 1, pm = 0, both at √2, closed loop marginally stable.
  const ctl::Margins crit = ctl::margin(G({6}, {1, 3, 2, 0}));
  EXPECT_NEAR(crit.gm, 1.0, 1e-12);
  EXPECT_NEAR(crit.pm, 0.0, 1e-9);
  EXPECT_NEAR(crit.wcp, std::sqrt(2.0), 1e-10);
  EXPECT_FALSE(ctl::allmargin(G({6}, {1, 3, 2, 0})).stable);
  // K = 10: gm = 0.6 < 1, closed loop unstable.
  EXPECT_NEAR(ctl::margin(G({10}, {1, 3, 2, 0})).gm, 0.6, 1e-13);
  EXPECT_FALSE(ctl::allmargin(G({10}, {1, 3, 2, 0})).stable);
}

TEST(Margins, Exercise6_4LoopWhereToolsDisagree) {
  // L = 1/(s³+s²+s+2), D(jω) = (2 - ω²) + j(ω - ω³).
  // Im D = 0 at ω = 1 with L(j1) = 1/(2-1) = +1: a crossing of the POSITIVE real axis, so no
  // phase crossover (gm = Inf); L(0) = 1/2 > 0 too. Tools that test "phase ≡ 0 mod 180" or
  // read the phase off a grid report gm = 1 (0 dB) there; it is not a -180° crossing.
  // |D|² = 1: (2-x)² + x(1-x)² = 1 ⟺ x³ - x² - 3x + 3 = (x-1)(x²-3) = 0 → ω = 1 and 3^(1/4).
  // At ω = 1: ∠L = 0 → pm = 180° (±180°: the same point, the loop is at +1, as far from -1 as
  // can be). At ω = 3^(1/4): D = (2-√3) + jω(1-√3), ∠L = atan(ω(1+√3)) → pm = ∠L - 180°
  // ≈ -105.54°. margin() reports the phase margin closest to 0°: -105.54° at 3^(1/4).
  // Closed loop s³+s²+s+3: Routh 1·1 < 1·3 → two right-half-plane poles, unstable.
  const ctl::TransferFunction L = G({1}, {1, 1, 1, 2});
  const ctl::AllMargins a = ctl::allmargin(L);
  EXPECT_EQ(a.gm_frequencies.size(), 0);
  ASSERT_EQ(a.pm_frequencies.size(), 2);
  const double w2 = std::pow(3.0, 0.25);
  const double pm2 = std::atan(w2 * (1 + std::sqrt(3.0))) * kDeg - 180.0;
  EXPECT_NEAR(a.pm_frequencies(0), 1.0, 1e-14);
  EXPECT_NEAR(std::abs(a.phase_margins(0)), 180.0, 1e-9);
  EXPECT_NEAR(a.pm_frequencies(1), w2, 1e-14);
  EXPECT_NEAR(a.phase_margins(1), pm2, 1e-11);
  EXPECT_NEAR(pm2, -105.542, 5e-4);
  EXPECT_FALSE(a.stable);
  const ctl::Margins m = ctl::margin(L);
  EXPECT_EQ(m.gm, kInf);
  EXPECT_TRUE(std::isnan(m.wcg));
  EXPECT_EQ(m.gm_db(), kInf);
  EXPECT_NEAR(m.pm, pm2, 1e-11);
  EXPECT_NEAR(m.wcp, w2, 1e-14);
}

TEST(Margins, NoCrossoverGivesInfAndNaN) {
  const ctl::Margins m = ctl::margin(G({1}, {1, 1}));  // |L| < 1, phase > -90°
  EXPECT_EQ(m.gm, kInf);
  EXPECT_EQ(m.pm, kInf);
  EXPECT_TRUE(std::isnan(m.wcg));
  EXPECT_TRUE(std::isnan(m.wcp));
  const ctl::AllMargins a = ctl::allmargin(G({1}, {1, 1}));
  EXPECT_EQ(a.gain_margins.size(), 0);
  EXPECT_EQ(a.phase_margins.size(), 0);
  EXPECT_TRUE(a.stable);
  // A constant loop: no crossover at all (L = 2), or ω = 0 only (L = -0.5, gm = 2).
  EXPECT_EQ(ctl::allmargin(G({2}, {1})).pm_frequencies.size(), 0);
  const ctl::AllMargins neg = ctl::allmargin(G({-0.5}, {1}));
  ASSERT_EQ(neg.gm_frequencies.size(), 1);
  EXPECT_EQ(neg.gm_frequencies(0), 0.0);
  EXPECT_DOUBLE_EQ(neg.gain_margins(0), 2.0);
}

TEST(Margins, NonMinimumPhase) {
  // (0.1 - 0.01s)/(s²+3s+2): Im N·conj D = ω(0.01ω² - 0.32) → ω = √32; Re L = -3.96/1188.
  const ctl::Margins m = ctl::margin(G({-0.01, 0.1}, {1, 3, 2}));
  EXPECT_NEAR(m.wcg, std::sqrt(32.0), 1e-13);
  EXPECT_NEAR(m.gm, 300.0, 1e-10);
  EXPECT_EQ(m.pm, kInf);
}

TEST(Margins, OpenLoopUnstable) {
  // L = 2/(s-1): |L| = 1 at ω = √3, ∠L = -(180° - 60°) → pm = 60°; L(0) = -2 (real, finite,
  // negative) → phase crossover at ω = 0 with gm = 1/2: the loop is stable (closed loop s + 1)
  // and loses stability when the gain drops below 1.
  const ctl::AllMargins a = ctl::allmargin(G({2}, {1, -1}));
  ASSERT_EQ(a.pm_frequencies.size(), 1);
  EXPECT_NEAR(a.pm_frequencies(0), std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(a.phase_margins(0), 60.0, 1e-11);
  ASSERT_EQ(a.gm_frequencies.size(), 1);
  EXPECT_EQ(a.gm_frequencies(0), 0.0);
  EXPECT_NEAR(a.gain_margins(0), 0.5, 1e-15);
  EXPECT_TRUE(a.stable);
  // (s-18)/(s²-3s-10): ω⁴ + 28ω² - 224 = 0 → ω² = √420 - 14; closed loop s² - 2s - 28 unstable.
  const ctl::TransferFunction L = G({1, -18}, {1, -3, -10});
  const ctl::AllMargins b = ctl::allmargin(L);
  const double wc = std::sqrt(std::sqrt(420.0) - 14.0);
  ASSERT_EQ(b.pm_frequencies.size(), 1);
  EXPECT_NEAR(b.pm_frequencies(0), wc, 1e-14);
  const std::complex<double> s(0.0, wc);
  const double pm = 180.0 + std::arg((s - 18.0) / (s * s - 3.0 * s - 10.0)) * kDeg;
  EXPECT_NEAR(b.phase_margins(0), pm > 180 ? pm - 360 : pm, 1e-11);
  EXPECT_NEAR(b.phase_margins(0), 147.0743, 1e-4);  // python-control's test value
  EXPECT_FALSE(b.stable);
}

TEST(Margins, ConditionallyStableTypeThree) {
  // (s+0.1)²/(s³(s+1)): Im N·conj D = ω³(0.01 - 0.8ω²) → ω² = 0.0125; Re L = -0.2025/(ω²(1+ω²))
  // = -16 → gm = 1/16, yet the closed loop s⁴ + s³ + s² + 0.2s + 0.01 is stable.
  const ctl::AllMargins a = ctl::allmargin(G({1, 0.2, 0.01}, {1, 1, 0, 0, 0}));
  ASSERT_EQ(a.gm_frequencies.size(), 1);
  EXPECT_NEAR(a.gm_frequencies(0), std::sqrt(0.0125), 1e-15);
  EXPECT_NEAR(a.gain_margins(0), 1.0 / 16.0, 1e-15);
  EXPECT_TRUE(a.stable);
}

TEST(Margins, DiscreteIntegrator) {
  // k/(z-1): |e^{jθ}-1| = 2 sin(θ/2) = k → θc = 2 asin(k/2); ∠L = -(90° + θ/2) → pm = 90° - θc/2;
  // the phase reaches -180° at the Nyquist frequency, L(-1) = -k/2 → gm = 2/k; pole 1 - k.
  const double k = 1.0, Ts = 0.1;
  const ctl::AllMargins a = ctl::allmargin(G({k}, {1, -1}, Ts));
  ASSERT_EQ(a.pm_frequencies.size(), 1);
  const double thc = 2 * std::asin(k / 2);
  EXPECT_NEAR(a.pm_frequencies(0), thc / Ts, 1e-12);
  EXPECT_NEAR(a.phase_margins(0), 90.0 - 0.5 * thc * kDeg, 1e-10);
  ASSERT_EQ(a.gm_frequencies.size(), 1);
  EXPECT_NEAR(a.gm_frequencies(0), kPi / Ts, 1e-12);
  EXPECT_NEAR(a.gain_margins(0), 2.0 / k, 1e-14);
  EXPECT_TRUE(a.stable);
  EXPECT_FALSE(ctl::allmargin(G({2.5}, {1, -1}, Ts)).stable);
}

TEST(Margins, DiscreteMatlabDocumentationExample) {
  // The example of MATLAB's margin page: Gm = 2.0517, Pm = 13.5711, Wcg = 5.4374, Wcp = 4.3544
  // (4 decimals; for the printed coefficients a bisection in double gives Pm = 13.571156, so
  // the page's value carries about 1e-4 of coefficient rounding).
  const ctl::Margins m = ctl::margin(G({0.04798, 0.0464}, {1, -1.81, 0.9048}, 0.1));
  EXPECT_NEAR(m.gm, 2.0517, 1e-4);
  EXPECT_NEAR(m.pm, 13.5711, 1e-4);
  EXPECT_NEAR(m.wcg, 5.4374, 1e-4);
  EXPECT_NEAR(m.wcp, 4.3544, 1e-4);
}

TEST(Margins, MarginPicksClosestToZeroDbAndZeroDegrees) {
  // 100 s/(s²+2s+2)⁴ (Bavafa-Toosi 25b): gm 0.261 and 1056, pm -126.8° and -156.1°:
  // margin keeps |log gm| smallest (0.261: 11.7 dB below 0 dB vs 60.5 dB above) and |pm|.
  const ctl::TransferFunction L = G({100, 0}, {1, 8, 32, 80, 136, 160, 128, 64, 16});
  const ctl::AllMargins a = ctl::allmargin(L);
  ASSERT_EQ(a.gain_margins.size(), 2);
  ASSERT_EQ(a.phase_margins.size(), 2);
  const ctl::Margins m = ctl::margin(L);
  EXPECT_EQ(m.gm, a.gain_margins(0));
  EXPECT_EQ(m.wcg, a.gm_frequencies(0));
  EXPECT_EQ(m.pm, a.phase_margins(0));
  EXPECT_EQ(m.wcp, a.pm_frequencies(0));
  EXPECT_LT(std::abs(std::log(a.gain_margins(0))), std::abs(std::log(a.gain_margins(1))));
  EXPECT_LT(std::abs(a.phase_margins(0)), std::abs(a.phase_margins(1)));
}

// ---------------------------------------------------------------------------------------------
// The benchmark collection (tests/data/margins_cases.json): every gain and phase crossover.

std::vector<double> doubles(const nlohmann::json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(x.get<double>());
  return v;
}

Eigen::VectorXd to_vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

TEST(Margins, BenchmarkCollectionAllCrossovers) {
  std::ifstream in(ctl_test::source_dir() + "/tests/data/margins_cases.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json data = nlohmann::json::parse(in);
  int checked = 0;
  double worst_w = 0, worst_pm = 0, worst_gm = 0;
  for (const auto& c : data["cases"]) {
    const std::string name = c["name"];
    SCOPED_TRACE(name);
    const double dt = c.contains("dt") ? c["dt"].get<double>() : 0.0;
    const ctl::AllMargins a = ctl::allmargin(ctl::tf(to_vec(doubles(c["num"])), to_vec(doubles(c["den"])), dt));
    const std::vector<double> wgc = doubles(c["wgc"]), pm = doubles(c["pm_deg"]);
    const std::vector<double> wpc = doubles(c["wpc"]), gm = doubles(c["gm"]);
    ASSERT_EQ(a.pm_frequencies.size(), static_cast<Eigen::Index>(wgc.size()));
    ASSERT_EQ(a.gm_frequencies.size(), static_cast<Eigen::Index>(wpc.size()));
    for (std::size_t k = 0; k < wgc.size(); ++k) {
      const Eigen::Index i = static_cast<Eigen::Index>(k);
      EXPECT_NEAR(a.pm_frequencies(i), wgc[k], 1e-9 * wgc[k]);
      // The reference uses mod(∠L, 360) - 180; ours is (-180, 180]: equal modulo 360°.
      const double d = std::remainder(a.phase_margins(i) - pm[k], 360.0);
      EXPECT_NEAR(d, 0.0, 1e-7);
      worst_w = std::max(worst_w, std::abs(a.pm_frequencies(i) - wgc[k]) / wgc[k]);
      worst_pm = std::max(worst_pm, std::abs(d));
    }
    for (std::size_t k = 0; k < wpc.size(); ++k) {
      const Eigen::Index i = static_cast<Eigen::Index>(k);
      EXPECT_NEAR(a.gm_frequencies(i), wpc[k], 1e-9 * std::max(wpc[k], 1e-300));
      EXPECT_NEAR(a.gain_margins(i), gm[k], 1e-8 * gm[k]);
      if (wpc[k] > 0) worst_w = std::max(worst_w, std::abs(a.gm_frequencies(i) - wpc[k]) / wpc[k]);
      worst_gm = std::max(worst_gm, std::abs(a.gain_margins(i) - gm[k]) / gm[k]);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 36);
  std::cout << "[ margins ] " << checked << " cases; worst relative crossover error " << worst_w
            << ", worst pm error " << worst_pm << " deg, worst relative gm error " << worst_gm << "\n";
}

}  // namespace
