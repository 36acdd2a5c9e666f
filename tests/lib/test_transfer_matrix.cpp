// Unit tests of the MIMO frequency functions (transfer_matrix.hpp, model_frequency.hpp):
// freqresp of a model (Hessenberg route) against C(jωI - A)⁻¹B + D by a dense LU solve at random
// points (fixed seeds, continuous and discrete), the transfer-function matrix's entries against the
// per-channel ss2tf and its frequency response against the model's, dcgain against closed forms
// (with an integrator seen by one channel only), bode and margin of a model against closed forms.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <random>

#include "ctl/errors.hpp"
#include "ctl/matlab_syntax.hpp"
#include "ctl/model_frequency.hpp"
#include "ctl/response.hpp"
#include "ctl/transfer_matrix.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using ctl_test::m1;
using ctl_test::randn;
using cd = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// C(sI - A)⁻¹B + D by a dense LU solve (the independent route).
MatrixXcd direct(const ctl::StateSpace& sys, cd s) {
  const Eigen::Index n = sys.states();
  const MatrixXcd M = s * MatrixXcd::Identity(n, n) - sys.A.cast<cd>();
  return sys.C.cast<cd>() * M.partialPivLu().solve(sys.B.cast<cd>()) + sys.D.cast<cd>();
}

VectorXd random_frequencies(std::mt19937& gen, int count, double hi) {
  std::uniform_real_distribution<double> u(-2.0, std::log10(hi));
  VectorXd w(count);
  for (int k = 0; k < count; ++k) w(k) = std::pow(10.0, u(gen));
  return w;
}

// A random model with its poles in Re s <= -0.1 (so no point of the axis is near a pole).
ctl::StateSpace random_stable(Eigen::Index n, Eigen::Index m, Eigen::Index p, std::mt19937& gen) {
  MatrixXd A = randn(n, n, gen);
  const double shift = A.eigenvalues().real().maxCoeff() + 0.1;
  A -= shift * MatrixXd::Identity(n, n);
  return ctl::ss(A, randn(n, m, gen), randn(p, n, gen), randn(p, m, gen));
}

TEST(FreqrespModel, EqualsDenseSolveAtRandomPoints) {
  std::mt19937 gen(42);
  for (int trial = 0; trial < 5; ++trial) {
    const ctl::StateSpace sys = random_stable(8 + trial, 2, 3, gen);
    const VectorXd w = random_frequencies(gen, 20, 100.0);
    const std::vector<MatrixXcd> G = ctl::freqresp(sys, w);
    ASSERT_EQ(G.size(), 20u);
    for (Eigen::Index k = 0; k < w.size(); ++k) {
      const MatrixXcd ref = direct(sys, cd(0.0, w(k)));
      ASSERT_EQ(G[static_cast<size_t>(k)].rows(), 3);
      ASSERT_EQ(G[static_cast<size_t>(k)].cols(), 2);
      EXPECT_LE((G[static_cast<size_t>(k)] - ref).norm(), 1e-11 * ref.norm()) << "w = " << w(k);
    }
  }
}

TEST(FreqrespModel, DiscreteModelIsEvaluatedOnTheUnitCircle) {
  std::mt19937 gen(7);
  const double Ts = 0.05;
  const ctl::StateSpace sysd = ctl::c2d(random_stable(6, 2, 2, gen), Ts);
  const VectorXd w = random_frequencies(gen, 10, 3.14159 / Ts);
  const std::vector<MatrixXcd> G = ctl::freqresp(sysd, w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const MatrixXcd ref = direct(sysd, std::polar(1.0, w(k) * Ts));
    EXPECT_LE((G[static_cast<size_t>(k)] - ref).norm(), 1e-11 * ref.norm());
  }
}

TEST(TransferMatrix, EntriesAreThePerChannelSs2tfAndRespondAsTheModel) {
  std::mt19937 gen(3);
  const ctl::StateSpace sys = random_stable(4, 3, 2, gen);
  const ctl::TransferMatrix G = ctl::tf(sys);
  ASSERT_EQ(G.outputs(), 2);
  ASSERT_EQ(G.inputs(), 3);
  for (int out = 0; out < 2; ++out)
    for (int in = 0; in < 3; ++in) {
      const ctl::TransferFunction g = ctl::ss2tf(sys, in, out);
      EXPECT_EQ(G(out, in).num, g.num);
      EXPECT_EQ(G(out, in).den, g.den);
    }
  const VectorXd w = random_frequencies(gen, 10, 100.0);
  const std::vector<MatrixXcd> byTf = ctl::freqresp(G, w), bySs = ctl::freqresp(sys, w);
  for (size_t k = 0; k < byTf.size(); ++k) EXPECT_LE((byTf[k] - bySs[k]).norm(), 1e-9 * bySs[k].norm());
  EXPECT_LE((ctl::dcgain(G) - ctl::dcgain(sys)).norm(), 1e-9 * ctl::dcgain(sys).norm());
  EXPECT_THROW_MESSAGE(G(2, 0), ctl::DimensionError, "TransferMatrix: index G(2, 0) is out of range");
  EXPECT_THROW_MESSAGE(G(0, -1), ctl::DimensionError, "TransferMatrix: index G(0, -1)");
}

TEST(TransferMatrix, WrittenByRowsAsMatlabsBrackets) {
  const ctl::TransferFunction a = ctl::tf(1, {1, 1}), b = ctl::tf({2, 0}, {1, 3}), c = ctl::tf(3, 1);
  const ctl::TransferMatrix G = ctl::TransferMatrix({{a, b}, {c, a}});
  EXPECT_EQ(G.outputs(), 2);
  EXPECT_EQ(G.inputs(), 2);
  EXPECT_EQ(G(0, 1).num, b.num);
  // dcgain: a(0) = 1, b(0) = 0, c = 3.
  MatrixXd K(2, 2);
  K << 1, 0, 3, 1;
  EXPECT_EQ(ctl::dcgain(G), K);
  const std::vector<MatrixXcd> r = ctl::freqresp(G, VectorXd::Constant(1, 1.0));
  EXPECT_NEAR(std::abs(r[0](0, 0) - 1.0 / cd(1.0, 1.0)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(r[0](0, 1) - cd(0.0, 2.0) / cd(3.0, 1.0)), 0.0, 1e-15);
  EXPECT_THROW_MESSAGE(ctl::TransferMatrix({{a, b}, {c}}), ctl::DimensionError, "TransferMatrix: the rows differ in length");
  EXPECT_THROW_MESSAGE(ctl::TransferMatrix({{a, ctl::tf({1}, {1, 1}, 0.1)}}), ctl::ValueError, "TransferMatrix: G(0, 1).Ts");
}

// tf2ss of a transfer-function matrix: as many states as the McMillan degree (the sum over the
// poles of the rank of G's residue there, for simple poles), and the same response.
TEST(TransferMatrixRealization, McMillanDegreeOfClosedForms) {
  const ctl::TransferFunction a1 = ctl::tf(1, {1, 1}), a2 = ctl::tf(2, {1, 1}), b1 = ctl::tf(1, {1, 2}),
                              b2 = ctl::tf(2, {1, 2}), zero = ctl::tf(0, 1);
  struct Case {
    ctl::TransferMatrix G;
    Eigen::Index degree;
  };
  const std::vector<Case> cases = {
      {ctl::TransferMatrix({{a1, a2}}), 1},                // residue [1 2] at -1: rank 1
      {ctl::TransferMatrix({{a1, a1}, {zero, a1}}), 2},    // [1 1; 0 1] at -1: rank 2
      {ctl::TransferMatrix({{a1, b1}, {a2, b2}}), 2},      // rank 1 at -1 and at -2
      {ctl::TransferMatrix({{a1, b1}, {b1, a1}}), 4},      // rank 2 at both
      {ctl::TransferMatrix({{ctl::tf({1, 0}, {1, 3}), ctl::tf(5, 1)}}), 1},  // s/(s+3) = 1 - 3/(s+3), and a constant
  };
  const VectorXd w = (VectorXd(4) << 0.1, 1.0, 3.0, 30.0).finished();
  for (const Case& c : cases) {
    const ctl::StateSpace sys = ctl::tf2ss(c.G);
    EXPECT_EQ(sys.states(), c.degree);
    ASSERT_EQ(sys.outputs(), c.G.outputs());
    ASSERT_EQ(sys.inputs(), c.G.inputs());
    const std::vector<MatrixXcd> bySs = ctl::freqresp(sys, w), byTf = ctl::freqresp(c.G, w);
    for (size_t k = 0; k < bySs.size(); ++k) EXPECT_LE((bySs[k] - byTf[k]).norm(), 1e-13 * byTf[k].norm());
  }
}

// Round trip from random minimal models (seeded): tf(sys) has McMillan degree n, so tf2ss gives n
// states back, with the same frequency response (continuous and discrete) and D.
TEST(TransferMatrixRealization, RoundTripOfRandomMinimalModels) {
  std::mt19937 gen(11);
  for (int trial = 0; trial < 6; ++trial) {
    ctl::StateSpace sys = random_stable(2 + trial % 3, 1 + trial % 3, 1 + (trial + 1) % 3, gen);
    if (trial % 2 == 1) sys = ctl::c2d(sys, 0.1);
    const ctl::StateSpace back = ctl::tf2ss(ctl::tf(sys));
    EXPECT_EQ(back.states(), sys.states()) << trial;
    EXPECT_EQ(back.Ts, sys.Ts);
    EXPECT_LE((back.D - sys.D).norm(), 1e-12 * (1.0 + sys.D.norm())) << trial;
    const VectorXd w = random_frequencies(gen, 8, sys.Ts > 0 ? 3.14159 / sys.Ts : 100.0);
    const std::vector<MatrixXcd> a = ctl::freqresp(sys, w), b = ctl::freqresp(back, w);
    for (size_t k = 0; k < a.size(); ++k) EXPECT_LE((a[k] - b[k]).norm(), 1e-9 * a[k].norm()) << trial;
  }
}

TEST(TransferMatrixRealization, EdgeCasesAndErrors) {
  const ctl::StateSpace none = ctl::tf2ss(ctl::TransferMatrix(2, 0));
  EXPECT_EQ(none.states(), 0);
  EXPECT_EQ(none.outputs(), 2);
  EXPECT_EQ(none.inputs(), 0);
  EXPECT_THROW_MESSAGE(ctl::tf2ss(ctl::TransferMatrix({{ctl::tf(1, {1, 1}), ctl::tf({1, 0, 0}, {1, 1})}})),
                       ctl::ValueError, "tf2ss: G(0, 1) must be proper (deg num 2 > deg den 1)");
}

TEST(DcgainModel, ClosedFormsAndAnIntegratorSeenByOneChannel) {
  // 1/(s² + 3s + 2): G(0) = 1/2.
  const ctl::StateSpace lag = ctl::tf2ss(ctl::tf(1, {1, 3, 2}));
  EXPECT_NEAR(ctl::dcgain(lag)(0, 0), 0.5, 1e-15);
  // Discrete: the ZOH sample of 1/(s + 1) keeps G(1) = 1.
  EXPECT_NEAR(ctl::dcgain(ctl::c2d(ctl::ss(m1(-1), m1(1), m1(1), m1(0)), 0.1))(0, 0), 1.0, 1e-14);
  // A = diag(0, -1), B = C = I: the integrator is seen by channel (0, 0) only.
  MatrixXd A = MatrixXd::Zero(2, 2);
  A(1, 1) = -1;
  const MatrixXd K = ctl::dcgain(ctl::ss(A, MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2), MatrixXd::Zero(2, 2)));
  EXPECT_EQ(K(0, 0), kInf);
  EXPECT_EQ(K(0, 1), 0.0);
  EXPECT_EQ(K(1, 0), 0.0);
  EXPECT_NEAR(K(1, 1), 1.0, 1e-12);
  // MIMO against D - CA⁻¹B.
  std::mt19937 gen(8);
  const ctl::StateSpace sys = random_stable(5, 2, 3, gen);
  const MatrixXd ref = sys.D - sys.C * sys.A.partialPivLu().solve(sys.B);
  EXPECT_LE((ctl::dcgain(sys) - ref).norm(), 1e-12 * ref.norm());
}

TEST(BodeModel, MagnitudeIsThatOfTheModelsResponse) {
  std::mt19937 gen(21);
  const ctl::StateSpace sys = random_stable(4, 2, 2, gen);
  const VectorXd w = random_frequencies(gen, 8, 100.0);
  const ctl::BodeData b = ctl::bode(sys, w, 1, 0);
  const std::vector<MatrixXcd> G = ctl::freqresp(sys, w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const cd g = G[static_cast<size_t>(k)](0, 1);
    EXPECT_NEAR(b.mag_db(k), 20 * std::log10(std::abs(g)), 1e-9);
    EXPECT_NEAR(std::remainder(b.phase_deg(k) - std::arg(g) * 180 / 3.14159265358979323846, 360.0), 0.0, 1e-7);
  }
  EXPECT_THROW_MESSAGE(ctl::bode(sys, w, 2, 0), ctl::DimensionError, "bode: ss2tf: input");
}

TEST(MarginModel, ThirdOrderLoopClosedForm) {
  // L = 2/(s³ + 3s² + 2s): phase crossover at √2 where |L| = 2/6, so gm = 3.
  const ctl::Margins m = ctl::margin(ctl::tf2ss(ctl::tf(2, {1, 3, 2, 0})));
  EXPECT_NEAR(m.gm, 3.0, 1e-10);
  EXPECT_NEAR(m.wcg, std::sqrt(2.0), 1e-10);
  EXPECT_TRUE(ctl::allmargin(ctl::tf2ss(ctl::tf(2, {1, 3, 2, 0}))).stable);
  std::mt19937 gen(1);
  EXPECT_THROW_MESSAGE(ctl::margin(random_stable(3, 2, 1, gen)), ctl::DimensionError,
                       "margin: sys must have one input and one output (got 1 outputs x 2 inputs)");
}

}  // namespace
