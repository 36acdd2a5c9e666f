// Unit tests of pade (pade.hpp): MATLAB's coefficients, agreement with the Taylor series of
// e^{-sT} through s^(2n) (and not beyond), the all-pass property and the phase against -ωT.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "ctl/errors.hpp"
#include "ctl/frequency.hpp"
#include "ctl/linalg.hpp"
#include "ctl/pade.hpp"
#include "ctl/transfer_function.hpp"

#include "expect_error.hpp"

namespace {

using Eigen::VectorXd;
using ctl::vec;

/// Taylor coefficients q₀..q_K of num/den about s = 0 (power-series division).
VectorXd series(const ctl::TransferFunction& G, int K) {
  const VectorXd n = G.num.reverse(), d = G.den.reverse();  // ascending
  VectorXd q = VectorXd::Zero(K + 1);
  for (int k = 0; k <= K; ++k) {
    double v = k < n.size() ? n(k) : 0.0;
    for (int i = 1; i <= k && i < d.size(); ++i) v -= d(i) * q(k - i);
    q(k) = v / d(0);
  }
  return q;
}

TEST(Pade, MatlabCoefficients) {
  // MATLAB: pade(0.1, 3) = (-s³ + 120s² - 6000s + 120000)/(s³ + 120s² + 6000s + 120000),
  // pade(1, 1) = (-s + 2)/(s + 2).
  const ctl::TransferFunction G = ctl::pade(0.1, 3);
  const VectorXd num = vec({-1, 120, -6000, 120000}), den = vec({1, 120, 6000, 120000});
  EXPECT_LE((G.num - num).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LE((G.den - den).cwiseAbs().maxCoeff(), 1e-10);
  const ctl::TransferFunction G1 = ctl::pade(1.0, 1);
  EXPECT_NEAR(G1.num(0), -1.0, 1e-15);
  EXPECT_NEAR(G1.num(1), 2.0, 1e-15);
  EXPECT_NEAR(G1.den(1), 2.0, 1e-15);
}

TEST(Pade, TaylorAgreementThroughOrderTwoN) {
  for (double T : {0.05, 0.5, 2.0})
    for (int n = 1; n <= 8; ++n) {
      const VectorXd q = series(ctl::pade(T, n), 2 * n + 1);
      double term = 1.0;  // (-T)^k/k!
      for (int k = 0; k <= 2 * n; ++k) {
        EXPECT_NEAR(q(k), term, 1e-9 * std::abs(term) + 1e-300) << "T " << T << " n " << n << " k " << k;
        term *= -T / (k + 1);
      }
      // The first coefficient it misses: the error of the [n/n] approximant starts with
      // (n!)²/((2n)!(2n+1)!)·(sT)^(2n+1), i.e. 1/binom(2n, n) of the Taylor term.
      double inverse_binomial = 1.0;
      for (int i = 1; i <= n; ++i) inverse_binomial *= static_cast<double>(i) / (n + i);
      EXPECT_NEAR(std::abs(q(2 * n + 1) - term) / std::abs(term), inverse_binomial, 1e-6 * inverse_binomial)
          << "T " << T << " n " << n;
    }
}

TEST(Pade, AllPassWithPhaseNearTheDelay) {
  std::mt19937 gen(21);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int n = 1; n <= 10; ++n) {
    const double T = 0.3;
    const ctl::TransferFunction G = ctl::pade(T, n);
    VectorXd w(50);
    for (Eigen::Index k = 0; k < w.size(); ++k) w(k) = std::pow(10.0, u(gen));
    const Eigen::VectorXcd g = ctl::freqresp(G, w);
    for (Eigen::Index k = 0; k < w.size(); ++k) EXPECT_NEAR(std::abs(g(k)), 1.0, 1e-12) << "n " << n;
    // At ωT = x the phase is -x up to the approximant's first error term
    // (n!)²/((2n)!(2n+1)!)·x^(2n+1) (relative O(x²) beyond it; for n = 1: -2·atan(x/2) = -x + x³/12).
    const double x = 0.1;
    double coefficient = 1.0;
    for (int i = 1; i <= n; ++i) coefficient *= static_cast<double>(i) / (n + i);  // (n!)²/(2n)!
    for (int i = 1; i <= 2 * n + 1; ++i) coefficient /= i;                         // /(2n+1)!
    const double error = std::abs(std::arg(ctl::freqresp(G, vec({x / T}))(0)) + x);
    const double leading = coefficient * std::pow(x, 2 * n + 1);
    EXPECT_LE(error, 1.02 * leading + 1e-16) << "n " << n;
    if (leading > 1e-13) {
      EXPECT_GE(error, 0.98 * leading) << "n " << n;
    }
  }
}

TEST(Pade, ZeroDelayOrOrderIsOneAndErrors) {
  for (const ctl::TransferFunction& G : {ctl::pade(0.0, 3), ctl::pade(1.0, 0)}) {
    ASSERT_EQ(G.num.size(), 1);
    EXPECT_EQ(G.num(0), 1.0);
    EXPECT_EQ(G.den(0), 1.0);
  }
  EXPECT_THROW_MESSAGE(ctl::pade(-1.0, 2), ctl::ValueError, "pade", "T");
  EXPECT_THROW_MESSAGE(ctl::pade(1.0, -1), ctl::ValueError, "pade", "n");
}

}  // namespace
