#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <ctl/ctl.hpp>
#include <limits>
#include <string>

#include "expect_error.hpp"

namespace {

using cd = std::complex<double>;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

using ctl::vec;

using ctl::tf;  // tf({1}, {1, 3, 2}) as in MATLAB (matlab_syntax.hpp)

void expect_coeffs(const Eigen::VectorXd& got, const Eigen::VectorXd& want, double tol) {
  ASSERT_EQ(got.size(), want.size()) << "got " << got.transpose() << ", want " << want.transpose();
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), tol) << "got " << got.transpose() << ", want " << want.transpose();
}

// C(sI - A)⁻¹B + D at s, by an LU solve (3-20), for one input/output pair.
cd frequency_point(const ctl::StateSpace& sys, cd s, int in = 0, int out = 0) {
  const Eigen::Index n = sys.states();
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - sys.A.cast<cd>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(sys.B.col(in).cast<cd>());
  return (sys.C.row(out).cast<cd>() * x)(0) + sys.D(out, in);
}

const cd kPoints[] = {cd(0.3, 0.7), cd(-1.7, 2.1), cd(2.5, -0.4), cd(0.0, 3.0)};

// ------------------------------------------------------------------------------------------
// tf, evaluation, properness

TEST(TransferFunction, TfNormalizes) {
  // (2s + 4)/(2s² + 6s + 4) with a leading zero in num: monic den, no leading zeros.
  const ctl::TransferFunction G = tf({0, 2, 4}, {2, 6, 4});
  EXPECT_EQ(G.num, vec({1, 2}));
  EXPECT_EQ(G.den, vec({1, 3, 2}));
  EXPECT_EQ(G.order(), 2);
  EXPECT_TRUE(G.is_proper());
  EXPECT_TRUE(G.is_strictly_proper());
  EXPECT_EQ(G.Ts, 0.0);
  const ctl::TransferFunction S = tf({1, 0}, {1});  // s (演習6-4): improper, allowed
  EXPECT_FALSE(S.is_proper());
  const ctl::TransferFunction Z = tf({0, 0}, {1, 1});
  EXPECT_EQ(Z.num, vec({0}));
  EXPECT_TRUE(Z.is_strictly_proper());
  const ctl::TransferFunction B = tf({3, 1}, {1, 2});
  EXPECT_TRUE(B.is_proper());
  EXPECT_FALSE(B.is_strictly_proper());
  EXPECT_EQ(ctl::tf(vec({1}), vec({1, -0.5}), 0.1).Ts, 0.1);
}

TEST(TransferFunction, TfErrors) {
  EXPECT_THROW_MESSAGE(ctl::tf(Eigen::VectorXd(), vec({1})), ctl::DimensionError, "tf: num must not be empty");
  EXPECT_THROW_MESSAGE(ctl::tf(vec({1}), Eigen::VectorXd()), ctl::DimensionError, "tf: den must not be empty");
  EXPECT_THROW_MESSAGE(ctl::tf(vec({kNaN}), vec({1})), ctl::ValueError, "tf: num must be finite");
  EXPECT_THROW_MESSAGE(ctl::tf(vec({1}), vec({1, INFINITY})), ctl::ValueError, "tf: den must be finite");
  EXPECT_THROW_MESSAGE(ctl::tf(vec({1}), vec({0, 0})), ctl::ValueError, "tf: den must not be the zero polynomial");
  EXPECT_THROW_MESSAGE(ctl::tf(vec({1}), vec({1, 1}), -0.1), ctl::ValueError, "tf: Ts must be 0");
}

TEST(TransferFunction, MassSpringDamper_3_8) {
  // (3-8): 1/(ms² + cs + k), m = 2, c = 3, k = 5. G(j) = 1/(3 + 3j); G(0) = 1/k.
  const ctl::TransferFunction G = tf({1}, {2, 3, 5});
  const cd g = G(cd(0, 1));
  EXPECT_NEAR(std::abs(g - 1.0 / cd(3, 3)), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(ctl::dcgain(G), 0.2);
  for (cd s : kPoints) EXPECT_NEAR(std::abs(G(s) - 1.0 / (2.0 * s * s + 3.0 * s + 5.0)), 0.0, 1e-15);
}

// ------------------------------------------------------------------------------------------
// Block diagrams (3-11)

TEST(TransferFunction, SeriesAndParallel) {
  const ctl::TransferFunction G1 = tf({1}, {1, 1}), G2 = tf({2}, {1, 3});
  const ctl::TransferFunction S = ctl::series(G1, G2);
  EXPECT_EQ(S.num, vec({2}));
  EXPECT_EQ(S.den, vec({1, 4, 3}));
  const ctl::TransferFunction P = ctl::parallel(tf({1}, {1, 1}), tf({1}, {1, 2}));
  EXPECT_EQ(P.num, vec({2, 3}));
  EXPECT_EQ(P.den, vec({1, 3, 2}));
  // G - G = 0 exactly.
  const ctl::TransferFunction D = ctl::parallel(tf({1, 2}, {1, 3, 7}), tf({-1, -2}, {1, 3, 7}));
  EXPECT_EQ(D.num, vec({0}));
  for (cd s : kPoints) {
    EXPECT_NEAR(std::abs(S(s) - G1(s) * G2(s)), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(P(s) - (1.0 / (s + 1.0) + 1.0 / (s + 2.0))), 0.0, 1e-14);
  }
  EXPECT_THROW_MESSAGE(ctl::series(G1, ctl::tf(vec({1}), vec({1, 1}), 0.1)), ctl::ValueError,
                       "series: the two systems must have the same sample time");
  EXPECT_THROW_MESSAGE(ctl::parallel(ctl::TransferFunction{}, G1), ctl::DimensionError,
                       "parallel: G1.num must not be empty");
  ctl::TransferFunction bad{vec({1}), vec({0}), 0.0};
  EXPECT_THROW_MESSAGE(ctl::series(G1, bad), ctl::ValueError, "series: G2.den must not be the zero polynomial");
}

TEST(TransferFunction, FeedbackClosedLoop_3_11) {
  // (3-11): Y/R = G/(1 + HG), checked pointwise, and the sign = +1 case G/(1 - HG).
  const ctl::TransferFunction G = tf({1, 2}, {1, 3, 5}), H = tf({4}, {1, 6});
  const ctl::TransferFunction Tn = ctl::feedback(G, H), Tp = ctl::feedback(G, H, +1);
  for (cd s : kPoints) {
    EXPECT_NEAR(std::abs(Tn(s) - G(s) / (1.0 + H(s) * G(s))), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(Tp(s) - G(s) / (1.0 - H(s) * G(s))), 0.0, 1e-14);
  }
  // nG·dH / (dG·dH + nG·nH) = (s² + 8s + 12)/(s³ + 9s² + 27s + 38)
  EXPECT_EQ(Tn.num, vec({1, 8, 12}));
  EXPECT_EQ(Tn.den, vec({1, 9, 27, 38}));
  EXPECT_THROW_MESSAGE(ctl::feedback(G, H, 0), ctl::ValueError, "feedback: sign must be -1");
  // Algebraic loop: 1 + H(∞)G(∞) = 1 + (-1)(1) = 0.
  EXPECT_THROW_MESSAGE(ctl::feedback(tf({1, 1}, {1, 2}), tf({-1}, {1})), ctl::ValueError,
                       "feedback: the loop (G, H) is algebraic");
  EXPECT_THROW_MESSAGE(ctl::feedback(tf({1}, {1}), tf({1}, {1}), +1), ctl::ValueError, "feedback: the loop");
  EXPECT_THROW_MESSAGE(ctl::feedback(G, ctl::tf(vec({1}), vec({1}), 0.5)), ctl::ValueError,
                       "feedback: the two systems must have the same sample time");
  EXPECT_THROW_MESSAGE(ctl::feedback(G, ctl::TransferFunction{vec({kNaN}), vec({1}), 0.0}), ctl::ValueError,
                       "feedback: H.num must be finite");
}

TEST(TransferFunction, Example6_1_StabilisingGain) {
  // (6-1)-(6-3): u = r - Ky around 1/(s - 0.5) gives 1/(s - 0.5 + K), pole 0.5 - K.
  const ctl::TransferFunction P = tf({1}, {1, -0.5});
  for (double K : {0.2, 0.5, 1.0, 1.5, 3.0}) {
    const ctl::TransferFunction T = ctl::feedback(P, tf({K}, {1}));
    EXPECT_EQ(T.num, vec({1}));
    ASSERT_EQ(T.den.size(), 2);
    EXPECT_DOUBLE_EQ(T.den(1), -0.5 + K);
    EXPECT_DOUBLE_EQ(ctl::roots(T.den)(0).real(), 0.5 - K);
  }
}

TEST(TransferFunction, Example6_2_SteadyStateError_6_4) {
  // (6-4): E/R = 1 - Y/R = (s - 1.5 + K)/(s - 0.5 + K); final value ((-1.5 + K)/(-0.5 + K))·r.
  const ctl::TransferFunction P = tf({1}, {1, -0.5});
  const double r = 2.0;
  for (double K : {0.8, 1.5, 2.0, 5.0}) {
    const ctl::TransferFunction T = ctl::feedback(P, tf({K}, {1}));
    const ctl::TransferFunction E = ctl::parallel(tf({1}, {1}), ctl::tf(-T.num, T.den));
    expect_coeffs(E.num, vec({1, -1.5 + K}), 1e-15);
    expect_coeffs(E.den, vec({1, -0.5 + K}), 1e-15);
    EXPECT_NEAR(ctl::dcgain(E) * r, (-1.5 + K) / (-0.5 + K) * r, 1e-15);
  }
  // K = 1.5 makes the steady-state error zero: E/R = s/(s + 1).
  const ctl::TransferFunction T15 = ctl::feedback(P, tf({1.5}, {1}));
  const ctl::TransferFunction E15 = ctl::parallel(tf({1}, {1}), ctl::tf(-T15.num, T15.den));
  EXPECT_EQ(E15.num, vec({1, 0}));
  EXPECT_EQ(ctl::dcgain(E15), 0.0);
}

TEST(TransferFunction, Example6_3_PidSteadyStateErrors) {
  // K = 1.5 around 1/(s - 0.5) is the plant 1/(s + 1) of (6-8)-(6-10).
  const ctl::TransferFunction P = ctl::feedback(tf({1}, {1, -0.5}), tf({1.5}, {1}));
  EXPECT_EQ(P.num, vec({1}));
  EXPECT_EQ(P.den, vec({1, 1}));
  const double r = 1.0;
  for (double g : {0.5, 2.0, 10.0}) {
    // E/R = 1/(1 + C·P)
    const ctl::TransferFunction Ep = ctl::feedback(tf({1}, {1}), ctl::series(tf({g}, {1}), P));
    expect_coeffs(Ep.num, vec({1, 1}), 1e-15);  // (s+1)/(s+1+Kp)  (6-8)
    expect_coeffs(Ep.den, vec({1, 1 + g}), 1e-15);
    EXPECT_NEAR(ctl::dcgain(Ep) * r, r / (1 + g), 1e-15);
    const ctl::TransferFunction Ei = ctl::feedback(tf({1}, {1}), ctl::series(tf({g}, {1, 0}), P));
    expect_coeffs(Ei.num, vec({1, 1, 0}), 1e-15);  // s(s+1)/(s²+s+Ki)  (6-9)
    expect_coeffs(Ei.den, vec({1, 1, g}), 1e-15);
    EXPECT_EQ(ctl::dcgain(Ei) * r, 0.0);
    const ctl::TransferFunction Ed = ctl::feedback(tf({1}, {1}), ctl::series(tf({g, 0}, {1}), P));
    expect_coeffs(Ed.num, vec({1 / (1 + g), 1 / (1 + g)}), 1e-15);  // (s+1)/((1+Kd)s+1)  (6-10)
    expect_coeffs(Ed.den, vec({1, 1 / (1 + g)}), 1e-15);
    EXPECT_NEAR(ctl::dcgain(Ed) * r, r, 1e-15);
  }
}

TEST(TransferFunction, Exercise6_3_PidClosedLoop) {
  // 演習6-3: C = Kp + Ki/s + Kd·s (improper) around 1/(s + 1); the loop is proper:
  //   Y/R = (Kd s² + Kp s + Ki) / ((1 + Kd)s² + (1 + Kp)s + Ki).
  const double Kp = 3, Ki = 2, Kd = 0.5;
  const ctl::TransferFunction C =
      ctl::parallel(ctl::parallel(tf({Kp}, {1}), tf({Ki}, {1, 0})), tf({Kd, 0}, {1}));
  EXPECT_FALSE(C.is_proper());
  expect_coeffs(C.num, vec({Kd, Kp, Ki}), 1e-15);
  expect_coeffs(C.den, vec({1, 0}), 0.0);
  const ctl::TransferFunction P = tf({1}, {1, 1});
  const ctl::TransferFunction T = ctl::feedback(ctl::series(C, P), tf({1}, {1}));
  EXPECT_TRUE(T.is_proper());
  EXPECT_FALSE(T.is_strictly_proper());
  expect_coeffs(T.num, vec({Kd, Kp, Ki}) / (1 + Kd), 1e-15);
  expect_coeffs(T.den, vec({1 + Kd, 1 + Kp, Ki}) / (1 + Kd), 1e-15);
  EXPECT_NEAR(ctl::dcgain(T), 1.0, 1e-15);  // integral action: zero steady-state error
}

// ------------------------------------------------------------------------------------------
// minreal, dcgain

TEST(TransferFunction, MinrealCancelsCommonRoots) {
  // 3(s+1)/((s+1)(s+2)) = 3/(s+2)
  const ctl::TransferFunction a = ctl::minreal(tf({3, 3}, {1, 3, 2}));
  expect_coeffs(a.num, vec({3}), 1e-14);
  expect_coeffs(a.den, vec({1, 2}), 1e-14);
  // A complex pair cancels as a pair; the coefficients stay real.
  const Eigen::VectorXd q = vec({1, 2, 5});
  const ctl::TransferFunction b = ctl::minreal(ctl::tf(ctl::conv(q, vec({1, 3})), ctl::conv(q, vec({1, 5, 4}))));
  expect_coeffs(b.num, vec({1, 3}), 1e-12);
  expect_coeffs(b.den, vec({1, 5, 4}), 1e-12);
  // Common roots at 0: s(s+1)/(s(s+2)(s+3)).
  const ctl::TransferFunction c = ctl::minreal(tf({1, 1, 0}, {1, 5, 6, 0}));
  expect_coeffs(c.num, vec({1, 1}), 1e-14);
  expect_coeffs(c.den, vec({1, 5, 6}), 1e-14);
  // Within the tolerance only.
  const ctl::TransferFunction near = tf({1, 1 + 1e-9}, {1, 3, 2});
  EXPECT_EQ(ctl::minreal(near).order(), 1);
  EXPECT_EQ(ctl::minreal(near, 1e-12).order(), 2);
  // Nothing to cancel: unchanged.
  const ctl::TransferFunction d = tf({1, 4}, {1, 3, 2});
  EXPECT_EQ(ctl::minreal(d).num, d.num);
  EXPECT_EQ(ctl::minreal(d).den, d.den);
  // Everything cancels: a constant.
  const ctl::TransferFunction e = ctl::minreal(tf({2, 6, 4}, {1, 3, 2}));
  expect_coeffs(e.num, vec({2}), 1e-14);
  expect_coeffs(e.den, vec({1}), 0.0);
  // One factor of a double pole cancelled: (s+1)/((s+1)²(s+2)) = 1/((s+1)(s+2)). The double root
  // comes out of roots() as a near-conjugate pair; the partner left behind is real.
  const ctl::TransferFunction f = ctl::minreal(tf({1, 1}, {1, 4, 5, 2}));
  expect_coeffs(f.num, vec({1}), 1e-12);
  expect_coeffs(f.den, vec({1, 3, 2}), 1e-7);
  // The zero transfer function is 0/1.
  const ctl::TransferFunction zero = ctl::minreal(tf({0}, {1, 3, 2}));
  expect_coeffs(zero.num, vec({0}), 0.0);
  expect_coeffs(zero.den, vec({1}), 0.0);
  EXPECT_THROW_MESSAGE(ctl::minreal(d, -1.0), ctl::ValueError, "minreal: tol must be finite and >= 0");
  EXPECT_THROW_MESSAGE(ctl::minreal(ctl::TransferFunction{Eigen::VectorXd(), vec({1}), 0}), ctl::DimensionError,
                       "minreal: G.num must not be empty");
}

TEST(TransferFunction, Dcgain) {
  EXPECT_DOUBLE_EQ(ctl::dcgain(tf({2, 6}, {1, 4, 3})), 2.0);
  EXPECT_EQ(ctl::dcgain(tf({1}, {1, 1, 0})), std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(ctl::dcgain(tf({1, 0}, {1, 1, 0})), 1.0);  // s/(s(s+1))
  EXPECT_DOUBLE_EQ(ctl::dcgain(ctl::tf(vec({1}), vec({1, -0.5}), 0.1)), 2.0);  // G(z = 1)
  EXPECT_DOUBLE_EQ(ctl::dcgain(ctl::tf(vec({1, -1}), vec({1, -1.5, 0.5}), 0.1)), 2.0);  // (z-1)/((z-1)(z-0.5))
  EXPECT_THROW_MESSAGE(ctl::dcgain(ctl::TransferFunction{vec({1}), vec({0, 0}), 0}), ctl::ValueError,
                       "dcgain: G.den must not be the zero polynomial");
}

// ------------------------------------------------------------------------------------------
// residue and the inverse Laplace transform (演習3-2)

// Σ rᵢ/(s - pᵢ)^kᵢ + direct(s)
cd reconstruct(const ctl::Residue& r, cd s) {
  cd v = r.direct.size() > 0 ? ctl::polyval(r.direct, s) : cd(0.0);
  for (Eigen::Index i = 0; i < r.poles.size(); ++i) v += r.residues(i) / std::pow(s - r.poles(i), r.powers[static_cast<size_t>(i)]);
  return v;
}

// The residue of power k at the pole nearest p.
cd residue_at(const ctl::Residue& r, cd p, int k) {
  for (Eigen::Index i = 0; i < r.poles.size(); ++i)
    if (std::abs(r.poles(i) - p) < 1e-6 && r.powers[static_cast<size_t>(i)] == k) return r.residues(i);
  ADD_FAILURE() << "no term of power " << k << " at " << p;
  return cd(kNaN);
}

TEST(Residue, SimplePolesAndDirectTerm) {
  // (s + 2)/((s + 1)(s + 3)) = 0.5/(s + 1) + 0.5/(s + 3)
  const ctl::Residue r = ctl::residue(vec({1, 2}), vec({1, 4, 3}));
  ASSERT_EQ(r.poles.size(), 2);
  EXPECT_EQ(r.direct.size(), 0);
  EXPECT_NEAR(std::abs(residue_at(r, -1, 1) - 0.5), 0, 1e-14);
  EXPECT_NEAR(std::abs(residue_at(r, -3, 1) - 0.5), 0, 1e-14);
  // (s² + 3s + 1)/(s + 1) = s + 2 - 1/(s + 1)
  const ctl::Residue d = ctl::residue(vec({1, 3, 1}), vec({1, 1}));
  expect_coeffs(d.direct, vec({1, 2}), 1e-15);
  EXPECT_NEAR(std::abs(residue_at(d, -1, 1) + 1.0), 0, 1e-15);
  // Unnormalized den: 2/(2s + 4) = 1/(s + 2).
  EXPECT_NEAR(std::abs(residue_at(ctl::residue(vec({2}), vec({2, 4})), -2, 1) - 1.0), 0, 1e-15);
}

TEST(Residue, RepeatedPoles) {
  // 1/(s + 1)²: r₂ = 1, r₁ = 0.
  const ctl::Residue a = ctl::residue(vec({1}), vec({1, 2, 1}));
  ASSERT_EQ(a.poles.size(), 2);
  EXPECT_NEAR(std::abs(a.poles(0) + 1.0), 0, 1e-15);
  EXPECT_EQ(a.poles(0).imag(), 0.0);  // a real pole is reported exactly real
  EXPECT_EQ(a.powers, (std::vector<int>{1, 2}));
  EXPECT_NEAR(std::abs(residue_at(a, -1, 2) - 1.0), 0, 1e-14);
  EXPECT_NEAR(std::abs(residue_at(a, -1, 1)), 0, 1e-14);
  // 1/(s + 1)³: r₃ = 1, r₂ = r₁ = 0 (the computed triple root scatters by ~1e-5; the cluster mean does not).
  const ctl::Residue b = ctl::residue(vec({1}), vec({1, 3, 3, 1}));
  ASSERT_EQ(b.poles.size(), 3);
  EXPECT_NEAR(std::abs(b.poles(0) + 1.0), 0, 1e-14);
  EXPECT_NEAR(std::abs(residue_at(b, -1, 3) - 1.0), 0, 1e-13);
  EXPECT_NEAR(std::abs(residue_at(b, -1, 2)), 0, 1e-13);
  EXPECT_NEAR(std::abs(residue_at(b, -1, 1)), 0, 1e-13);
  // (s + 2)/(s(s + 1)²) = 2/s - 2/(s + 1) - 1/(s + 1)²  (derivative formula by hand).
  const ctl::Residue c = ctl::residue(vec({1, 2}), vec({1, 2, 1, 0}));
  ASSERT_EQ(c.poles.size(), 3);
  EXPECT_NEAR(std::abs(residue_at(c, 0, 1) - 2.0), 0, 1e-13);
  EXPECT_NEAR(std::abs(residue_at(c, -1, 1) + 2.0), 0, 1e-13);
  EXPECT_NEAR(std::abs(residue_at(c, -1, 2) + 1.0), 0, 1e-13);
  // 1/(s² + 1)²: at j, r₂ = 1/(2j)² = -1/4 and r₁ = -2/(2j)³ = -j/4; conjugates at -j.
  const ctl::Residue e = ctl::residue(vec({1}), vec({1, 0, 2, 0, 1}));
  ASSERT_EQ(e.poles.size(), 4);
  EXPECT_NEAR(std::abs(residue_at(e, cd(0, 1), 2) - cd(-0.25, 0)), 0, 1e-10);
  EXPECT_NEAR(std::abs(residue_at(e, cd(0, 1), 1) - cd(0, -0.25)), 0, 1e-10);
  EXPECT_NEAR(std::abs(residue_at(e, cd(0, -1), 1) - cd(0, 0.25)), 0, 1e-10);
  // Triple pole next to a simple one, with a direct term: reconstruction at points.
  const Eigen::VectorXd den = ctl::conv(ctl::conv(ctl::conv(vec({1, 2}), vec({1, 2})), vec({1, 2})), vec({1, -1}));
  const Eigen::VectorXd num = vec({3, 0, 1, -2, 5});
  const ctl::Residue f = ctl::residue(num, den);
  expect_coeffs(f.direct, vec({3}), 1e-14);
  for (cd s : kPoints) {
    const cd g = ctl::polyval(num, s) / ctl::polyval(den, s);
    EXPECT_NEAR(std::abs(reconstruct(f, s) - g), 0, 1e-11 * std::abs(g));
  }
}

TEST(Residue, Errors) {
  EXPECT_THROW_MESSAGE(ctl::residue(Eigen::VectorXd(), vec({1})), ctl::DimensionError,
                       "residue: num must not be empty");
  EXPECT_THROW_MESSAGE(ctl::residue(vec({1}), vec({0})), ctl::ValueError,
                       "residue: den must not be the zero polynomial");
  EXPECT_THROW_MESSAGE(ctl::residue(vec({1}), vec({1, kNaN})), ctl::ValueError, "residue: den must be finite");
}

TEST(InverseLaplace, Exercise3_2) {
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(41, 0.0, 8.0);
  auto inv = [&](std::initializer_list<double> num, std::initializer_list<double> den) {
    return ctl::impulse_from_residues(ctl::residue(vec(num), vec(den)), t);
  };
  // 1/s → 1
  EXPECT_LT((inv({1}, {1, 0}) - Eigen::VectorXd::Ones(t.size())).cwiseAbs().maxCoeff(), 1e-15);
  // K/(s + T) → K e^{-Tt}
  const double K = 2.5, T = 0.7;
  EXPECT_LT((inv({K}, {1, T}) - K * (-T * t.array()).exp().matrix()).cwiseAbs().maxCoeff(), 1e-14);
  // w/(s² + w²) → sin wt  (the lecture prints w/(s + w²): see ERRATA.md)
  const double w = 3.0;
  EXPECT_LT((inv({w}, {1, 0, w * w}) - (w * t.array()).sin().matrix()).cwiseAbs().maxCoeff(), 1e-13);
  // 1/(s² + s + 1) → (2/√3) e^{-t/2} sin(√3 t/2)
  const Eigen::VectorXd g4 =
      (2 / std::sqrt(3.0) * (-t.array() / 2).exp() * (std::sqrt(3.0) / 2 * t.array()).sin()).matrix();
  EXPECT_LT((inv({1}, {1, 1, 1}) - g4).cwiseAbs().maxCoeff(), 1e-14);
  // Repeated poles: 1/(s+1)² → t e^{-t}; 1/(s+1)³ → t² e^{-t}/2; (s+2)/(s(s+1)²) → 2 - 2e^{-t} - t e^{-t}.
  const Eigen::ArrayXd e = (-t.array()).exp();
  EXPECT_LT((inv({1}, {1, 2, 1}) - (t.array() * e).matrix()).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((inv({1}, {1, 3, 3, 1}) - (t.array().square() * e / 2).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((inv({1, 2}, {1, 2, 1, 0}) - (2 - 2 * e - t.array() * e).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  // 1 (the first item of 演習3-2) is the Dirac impulse δ(t): not a function, rejected.
  EXPECT_THROW_MESSAGE(inv({1}, {1}), ctl::ValueError, "impulse_from_residues: r.direct must be empty or zero");
}

TEST(InverseLaplace, Errors) {
  ctl::Residue r = ctl::residue(vec({1}), vec({1, 1}));
  EXPECT_THROW_MESSAGE(ctl::impulse_from_residues(r, vec({-1.0, 0.0})), ctl::ValueError,
                       "impulse_from_residues: t must be >= 0");
  EXPECT_THROW_MESSAGE(ctl::impulse_from_residues(r, vec({kNaN})), ctl::ValueError,
                       "impulse_from_residues: t must be finite");
  ctl::Residue bad = r;
  bad.powers.push_back(1);
  EXPECT_THROW_MESSAGE(ctl::impulse_from_residues(bad, vec({0.0})), ctl::DimensionError,
                       "impulse_from_residues: r.residues, r.poles and r.powers");
  bad = r;
  bad.powers[0] = 0;
  EXPECT_THROW_MESSAGE(ctl::impulse_from_residues(bad, vec({0.0})), ctl::ValueError,
                       "impulse_from_residues: r.powers must be >= 1");
}

// ------------------------------------------------------------------------------------------
// tf2ss (7-7), (3-17) and ss2tf (3-20)

TEST(Realisation, Tf2ssCanonicalFormOf_3_12) {
  // (3-12) c/(s² + as + b): A = [0 1; -b -a], B = [0; 1], C = [c 0] (the lecture's (3-17) puts c
  // into B instead; both realize the same G).
  const double a = 3, b = 2, c = 5;
  const ctl::StateSpace sys = ctl::tf2ss(tf({c}, {1, a, b}));
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -b, -a;
  B << 0, 1;
  C << c, 0;
  EXPECT_EQ(sys.A, A);
  EXPECT_EQ(sys.B, B);
  EXPECT_EQ(sys.C, C);
  EXPECT_EQ(sys.D, Eigen::MatrixXd::Zero(1, 1));
}

TEST(Realisation, Exercise3_3_StateEquations) {
  // 1) 1/(s³ + s² + s + 2)
  const ctl::TransferFunction G1 = tf({1}, {1, 1, 1, 2});
  const ctl::StateSpace s1 = ctl::tf2ss(G1);
  Eigen::MatrixXd A1(3, 3);
  A1 << 0, 1, 0, 0, 0, 1, -2, -1, -1;
  EXPECT_EQ(s1.A, A1);
  EXPECT_EQ(s1.B, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(s1.C, Eigen::RowVector3d(1, 0, 0));
  // 2) (s + 1)/(s² + s + 1)
  const ctl::TransferFunction G2 = tf({1, 1}, {1, 1, 1});
  const ctl::StateSpace s2 = ctl::tf2ss(G2);
  Eigen::MatrixXd A2(2, 2);
  A2 << 0, 1, -1, -1;
  EXPECT_EQ(s2.A, A2);
  EXPECT_EQ(s2.C, Eigen::RowVector2d(1, 1));
  for (cd s : kPoints) {
    EXPECT_NEAR(std::abs(frequency_point(s1, s) - G1(s)), 0, 1e-14);
    EXPECT_NEAR(std::abs(frequency_point(s2, s) - G2(s)), 0, 1e-14);
  }
  // Round trips.
  for (const ctl::TransferFunction& G : {G1, G2}) {
    const ctl::TransferFunction back = ctl::ss2tf(ctl::tf2ss(G));
    expect_coeffs(back.num, G.num, 1e-14);
    expect_coeffs(back.den, G.den, 1e-14);
  }
}

TEST(Realisation, Tf2ssBiproperAndStatic) {
  // (2s + 3)/(s + 1) = 2 + 1/(s + 1): D = 2, C = b - d·a = 3 - 2 = 1.
  const ctl::StateSpace s = ctl::tf2ss(tf({2, 3}, {1, 1}));
  EXPECT_EQ(s.A, Eigen::MatrixXd::Constant(1, 1, -1));
  EXPECT_EQ(s.C, Eigen::MatrixXd::Constant(1, 1, 1));
  EXPECT_EQ(s.D, Eigen::MatrixXd::Constant(1, 1, 2));
  // A static gain has no states.
  const ctl::StateSpace g = ctl::tf2ss(tf({5}, {2}));
  EXPECT_EQ(g.states(), 0);
  EXPECT_EQ(g.D(0, 0), 2.5);
  EXPECT_EQ(ctl::tf2ss(ctl::tf(vec({1}), vec({1, 0.5}), 0.2)).Ts, 0.2);
  EXPECT_THROW_MESSAGE(ctl::tf2ss(tf({1, 0, 0}, {1, 1})), ctl::ValueError, "tf2ss: G must be proper");
  EXPECT_THROW_MESSAGE(ctl::tf2ss(ctl::TransferFunction{vec({1}), vec({0}), 0}), ctl::ValueError,
                       "tf2ss: G.den must not be the zero polynomial");
}

TEST(Realisation, Exercise3_4_Ss2tfOfLecture_3_17) {
  // 演習3-4: C(sI - A)⁻¹B of (3-17) gives back c/(s² + as + b) (3-12).
  const double a = 1.5, b = 4, c = 2;
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -b, -a;
  B << 0, c;
  C << 1, 0;
  const ctl::TransferFunction G = ctl::ss2tf(ctl::ss(A, B, C, Eigen::MatrixXd::Zero(1, 1)));
  expect_coeffs(G.num, vec({c}), 1e-14);  // the numerically-zero s coefficient is trimmed
  expect_coeffs(G.den, vec({1, a, b}), 1e-14);
}

TEST(Realisation, Ss2tfMimoPicksOneChannel) {
  Eigen::MatrixXd A(3, 3), B(3, 2), C(2, 3), D(2, 2);
  A << -1, 2, 0, 0, -3, 1, 1, 0, -2;
  B << 1, 0, 0, 2, 1, -1;
  C << 1, 1, 0, 0, -1, 3;
  D << 0, 0.5, -2, 0;
  const ctl::StateSpace sys = ctl::ss(A, B, C, D);
  for (int i = 0; i < 2; ++i)
    for (int o = 0; o < 2; ++o) {
      const ctl::TransferFunction G = ctl::ss2tf(sys, i, o);
      EXPECT_EQ(G.order(), 3);
      for (cd s : kPoints)
        EXPECT_NEAR(std::abs(G(s) - frequency_point(sys, s, i, o)), 0, 1e-12 * (1 + std::abs(G(s))))
            << "input " << i << " output " << o << " s " << s;
    }
  // B = 0: G = D exactly (num = d·det(sI - A)).
  const ctl::TransferFunction Z = ctl::ss2tf(ctl::ss(A, Eigen::MatrixXd::Zero(3, 1), C.topRows(1), Eigen::MatrixXd::Zero(1, 1)));
  EXPECT_EQ(Z.num, vec({0}));
  EXPECT_THROW_MESSAGE(ctl::ss2tf(sys, 2, 0), ctl::DimensionError, "ss2tf: input must be in [0, 2) (got 2)");
  EXPECT_THROW_MESSAGE(ctl::ss2tf(sys, 0, -1), ctl::DimensionError, "ss2tf: output must be in [0, 2) (got -1)");
  ctl::StateSpace bad = sys;
  bad.B = Eigen::MatrixXd::Ones(2, 2);
  EXPECT_THROW_MESSAGE(ctl::ss2tf(bad), ctl::DimensionError, "ss2tf: sys.B must have 3 rows");
  bad = sys;
  bad.A(0, 0) = kNaN;
  EXPECT_THROW_MESSAGE(ctl::ss2tf(bad), ctl::ValueError, "ss2tf: sys.A must be finite");
  bad = sys;
  bad.A = Eigen::MatrixXd(0, 0);
  EXPECT_THROW_MESSAGE(ctl::ss2tf(bad), ctl::DimensionError, "ss2tf: sys.B must have 0 rows");
}

TEST(Realisation, Ss2tfBadlyScaledInput) {
  // A tiny B (units: a micro-actuator) must not lose the numerator to the rank-one difference.
  const ctl::TransferFunction G = tf({1e-9, 3e-9}, {1, 4, 7, 2});
  const ctl::TransferFunction back = ctl::ss2tf(ctl::tf2ss(G));
  expect_coeffs(back.num / 1e-9, G.num / 1e-9, 1e-12);
  expect_coeffs(back.den, G.den, 1e-13);
}

}  // namespace
