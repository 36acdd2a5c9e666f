// Static gains (no states) and models with no inputs or no outputs through ss, ss2tf, tf2ss, tf,
// step, initial, dcgain and freqresp (issue 21): exact answers (y = D·1 for a step of a static
// gain, the states of 1/(s + 1) without an output are 1 - e^{-t}, the free response of a model
// without inputs is e^{At}x0 by expm) and the error a step of a model without inputs gives.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/expm.hpp"
#include "ctl/matlab_syntax.hpp"
#include "ctl/model_frequency.hpp"
#include "ctl/response.hpp"
#include "ctl/transfer_matrix.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using ctl_test::m1;
using ctl_test::randn;

TEST(StaticGain, SsOfEmptyMatricesTakesItsSizesFromD) {
  MatrixXd D(2, 3);
  D << 1, 2, 3, 4, 5, 6;
  const ctl::StateSpace sys = ctl::ss(MatrixXd(0, 0), MatrixXd(0, 0), MatrixXd(0, 0), D);
  EXPECT_EQ(sys.states(), 0);
  EXPECT_EQ(sys.inputs(), 3);
  EXPECT_EQ(sys.outputs(), 2);
  EXPECT_EQ(sys.D, D);
  // MATLAB's ss([], [], [], 0) is the 1 x 1 gain 0; sizes given explicitly are kept.
  EXPECT_EQ(ctl::ss(MatrixXd(0, 0), MatrixXd(0, 0), MatrixXd(0, 0), m1(0)).D, m1(0));
  EXPECT_EQ(ctl::ss(MatrixXd(0, 0), MatrixXd(0, 2), MatrixXd(1, 0), m1(0)).D, MatrixXd::Zero(1, 2));
  EXPECT_THROW_MESSAGE(ctl::ss(MatrixXd(0, 0), MatrixXd(1, 3), MatrixXd(0, 0), D), ctl::DimensionError, "ss: B must have 0 rows");
}

TEST(StaticGain, ThroughSs2tfTf2ssTfStepDcgainAndFreqresp) {
  MatrixXd D(2, 2);
  D << 1.5, -2, 0, 4;
  const ctl::StateSpace sys = ctl::ss(MatrixXd(0, 0), MatrixXd(0, 0), MatrixXd(0, 0), D);
  for (int out = 0; out < 2; ++out)
    for (int in = 0; in < 2; ++in) {
      const ctl::TransferFunction g = ctl::ss2tf(sys, in, out);
      EXPECT_EQ(g.den, ctl::vec({1}));
      EXPECT_EQ(g.num, ctl::vec({D(out, in)}));
      EXPECT_EQ(ctl::tf(sys)(out, in).num, g.num);
    }
  // tf2ss of a constant and back.
  const ctl::StateSpace k = ctl::tf2ss(ctl::tf(-3, 1));
  EXPECT_EQ(k.states(), 0);
  EXPECT_EQ(ctl::ss2tf(k).num, ctl::vec({-3}));
  // The step of y = Du is D·1 at every sample, exactly.
  const ctl::Response r = ctl::step(sys, ctl::time_grid(1.0, 0.1), 1);
  EXPECT_EQ(r.x.cols(), 0);
  for (Eigen::Index i = 0; i < r.t.size(); ++i) {
    EXPECT_EQ(r.y(i, 0), -2.0);
    EXPECT_EQ(r.y(i, 1), 4.0);
  }
  EXPECT_EQ(ctl::step(ctl::tf(2.5, 1)).y.col(0), VectorXd::Constant(ctl::step(ctl::tf(2.5, 1)).t.size(), 2.5));
  EXPECT_EQ(ctl::dcgain(sys), D);
  for (const Eigen::MatrixXcd& g : ctl::freqresp(sys, ctl::vec({0.0, 1.0, 1e3}))) EXPECT_EQ(g, D.cast<std::complex<double>>());
}

TEST(NoInputs, FreeResponseIsTheMatrixExponentialAndStepHasNoInputToApply) {
  std::mt19937 gen(4);
  const MatrixXd A = randn(3, 3, gen) - 2 * MatrixXd::Identity(3, 3), C = randn(2, 3, gen);
  const ctl::StateSpace sys = ctl::ss(A, MatrixXd(3, 0), C, MatrixXd(2, 0));
  EXPECT_EQ(sys.inputs(), 0);
  EXPECT_EQ(sys.D.rows(), 2);
  const VectorXd x0 = ctl::vec({1, -1, 0.5});
  const VectorXd t = ctl::time_grid(2.0, 0.5);
  const ctl::Response r = ctl::initial(sys, x0, t);
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const VectorXd y = C * ctl::expm(A * t(i)) * x0;
    EXPECT_LE((r.y.row(i).transpose() - y).norm(), 1e-12 * std::max(1.0, y.norm()));
  }
  EXPECT_EQ(ctl::lsim(sys, MatrixXd(t.size(), 0), t, x0).y, r.y);
  EXPECT_THROW_MESSAGE(ctl::step(sys, t), ctl::DimensionError, "step: sys has no inputs (B is 3x0)");
  EXPECT_THROW_MESSAGE(ctl::ss2tf(sys), ctl::DimensionError, "ss2tf: input must be in [0, 0)");
  const ctl::TransferMatrix G = ctl::tf(sys);
  EXPECT_EQ(G.outputs(), 2);
  EXPECT_EQ(G.inputs(), 0);
  EXPECT_EQ(ctl::dcgain(sys).rows(), 2);
  EXPECT_EQ(ctl::dcgain(sys).cols(), 0);
  EXPECT_EQ(ctl::freqresp(sys, ctl::vec({1.0})).front().cols(), 0);
}

TEST(NoOutputs, StepMovesTheStatesAsTheClosedForm) {
  // x' = -x + u without an output: x(t) = 1 - e^{-t}.
  const ctl::StateSpace sys = ctl::ss(m1(-1), m1(1), MatrixXd(0, 1), MatrixXd(0, 1));
  const VectorXd t = ctl::time_grid(3.0, 0.25);
  const ctl::Response r = ctl::step(sys, t);
  EXPECT_EQ(r.y.cols(), 0);
  for (Eigen::Index i = 0; i < t.size(); ++i) EXPECT_NEAR(r.x(i, 0), 1.0 - std::exp(-t(i)), 1e-14);
  EXPECT_EQ(ctl::tf(sys).outputs(), 0);
  EXPECT_EQ(ctl::dcgain(sys).rows(), 0);
  EXPECT_EQ(ctl::freqresp(sys, ctl::vec({1.0})).front().rows(), 0);
  // The default grid follows the one mode: 7 time constants (response.hpp).
  const VectorXd td = ctl::default_time_vector(sys);
  EXPECT_NEAR(td(td.size() - 1), 7.0, 1e-12);
}

}  // namespace
