// Unit tests of zpk.hpp: zpkdata of a factored transfer function against its known zeros, poles
// and gain, zpk(z, p, k) against the expanded product, the round trip zpk(zpkdata(G)) = G, the
// channel of a model, discrete sample times and the conjugate-pair check.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>

#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/matlab_syntax.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/zpk.hpp"

#include "expect_error.hpp"

namespace {

using cd = std::complex<double>;
using Eigen::VectorXcd;
using Eigen::VectorXd;

// G = 2(s + 1)/((s + 2)(s² + 2s + 5)): zeros {-1}, poles {-2, -1 ± 2j}, gain 2.
TEST(Zpk, DataOfAFactoredTransferFunction) {
  const ctl::TransferFunction G = ctl::tf({2, 2}, ctl::conv(ctl::vec({1, 2}), ctl::vec({1, 2, 5})));
  const ctl::ZeroPoleGain d = ctl::zpkdata(G);
  EXPECT_DOUBLE_EQ(d.k, 2.0);
  ASSERT_EQ(d.z.size(), 1);
  EXPECT_NEAR(std::abs(d.z(0) - cd(-1, 0)), 0.0, 1e-15);
  ASSERT_EQ(d.p.size(), 3);
  const VectorXcd want = ctl::sort_roots((VectorXcd(3) << cd(-2, 0), cd(-1, 2), cd(-1, -2)).finished());
  EXPECT_LE((d.p - want).norm(), 1e-14);
  // Back: zpk(zpkdata(G)) is G up to the rounding of the roots.
  const ctl::TransferFunction back = ctl::zpk(d);
  EXPECT_LE((back.num - G.num).norm(), 1e-13 * G.num.norm());
  EXPECT_LE((back.den - G.den).norm(), 1e-13 * G.den.norm());
  // The channel of a realization: the same data.
  const ctl::ZeroPoleGain ds = ctl::zpkdata(ctl::tf2ss(G));
  EXPECT_NEAR(ds.k, 2.0, 1e-12);
  EXPECT_LE((ds.p - want).norm(), 1e-12);
}

TEST(Zpk, ProductFormExpandsToTheCoefficients) {
  // 3(s - 1)(s + 4)/(s(s + 1 - j)(s + 1 + j)) = 3(s² + 3s - 4)/(s³ + 2s² + 2s).
  const ctl::TransferFunction G = ctl::zpk((VectorXcd(2) << cd(1, 0), cd(-4, 0)).finished(), (VectorXcd(3) << cd(0, 0), cd(-1, 1), cd(-1, -1)).finished(), 3.0);
  EXPECT_EQ(G.num, ctl::vec({3, 9, -12}));
  EXPECT_EQ(G.den, ctl::vec({1, 2, 2, 0}));
  // No zeros, no poles, zero gain, discrete.
  EXPECT_EQ(ctl::zpk(VectorXcd(0), (VectorXcd(1) << cd(-2, 0)).finished(), 5.0).num, ctl::vec({5}));
  EXPECT_EQ(ctl::zpk(VectorXcd(0), VectorXcd(0), 7.0).den, ctl::vec({1}));
  const ctl::ZeroPoleGain zero = ctl::zpkdata(ctl::zpk((VectorXcd(1) << cd(1, 0)).finished(), (VectorXcd(1) << cd(-1, 0)).finished(), 0.0));
  EXPECT_EQ(zero.k, 0.0);
  EXPECT_EQ(zero.z.size(), 0);
  const ctl::TransferFunction Gd = ctl::zpk((VectorXcd(1) << cd(0.5, 0)).finished(), (VectorXcd(1) << cd(0.9, 0)).finished(), 1.0, 0.1);
  EXPECT_EQ(Gd.Ts, 0.1);
  EXPECT_EQ(ctl::zpkdata(Gd).Ts, 0.1);
}

TEST(Zpk, UnpairedComplexRootsAreRefused) {
  EXPECT_THROW_MESSAGE(ctl::zpk((VectorXcd(1) << cd(1, 1)).finished(), (VectorXcd(1) << cd(-1, 0)).finished(), 1.0), ctl::ValueError, "zpk: z: poly", "conjugate pairs");
  EXPECT_THROW_MESSAGE(ctl::zpk(VectorXcd(0), (VectorXcd(1) << cd(-1, 2)).finished(), 1.0), ctl::ValueError, "zpk: p: poly");
}

}  // namespace
