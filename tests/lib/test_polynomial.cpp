#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <ctl/ctl.hpp>
#include <limits>
#include <string>
#include <vector>

#include "expect_error.hpp"

namespace {

using cd = std::complex<double>;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

using ctl::vec;

// Sorted by real part then imaginary part, for comparing root sets.
std::vector<cd> sorted(const Eigen::VectorXcd& r) {
  std::vector<cd> v(r.data(), r.data() + r.size());
  std::sort(v.begin(), v.end(), [](cd a, cd b) {
    if (std::abs(a.real() - b.real()) > 1e-9) return a.real() < b.real();
    return a.imag() < b.imag();
  });
  return v;
}

int rhp_count(const Eigen::VectorXcd& r) {
  return static_cast<int>(std::count_if(r.data(), r.data() + r.size(), [](cd z) { return z.real() > 1e-9; }));
}
int axis_count(const Eigen::VectorXcd& r) {
  return static_cast<int>(std::count_if(r.data(), r.data() + r.size(), [](cd z) { return std::abs(z.real()) <= 1e-6; }));
}

// ------------------------------------------------------------------------------------------
// roots, poly, charpoly

TEST(Polynomial, RootsOfFactoredPolynomials) {
  // (s+1)(s+2)(s+3) = s³ + 6s² + 11s + 6
  const auto r = sorted(ctl::roots(vec({1, 6, 11, 6})));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0].real(), -3, 1e-13);
  EXPECT_NEAR(r[1].real(), -2, 1e-13);
  EXPECT_NEAR(r[2].real(), -1, 1e-13);
  // s² + s + 1: -1/2 ± j√3/2
  const auto c = sorted(ctl::roots(vec({1, 1, 1})));
  EXPECT_NEAR(c[0].real(), -0.5, 1e-15);
  EXPECT_NEAR(c[0].imag(), -std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(c[1].imag(), std::sqrt(3.0) / 2, 1e-15);
  // Lecture 演習5-1: 1/(s²+2) has poles ±j√2.
  const auto j = sorted(ctl::roots(vec({1, 0, 2})));
  EXPECT_NEAR(j[0].real(), 0, 1e-15);
  EXPECT_NEAR(j[1].imag(), std::sqrt(2.0), 1e-15);
}

TEST(Polynomial, RootsDropLeadingZerosAndKeepRootsAtOrigin) {
  // Leading zeros are dropped: 0·s² + s + 2 has the single root -2.
  const Eigen::VectorXcd r = ctl::roots(vec({0, 0, 1, 2}));
  ASSERT_EQ(r.size(), 1);
  EXPECT_NEAR(r(0).real(), -2, 1e-15);
  // Trailing zeros are exact roots at 0: s²(s - 3).
  const Eigen::VectorXcd z = ctl::roots(vec({1, -3, 0, 0}));
  ASSERT_EQ(z.size(), 3);
  EXPECT_EQ(std::count(z.data(), z.data() + 3, cd(0.0, 0.0)), 2);
  EXPECT_EQ(ctl::roots(vec({5})).size(), 0);  // a nonzero constant has no roots
}

TEST(Polynomial, RootsErrors) {
  EXPECT_THROW_MESSAGE(ctl::roots(Eigen::VectorXd()), ctl::DimensionError, "roots: p must not be empty");
  EXPECT_THROW_MESSAGE(ctl::roots(vec({1, kNaN})), ctl::ValueError, "roots: p must be finite");
  EXPECT_THROW_MESSAGE(ctl::roots(vec({1, kInf, 2})), ctl::ValueError, "roots: p must be finite");
  EXPECT_THROW_MESSAGE(ctl::roots(vec({0, 0, 0})), ctl::ValueError, "roots: p must not be the zero polynomial");
}

TEST(Polynomial, PolyIsTheInverseOfRoots) {
  Eigen::VectorXcd r(4);
  r << cd(-1, 2), cd(-1, -2), cd(3, 0), cd(0, 0);
  // (s² + 2s + 5)(s - 3)s = s⁴ - s³ - s² - 15s
  const Eigen::VectorXd p = ctl::poly(r);
  const Eigen::VectorXd expect = vec({1, -1, -1, -15, 0});
  EXPECT_LT((p - expect).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(ctl::poly(Eigen::VectorXcd()).size(), 1);  // MATLAB poly([]) = 1
  EXPECT_EQ(ctl::poly(Eigen::VectorXcd())(0), 1.0);
  // Round trip on a degree-6 polynomial with real and complex roots.
  const Eigen::VectorXd q = vec({2, -3, 4, 1, -5, 6, 7});
  const Eigen::VectorXd back = ctl::poly(ctl::roots(q)) * q(0);
  EXPECT_LT((back - q).cwiseAbs().maxCoeff(), 1e-12 * q.cwiseAbs().maxCoeff());
}

TEST(Polynomial, PolyErrors) {
  Eigen::VectorXcd r(2);
  r << cd(1, 1), cd(2, -1);  // not a conjugate pair
  EXPECT_THROW_MESSAGE(ctl::poly(r), ctl::ValueError, "poly: r must contain complex roots in conjugate pairs");
  Eigen::VectorXcd bad(1);
  bad << cd(kNaN, 0);
  EXPECT_THROW_MESSAGE(ctl::poly(bad), ctl::ValueError, "poly: r must be finite");
}

TEST(Polynomial, CharpolyOfLectureMatrix) {
  // 演習5-3: poles of the 4x4 A; det(sI - A) must vanish at the eigenvalues, and the
  // coefficients follow from the traces (Newton's identities) for the first two.
  Eigen::MatrixXd A(4, 4);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  const Eigen::VectorXd p = ctl::charpoly(A);
  ASSERT_EQ(p.size(), 5);
  EXPECT_NEAR(p(0), 1.0, 1e-15);
  EXPECT_NEAR(p(1), -A.trace(), 1e-12);
  const double e2 = 0.5 * (A.trace() * A.trace() - (A * A).trace());
  EXPECT_NEAR(p(2), e2, 1e-12);
  EXPECT_NEAR(p(4), A.determinant(), 1e-12);
  // 2x2: s² - tr(A)s + det(A).
  Eigen::MatrixXd B(2, 2);
  B << 0, 1, -2, -3;
  const Eigen::VectorXd q = ctl::charpoly(B);
  EXPECT_LT((q - vec({1, 3, 2})).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_THROW_MESSAGE(ctl::charpoly(Eigen::MatrixXd(2, 3)), ctl::DimensionError, "charpoly: A must be square");
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(2, 2);
  N(0, 1) = kNaN;
  EXPECT_THROW_MESSAGE(ctl::charpoly(N), ctl::ValueError, "charpoly: A must be finite");
}

// ------------------------------------------------------------------------------------------
// polyval, conv, deconv, polyder, polyadd, trim, degree

TEST(Polynomial, PolyvalHorner) {
  const Eigen::VectorXd p = vec({2, -3, 0, 5});  // 2s³ - 3s² + 5
  EXPECT_DOUBLE_EQ(ctl::polyval(p, 2.0), 16 - 12 + 5);
  const cd v = ctl::polyval(p, cd(0, 1));  // 2(-j) - 3(-1) + 5 = 8 - 2j
  EXPECT_NEAR(v.real(), 8, 1e-15);
  EXPECT_NEAR(v.imag(), -2, 1e-15);
}

TEST(Polynomial, ConvMultiplies) {
  const Eigen::VectorXd c = ctl::conv(vec({1, 1}), vec({1, -1}));  // s² - 1
  EXPECT_EQ(c, vec({1, 0, -1}));
  // Evaluation is multiplicative.
  const Eigen::VectorXd a = vec({3, -1, 4, 1}), b = vec({-2, 5, 9});
  const Eigen::VectorXd ab = ctl::conv(a, b);
  ASSERT_EQ(ab.size(), 6);
  for (double s : {-1.3, 0.0, 0.7, 2.5})
    EXPECT_NEAR(ctl::polyval(ab, s), ctl::polyval(a, s) * ctl::polyval(b, s), 1e-12 * (1 + std::abs(ctl::polyval(ab, s))));
  EXPECT_THROW_MESSAGE(ctl::conv(Eigen::VectorXd(), vec({1})), ctl::DimensionError, "conv: a must not be empty");
  EXPECT_THROW_MESSAGE(ctl::conv(vec({1}), vec({kNaN})), ctl::ValueError, "conv: b must be finite");
}

TEST(Polynomial, DeconvDividesWithRemainder) {
  // (s³ + 2s² + 3s + 4) / (s + 1) = s² + s + 2, remainder 2.
  const ctl::PolyDivision d = ctl::deconv(vec({1, 2, 3, 4}), vec({1, 1}));
  EXPECT_EQ(d.quotient, vec({1, 1, 2}));
  EXPECT_EQ(d.remainder, vec({2}));
  // a = conv(b, q) + r on a random-looking case.
  const Eigen::VectorXd a = vec({2, -1, 0, 3, 5, -7}), b = vec({0.5, 2, -1});
  const ctl::PolyDivision e = ctl::deconv(a, b);
  const Eigen::VectorXd back = ctl::polyadd(ctl::conv(b, e.quotient), e.remainder);
  EXPECT_LT((back - a).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(ctl::degree(e.remainder), ctl::degree(b));
  // Divisor of higher degree: quotient 0, remainder a.
  const ctl::PolyDivision f = ctl::deconv(vec({1, 2}), vec({1, 0, 1}));
  EXPECT_EQ(f.quotient, vec({0}));
  EXPECT_EQ(f.remainder, vec({1, 2}));
  // Leading zeros of the divisor are ignored.
  EXPECT_EQ(ctl::deconv(vec({1, 0, -1}), vec({0, 1, 1})).quotient, vec({1, -1}));
  EXPECT_THROW_MESSAGE(ctl::deconv(vec({1, 2}), vec({0, 0})), ctl::ValueError,
                       "deconv: b must not be the zero polynomial");
  EXPECT_THROW_MESSAGE(ctl::deconv(Eigen::VectorXd(), vec({1})), ctl::DimensionError, "deconv: a must not be empty");
  EXPECT_THROW_MESSAGE(ctl::deconv(vec({1, 2}), vec({kInf})), ctl::ValueError, "deconv: b must be finite");
}

TEST(Polynomial, PolyderAndPolyadd) {
  EXPECT_EQ(ctl::polyder(vec({3, 2, 1, 7})), vec({9, 4, 1}));
  EXPECT_EQ(ctl::polyder(vec({0, 0, 4, 1})), vec({4}));  // leading zeros dropped first
  EXPECT_EQ(ctl::polyder(vec({5})), vec({0}));
  EXPECT_EQ(ctl::polyder(vec({0, 0})), vec({0}));
  EXPECT_THROW_MESSAGE(ctl::polyder(Eigen::VectorXd()), ctl::DimensionError, "polyder: p must not be empty");
  EXPECT_THROW_MESSAGE(ctl::polyder(vec({kNaN, 1})), ctl::ValueError, "polyder: p must be finite");
  EXPECT_EQ(ctl::polyadd(vec({1, 2, 3}), vec({4, 5})), vec({1, 6, 8}));
  EXPECT_THROW_MESSAGE(ctl::polyadd(vec({1}), Eigen::VectorXd()), ctl::DimensionError, "polyadd: b must not be empty");
}

TEST(Polynomial, TrimAndDegree) {
  EXPECT_EQ(ctl::trim_leading_zeros(vec({0, 0, 1, 0})), vec({1, 0}));
  EXPECT_EQ(ctl::trim_leading_zeros(vec({0, 0})), vec({0}));
  EXPECT_EQ(ctl::trim_leading_zeros(vec({1e-20, 1}), 1e-15), vec({1}));
  EXPECT_EQ(ctl::degree(vec({0, 3, 0, 1})), 2);
  EXPECT_EQ(ctl::degree(vec({0, 0})), -1);
  EXPECT_EQ(ctl::degree(vec({7})), 0);
}

// ------------------------------------------------------------------------------------------
// Routh table (5-3)

TEST(Routh, Exercise5_2_OneRightHalfPlaneRoot) {
  // 演習5-2: s³ + s² + s - 1. Rows: [1 1], [1 -1], [2], [-1]: one sign change.
  const ctl::RouthTable t = ctl::routh(vec({1, 1, 1, -1}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0], (std::vector<double>{1, 1}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{1, -1}));
  EXPECT_EQ(t.rows[2], (std::vector<double>{2}));
  EXPECT_EQ(t.rows[3], (std::vector<double>{-1}));
  EXPECT_EQ(t.sign_changes, 1);
  EXPECT_FALSE(t.stable);
  EXPECT_FALSE(t.zero_row);
  EXPECT_FALSE(t.epsilon_used);
  EXPECT_EQ(t.sign_changes, rhp_count(ctl::roots(vec({1, 1, 1, -1}))));
}

TEST(Routh, Exercise5_2_ZeroRowSpecialCase) {
  // 演習5-2: s⁵ + s⁴ + s³ + s² + s + 1 = (s + 1)(s² + s + 1)(s² - s + 1). The s³ row vanishes;
  // A(s) = s⁴ + s² + 1, A' = 4s³ + 2s. Rows below: [0.5 1], [-6], [1].
  const Eigen::VectorXd p = vec({1, 1, 1, 1, 1, 1});
  const ctl::RouthTable t = ctl::routh(p);
  EXPECT_TRUE(t.zero_row);
  EXPECT_EQ(t.auxiliary, vec({1, 0, 1, 0, 1}));
  EXPECT_EQ(t.rows[2], (std::vector<double>{4, 2}));
  EXPECT_EQ(t.rows[3], (std::vector<double>{0.5, 1}));
  EXPECT_EQ(t.rows[4], (std::vector<double>{-6}));
  EXPECT_EQ(t.rows[5], (std::vector<double>{1}));
  EXPECT_EQ(t.sign_changes, 2);
  EXPECT_EQ(t.imaginary_axis_roots, 0);
  const Eigen::VectorXcd r = ctl::roots(p);
  EXPECT_EQ(t.sign_changes, rhp_count(r));
  EXPECT_EQ(t.imaginary_axis_roots, axis_count(r));
  EXPECT_FALSE(t.stable);
}

TEST(Routh, ZeroRowWithRootsOnTheImaginaryAxis) {
  // (s² + 2)(s + 1)(s + 3): two roots ±j√2, none in the RHP.
  const Eigen::VectorXd p = ctl::conv(ctl::conv(vec({1, 0, 2}), vec({1, 1})), vec({1, 3}));
  const ctl::RouthTable t = ctl::routh(p);
  EXPECT_TRUE(t.zero_row);
  EXPECT_EQ(t.sign_changes, 0);
  EXPECT_EQ(t.imaginary_axis_roots, 2);
  EXPECT_FALSE(t.stable);
  // Repeated imaginary roots (s² + 1)²(s + 1): two zero rows, four roots on the axis.
  const Eigen::VectorXd q = ctl::conv(ctl::conv(vec({1, 0, 1}), vec({1, 0, 1})), vec({1, 1}));
  const ctl::RouthTable u = ctl::routh(q);
  EXPECT_EQ(u.sign_changes, 0);
  EXPECT_EQ(u.imaginary_axis_roots, 4);
  EXPECT_EQ(u.auxiliary, vec({1, 0, 2, 0, 1}));
  // (s² + 1)(s² - 2s + 5)(s + 2): RHP pair 1 ± 2j, axis pair ±j.
  const Eigen::VectorXd w = ctl::conv(ctl::conv(vec({1, 0, 1}), vec({1, -2, 5})), vec({1, 2}));
  const ctl::RouthTable v = ctl::routh(w);
  const Eigen::VectorXcd rw = ctl::roots(w);
  EXPECT_EQ(v.sign_changes, 2);
  EXPECT_EQ(v.sign_changes, rhp_count(rw));
  EXPECT_EQ(v.imaginary_axis_roots, 2);
  EXPECT_EQ(v.imaginary_axis_roots, axis_count(rw));
  // Symmetric quadruple ±1 ± j: the auxiliary polynomial s⁴ + 4 has two RHP roots, none on the axis.
  const Eigen::VectorXd x = ctl::conv(vec({1, 0, 0, 0, 4}), vec({1, 1}));
  const ctl::RouthTable tx = ctl::routh(x);
  EXPECT_TRUE(tx.zero_row);
  EXPECT_EQ(tx.sign_changes, 2);
  EXPECT_EQ(tx.imaginary_axis_roots, 0);
  // s(s² + s + 1): the last row vanishes, the root at the origin is on the axis.
  const ctl::RouthTable o = ctl::routh(vec({1, 1, 1, 0}));
  EXPECT_EQ(o.sign_changes, 0);
  EXPECT_EQ(o.imaginary_axis_roots, 1);
  EXPECT_FALSE(o.stable);
}

TEST(Routh, Exercise5_1_Denominators) {
  // 演習5-1: s³+s²+s+2, s⁴+s³+s²+s+2, s⁵+s⁴+s³+s²+s+2 each have two RHP roots; s²+s+2 is stable.
  for (const Eigen::VectorXd& p : {vec({1, 1, 1, 2}), vec({1, 1, 1, 1, 2}), vec({1, 1, 1, 1, 1, 2})}) {
    const ctl::RouthTable t = ctl::routh(p);
    const Eigen::VectorXcd r = ctl::roots(p);
    EXPECT_EQ(t.sign_changes, 2) << p.transpose();
    EXPECT_EQ(t.sign_changes, rhp_count(r)) << p.transpose();
    EXPECT_EQ(t.imaginary_axis_roots, 0);
    EXPECT_FALSE(t.stable);
  }
  // s⁴ + s³ + s² + s + 2: the s² row is [0 2]: ε replaces the 0, then s¹ = 1 - 2/ε < 0.
  const ctl::RouthTable t4 = ctl::routh(vec({1, 1, 1, 1, 2}));
  EXPECT_TRUE(t4.epsilon_used);
  EXPECT_GT(t4.rows[2][0], 0.0);
  EXPECT_NEAR(t4.rows[2][0], 1e-9 * 2, 1e-20);
  EXPECT_NEAR(t4.rows[3][0], 1 - 2 / t4.epsilon, 1e-6 / t4.epsilon);
  // s⁵ + ... + 2: the s³ row is [0 -1] → ε, s² = 1 + 1/ε > 0, s¹ ≈ -1.
  const ctl::RouthTable t5 = ctl::routh(vec({1, 1, 1, 1, 1, 2}));
  EXPECT_TRUE(t5.epsilon_used);
  EXPECT_GT(t5.rows[3][0], 1e8);
  EXPECT_NEAR(t5.rows[4][0], -1.0, 1e-8);
  EXPECT_TRUE(ctl::routh(vec({1, 1, 2})).stable);
  EXPECT_TRUE(ctl::routh(vec({1, 2})).stable);  // 1/(s+2)
}

TEST(Routh, ZeroFirstElementEpsilonMethod) {
  // s⁴ + s³ + 2s² + 2s + 3: s² row [0 3] → [ε 3]; s¹ = 2 - 3/ε; two RHP roots.
  const Eigen::VectorXd p = vec({1, 1, 2, 2, 3});
  const ctl::RouthTable t = ctl::routh(p);
  EXPECT_TRUE(t.epsilon_used);
  EXPECT_FALSE(t.zero_row);
  EXPECT_EQ(t.rows[2].size(), 2u);
  EXPECT_EQ(t.rows[2][1], 3.0);
  EXPECT_LT(t.rows[3][0], 0.0);
  EXPECT_EQ(t.sign_changes, 2);
  EXPECT_EQ(t.sign_changes, rhp_count(ctl::roots(p)));
  EXPECT_FALSE(t.stable);
  // Nise's s⁵ + 2s⁴ + 2s³ + 4s² + 11s + 10: the s³ row is [0 6]; two RHP roots.
  const Eigen::VectorXd q = vec({1, 2, 2, 4, 11, 10});
  EXPECT_EQ(ctl::routh(q).sign_changes, 2);
  EXPECT_EQ(rhp_count(ctl::roots(q)), 2);
  // Zero in the s^(n-1) row itself: s³ + 0s² + s + 1 → [ε 1].
  const Eigen::VectorXd w = vec({1, 0, 1, 1});
  const ctl::RouthTable tw = ctl::routh(w);
  EXPECT_TRUE(tw.epsilon_used);
  EXPECT_EQ(tw.sign_changes, rhp_count(ctl::roots(w)));
}

TEST(Routh, StableAndTrivialCases) {
  // (s+1)(s+2)(s+3) = s³ + 6s² + 11s + 6: first column 1, 6, 10, 6.
  const ctl::RouthTable t = ctl::routh(vec({1, 6, 11, 6}));
  EXPECT_EQ(t.first_column, (std::vector<double>{1, 6, 10, 6}));
  EXPECT_TRUE(t.stable);
  EXPECT_EQ(t.sign_changes, 0);
  // A negative leading coefficient does not change the verdict: -(s² + s + 1).
  EXPECT_TRUE(ctl::routh(vec({-1, -1, -1})).stable);
  // Leading zeros are dropped.
  EXPECT_EQ(ctl::routh(vec({0, 1, -2})).sign_changes, 1);
  const ctl::RouthTable c = ctl::routh(vec({3}));
  EXPECT_EQ(c.rows.size(), 1u);
  EXPECT_TRUE(c.stable);
}

TEST(Routh, Errors) {
  EXPECT_THROW_MESSAGE(ctl::routh(Eigen::VectorXd()), ctl::DimensionError, "routh: p must not be empty");
  EXPECT_THROW_MESSAGE(ctl::routh(vec({1, kNaN, 1})), ctl::ValueError, "routh: p must be finite");
  EXPECT_THROW_MESSAGE(ctl::routh(vec({0, 0, 0})), ctl::ValueError, "routh: p must not be the zero polynomial");
}

// The computed roots of (s + 1)³(s² + 4): the triple root scatters by about eps^(1/3), the
// clusters give it back as one root of multiplicity 3 to rounding level of its mean.
TEST(Polynomial, ClusterRootsGivesRepeatedRootsBack) {
  const Eigen::VectorXd p = ctl::conv(ctl::poly(Eigen::VectorXcd::Constant(3, -1.0)), vec({1, 0, 4}));
  const Eigen::VectorXcd r = ctl::roots(p);
  const std::vector<ctl::RootCluster> c = ctl::cluster_roots(r);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].multiplicity, 3);
  EXPECT_LT(std::abs(c[0].value - std::complex<double>(-1, 0)), 1e-12);  // the mean, not eps^(1/3)
  EXPECT_GT(c[0].spread, 1e-9);                                          // the members do scatter
  EXPECT_EQ(c[1].multiplicity, 1);                                       // sorted: -2j before +2j
  EXPECT_LT(std::abs(c[1].value - std::complex<double>(0, -2)), 1e-12);
  EXPECT_LT(std::abs(c[2].value - std::complex<double>(0, 2)), 1e-12);
  // A tolerance finer than the scatter keeps the members apart; an empty list has no clusters.
  EXPECT_EQ(ctl::cluster_roots(r, 1e-12).size(), 5u);
  EXPECT_TRUE(ctl::cluster_roots(Eigen::VectorXcd()).empty());
  EXPECT_THROW_MESSAGE(ctl::cluster_roots(r, 0.0), ctl::ValueError, "cluster_roots: tol");
}

}  // namespace
