// Unit tests of the state-space block diagrams (interconnect.hpp): closed forms (1/(s+1) in unit
// feedback, static gains), the identity of the two routes (ss2tf of the interconnected model
// against series/parallel/feedback of the transfer functions), the frequency responses of random
// MIMO interconnections against the algebra of their parts' frequency responses at random points
// (fixed seeds), connect against feedback/series, the operators, and every error path.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <random>
#include <vector>

#include "ctl/errors.hpp"
#include "ctl/interconnect.hpp"
#include "ctl/matlab_syntax.hpp"
#include "ctl/model_frequency.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using ctl_test::m1;
using ctl_test::randn;
using cd = std::complex<double>;

// A random model whose poles lie in Re s <= -0.5, so that no point of the axis is near a pole.
ctl::StateSpace random_model(Eigen::Index n, Eigen::Index m, Eigen::Index p, std::mt19937& gen, double Ts = 0.0) {
  MatrixXd A = randn(n, n, gen);
  A -= (A.eigenvalues().real().maxCoeff() + 0.5) * MatrixXd::Identity(n, n);
  return ctl::ss(A, randn(n, m, gen), randn(p, n, gen), randn(p, m, gen), Ts);
}

// G(jω) of a model at one frequency.
MatrixXcd response_at(const ctl::StateSpace& sys, double w) {
  return ctl::freqresp(sys, Eigen::VectorXd::Constant(1, w)).front();
}

// ‖X - ref‖ / max(1, ‖ref‖).
double mismatch(const MatrixXcd& X, const MatrixXcd& ref) { return (X - ref).norm() / std::max(1.0, ref.norm()); }

// Random frequencies (fixed seed), log-uniform over 1e-2 .. 1e2 rad/s.
std::vector<double> random_frequencies(std::mt19937& gen, int count) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<double> w;
  for (int k = 0; k < count; ++k) w.push_back(std::pow(10.0, u(gen)));
  return w;
}

void expect_same_tf(const ctl::TransferFunction& got, const ctl::TransferFunction& want, double tol) {
  ASSERT_EQ(got.den.size(), want.den.size());
  ASSERT_LE(got.num.size(), want.den.size());
  Eigen::VectorXd gn = Eigen::VectorXd::Zero(want.den.size()), wn = gn;
  gn.tail(got.num.size()) = got.num;
  wn.tail(want.num.size()) = want.num;
  EXPECT_LE((got.den - want.den).norm(), tol * want.den.norm()) << got.den.transpose() << " vs " << want.den.transpose();
  EXPECT_LE((gn - wn).norm(), tol * std::max(1.0, wn.norm())) << gn.transpose() << " vs " << wn.transpose();
}

// ------------------------------------------------------------------------ closed forms -----------

TEST(Feedback, UnitFeedbackOfFirstOrderLagIsClosedForm) {
  // 1/(s+1) with u = r - y: 1/(s+2), realized as x' = -2x + r, y = x (exactly).
  const ctl::StateSpace sys = ctl::ss(m1(-1), m1(1), m1(1), m1(0));
  const ctl::StateSpace cl = ctl::feedback(sys);
  EXPECT_EQ(cl.A, m1(-2));
  EXPECT_EQ(cl.B, m1(1));
  EXPECT_EQ(cl.C, m1(1));
  EXPECT_EQ(cl.D, m1(0));
  // Positive feedback: 1/(s+1-1) = 1/s.
  EXPECT_EQ(ctl::feedback(sys, m1(1), +1).A, m1(0));
}

TEST(Feedback, StaticGainsInTheLoopAreTheMatrixFormula) {
  // D1 in the forward path, D2 in the feedback path: y = (I + D1·D2)⁻¹·D1·u.
  std::mt19937 gen(11);
  const MatrixXd D1 = randn(2, 3, gen), D2 = randn(3, 2, gen);
  const ctl::StateSpace cl = ctl::feedback(ctl::ss(MatrixXd(0, 0), MatrixXd(0, 0), MatrixXd(0, 0), D1),
                                           ctl::ss(MatrixXd(0, 0), MatrixXd(0, 0), MatrixXd(0, 0), D2));
  EXPECT_EQ(cl.states(), 0);
  const MatrixXd want = (MatrixXd::Identity(2, 2) + D1 * D2).partialPivLu().solve(D1);
  EXPECT_LE((cl.D - want).norm(), 1e-14 * want.norm());
}

TEST(Feedback, IllPosedAlgebraicLoopThrows) {
  const ctl::StateSpace one = ctl::ss(MatrixXd(0, 0), MatrixXd(0, 0), MatrixXd(0, 0), m1(1));
  EXPECT_THROW_MESSAGE(ctl::feedback(one, -one), ctl::ValueError, "feedback:", "ill-posed", "I + D1·D2");
  EXPECT_THROW_MESSAGE(ctl::feedback(one, one, +1), ctl::ValueError, "feedback:", "ill-posed", "I - D1·D2");
  // A dynamic model with the same direct feedthrough is just as ill-posed.
  const ctl::StateSpace biproper = ctl::ss(m1(-1), m1(1), m1(1), m1(1));
  EXPECT_THROW_MESSAGE(ctl::feedback(biproper, m1(-1)), ctl::ValueError, "ill-posed");
  EXPECT_THROW_MESSAGE(ctl::feedback(biproper, biproper, 0), ctl::ValueError, "feedback: sign");
}

// ---------------------------------------------------------- the two routes: ss and tf --------

TEST(Feedback, Ss2tfOfStateSpaceLoopEqualsFeedbackOfTransferFunctions) {
  const ctl::TransferFunction G = ctl::tf({1, 2}, {1, 3, 2, 1}), H = ctl::tf({3}, {1, 4});
  const ctl::TransferFunction Gb = ctl::tf({2, 1, 5}, {1, 2, 3}), Hb = ctl::tf({0.25, 1}, {1, 1});  // biproper, 1 ± Hb(∞)Gb(∞) ≠ 0
  for (int sign : {-1, 1}) {
    expect_same_tf(ctl::ss2tf(ctl::feedback(ctl::tf2ss(G), ctl::tf2ss(H), sign)), ctl::feedback(G, H, sign), 1e-11);
    expect_same_tf(ctl::ss2tf(ctl::feedback(ctl::tf2ss(Gb), ctl::tf2ss(Hb), sign)), ctl::feedback(Gb, Hb, sign), 1e-11);
  }
  expect_same_tf(ctl::ss2tf(ctl::feedback(ctl::tf2ss(G))), ctl::feedback(G), 1e-12);
}

TEST(SeriesParallel, Ss2tfEqualsProductAndSumOfTransferFunctions) {
  const ctl::TransferFunction G1 = ctl::tf({1, 2}, {1, 3, 2, 1}), G2 = ctl::tf({2, 1, 5}, {1, 2, 3});
  const ctl::StateSpace s1 = ctl::tf2ss(G1), s2 = ctl::tf2ss(G2);
  expect_same_tf(ctl::ss2tf(ctl::series(s1, s2)), ctl::series(G1, G2), 1e-12);
  expect_same_tf(ctl::ss2tf(ctl::parallel(s1, s2)), ctl::parallel(G1, G2), 1e-12);
  expect_same_tf(ctl::ss2tf(s2 * s1), G2 * G1, 1e-12);
  expect_same_tf(ctl::ss2tf(s1 + s2), G1 + G2, 1e-12);
  expect_same_tf(ctl::ss2tf(s1 - s2), G1 - G2, 1e-12);
  expect_same_tf(ctl::ss2tf(3.0 * s1 - 2.0), 3.0 * G1 - 2.0, 1e-12);
}

// ------------------------------------------- random MIMO: frequency-response algebra --------

TEST(Interconnect, FrequencyResponsesObeyTheBlockAlgebraAtRandomPoints) {
  std::mt19937 gen(2027);
  for (int trial = 0; trial < 5; ++trial) {
    const ctl::StateSpace P = random_model(4, 3, 2, gen), K = random_model(3, 2, 3, gen);  // P: 3 in, 2 out
    const ctl::StateSpace Q = random_model(2, 3, 2, gen), R = random_model(3, 2, 4, gen);
    for (double w : random_frequencies(gen, 4)) {
      const MatrixXcd gP = response_at(P, w), gK = response_at(K, w), gQ = response_at(Q, w), gR = response_at(R, w);
      const MatrixXcd I2 = MatrixXcd::Identity(2, 2);
      // feedback: y = (I - sign·P·K)⁻¹·P·u
      EXPECT_LE(mismatch(response_at(ctl::feedback(P, K), w), (I2 + gP * gK).partialPivLu().solve(gP)), 1e-9);
      EXPECT_LE(mismatch(response_at(ctl::feedback(P, K, +1), w), (I2 - gP * gK).partialPivLu().solve(gP)), 1e-9);
      EXPECT_LE(mismatch(response_at(ctl::series(P, R), w), gR * gP), 1e-9);  // R after P
      EXPECT_LE(mismatch(response_at(R * P, w), gR * gP), 1e-9);
      EXPECT_LE(mismatch(response_at(ctl::parallel(P, Q), w), gP + gQ), 1e-9);
      EXPECT_LE(mismatch(response_at(P - Q, w), gP - gQ), 1e-9);
      EXPECT_LE(mismatch(response_at(-P, w), -gP), 1e-12);
      MatrixXcd blocks = MatrixXcd::Zero(4, 6);
      blocks.topLeftCorner(2, 3) = gP;
      blocks.bottomRightCorner(2, 3) = gQ;
      EXPECT_LE(mismatch(response_at(ctl::append(P, Q), w), blocks), 1e-12);
      EXPECT_LE(mismatch(response_at(ctl::append({P, Q, K}), w).topLeftCorner(4, 6), blocks), 1e-12);
    }
  }
}

TEST(Interconnect, MimoSizesAndStateOrder) {
  std::mt19937 gen(5);
  const ctl::StateSpace P = random_model(4, 3, 2, gen), K = random_model(5, 2, 3, gen);
  const ctl::StateSpace cl = ctl::feedback(P, K);
  EXPECT_EQ(cl.states(), 9);
  EXPECT_EQ(cl.inputs(), 3);
  EXPECT_EQ(cl.outputs(), 2);
  const ctl::StateSpace s = ctl::series(P, K);
  EXPECT_EQ(s.states(), 9);
  EXPECT_EQ(s.inputs(), 3);
  EXPECT_EQ(s.outputs(), 3);
  // States of sys1 first: the top-left block of A is A1 and sys2 does not drive it.
  EXPECT_EQ(MatrixXd(s.A.topLeftCorner(4, 4)), P.A);
  EXPECT_EQ(MatrixXd(s.A.topRightCorner(4, 5)), MatrixXd::Zero(4, 5));
  EXPECT_EQ(ctl::append(P, K).inputs(), 5);
  EXPECT_THROW_MESSAGE(ctl::series(P, P), ctl::DimensionError, "series: sys2 must have as many inputs as sys1 has outputs");
  EXPECT_THROW_MESSAGE(ctl::parallel(P, K), ctl::DimensionError, "parallel: sys2 must have as many inputs");
  EXPECT_THROW_MESSAGE(ctl::feedback(P, P), ctl::DimensionError, "feedback: sys2 must have as many inputs");
  EXPECT_THROW_MESSAGE(ctl::feedback(P), ctl::DimensionError, "feedback: sys must be square");
}

TEST(Interconnect, SampleTimesMustAgree) {
  std::mt19937 gen(9);
  const ctl::StateSpace c = random_model(2, 1, 1, gen), d = random_model(2, 1, 1, gen, 0.1);
  EXPECT_THROW_MESSAGE(ctl::series(c, d), ctl::ValueError, "series: the two systems must have the same sample time");
  EXPECT_THROW_MESSAGE(ctl::parallel(c, d), ctl::ValueError, "parallel:", "sample time");
  EXPECT_THROW_MESSAGE(ctl::feedback(c, d), ctl::ValueError, "feedback:", "sample time");
  EXPECT_THROW_MESSAGE(ctl::append(c, d), ctl::ValueError, "append:", "sample time");
  EXPECT_THROW_MESSAGE(c * d, ctl::ValueError, "series:", "sample time");
  // A gain matrix joins a discrete model in the model's sample time.
  EXPECT_EQ(ctl::feedback(d, m1(2)).Ts, 0.1);
  EXPECT_EQ((d * 2.0).Ts, 0.1);
  EXPECT_EQ(ctl::feedback(d, d).Ts, 0.1);
}

// ------------------------------------------------------------------------------- connect -----

TEST(Connect, LoopOfTwoBlocksEqualsFeedbackOfTheirSeries) {
  // Blocks 1 (G1) and 2 (G2); u1 = r - y2, u2 = y1; external input r at 1, output y2.
  const ctl::TransferFunction G1 = ctl::tf({1, 2}, {1, 3, 2, 1}), G2 = ctl::tf({2, 1, 5}, {1, 2, 3});
  const ctl::StateSpace blocks = ctl::append(ctl::tf2ss(G1), ctl::tf2ss(G2));
  const ctl::StateSpace cl = ctl::connect(blocks, {{1, -2}, {2, 1}}, {1}, {2});
  expect_same_tf(ctl::ss2tf(cl), ctl::feedback(G2 * G1), 1e-11);
  // Two outputs and a zero-padded row, MATLAB's matrix Q = [1 -2 0; 2 1 0].
  const ctl::StateSpace both = ctl::connect(blocks, {{1, -2, 0}, {2, 1, 0}}, {1}, {1, 2});
  const ctl::StateSpace ref = ctl::feedback(ctl::series(ctl::tf2ss(G1), ctl::tf2ss(G2)));
  std::mt19937 gen(3);
  for (double w : random_frequencies(gen, 5)) {
    const MatrixXcd g = response_at(both, w);
    EXPECT_LE(std::abs(g(1, 0) - response_at(ref, w)(0, 0)), 1e-10 * std::max(1.0, std::abs(g(1, 0))));
    EXPECT_LE(std::abs(g(0, 0) - ctl::freqresp(ctl::feedback(G1, G2), Eigen::VectorXd::Constant(1, w))(0)), 1e-10);
  }
  EXPECT_THROW_MESSAGE(ctl::connect(blocks, {{3, 1}}, {1}, {2}), ctl::DimensionError, "connect: Q input index 3");
  EXPECT_THROW_MESSAGE(ctl::connect(blocks, {{1, -3}}, {1}, {2}), ctl::DimensionError, "connect: Q output index -3");
  EXPECT_THROW_MESSAGE(ctl::connect(blocks, {{1, 2}, {1, -2}}, {1}, {2}), ctl::ValueError, "connect: Q has two rows");
  EXPECT_THROW_MESSAGE(ctl::connect(blocks, {{1, 2}}, {0}, {2}), ctl::DimensionError, "connect: inputs");
  EXPECT_THROW_MESSAGE(ctl::connect(blocks, {{1, 2}}, {1}, {5}), ctl::DimensionError, "connect: outputs index 5");
}

// ----------------------------------------------------------------------------- operators -----

TEST(Operators, GainsOnEitherSideAndDifferenceOfAModelWithItself) {
  std::mt19937 gen(17);
  const ctl::StateSpace P = random_model(3, 2, 3, gen);
  const MatrixXd Kin = randn(2, 2, gen), Kout = randn(3, 3, gen), Kadd = randn(3, 2, gen);
  for (double w : random_frequencies(gen, 4)) {
    const MatrixXcd g = response_at(P, w);
    EXPECT_LE(mismatch(response_at(P * Kin, w), g * Kin), 1e-12);
    EXPECT_LE(mismatch(response_at(Kout * P, w), Kout * g), 1e-12);
    EXPECT_LE(mismatch(response_at(P + Kadd, w), g + Kadd.cast<cd>()), 1e-12);
    EXPECT_LE(mismatch(response_at(Kadd - P, w), Kadd.cast<cd>() - g), 1e-12);
    EXPECT_LE(mismatch(response_at(2.5 * P, w), 2.5 * g), 1e-12);
    EXPECT_LE(mismatch(response_at(P * 2.5, w), 2.5 * g), 1e-12);
    EXPECT_LE(mismatch(response_at(P + 1.5, w), g + MatrixXcd::Constant(3, 2, 1.5)), 1e-12);
    EXPECT_LE(mismatch(response_at(1.5 - P, w), MatrixXcd::Constant(3, 2, 1.5) - g), 1e-12);
    EXPECT_LE(mismatch(response_at(P - P, w), MatrixXcd::Zero(3, 2)), 1e-12);
  }
  EXPECT_THROW_MESSAGE(P * Kout, ctl::DimensionError, "series");
}

}  // namespace
