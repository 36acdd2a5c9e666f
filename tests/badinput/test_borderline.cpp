// Borderline inputs that ctl accepts on purpose (the other side of the bad-input corpus): each
// test says why the input is legitimate and checks the answer, finite and right.
#include <gtest/gtest.h>

#include <ctl/ctl.hpp>

#include <cmath>
#include <complex>

#include "badinput_case.hpp"

namespace badinput {
namespace {

TEST(Borderline, RepeatedPoleIsPlacedBySingleInputMethods) {
  // A double closed-loop pole is a legitimate design (critically damped); with one input K is
  // unique, so acker and place give the same gain, det(sI - (A - bK)) = (s + 2)² = s² + 4s + 4.
  const Eigen::MatrixXd A = mat(2, 2, {0, 1, 0, 0}), b = mat(2, 1, {0, 1});
  const Eigen::VectorXcd p = cvec({-2, -2});
  const Eigen::MatrixXd Ka = ctl::acker(A, b, p), Kp = ctl::place(A, b, p);
  EXPECT_NEAR(Ka(0, 0), 4.0, 1e-12);
  EXPECT_NEAR(Ka(0, 1), 4.0, 1e-12);
  EXPECT_LT((Ka - Kp).norm(), 1e-10);
  EXPECT_LT((ctl::charpoly(A - b * Kp) - vec({1, 4, 4})).norm(), 1e-10);
}

TEST(Borderline, PoleRepeatedUpToRankBIsPlacedByMultiInputPlace) {
  // With two independent inputs a pole may appear twice (two eigenvectors from the same space):
  // A - BK = -3·I here, within rounding.
  const Eigen::MatrixXd A = mat(2, 2, {1, 2, 0, -1}), B = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd K = ctl::place(A, B, cvec({-3, -3}));
  EXPECT_LT((A - B * K + 3.0 * Eigen::MatrixXd::Identity(2, 2)).norm(), 1e-10);
}

TEST(Borderline, MarginallyStableSystemIsNotStableButSimulates) {
  // An undamped oscillator (poles ±j) is a valid model: not asymptotically stable (5-1), and its
  // step response is 1 - cos t, bounded and finite.
  const ctl::StateSpace osc = ctl::ss(mat(2, 2, {0, 1, -1, 0}), mat(2, 1, {0, 1}), mat(1, 2, {1, 0}), mat(1, 1, {0}));
  EXPECT_FALSE(ctl::is_stable(osc));
  EXPECT_FALSE(ctl::is_stable(ctl::tf(vec({1}), vec({1, 0, 1}))));
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(101, 0.0, 10.0);
  const ctl::Response r = ctl::step(osc, t);
  ASSERT_TRUE(r.y.allFinite());
  for (Eigen::Index k = 0; k < t.size(); ++k) EXPECT_NEAR(r.y(k, 0), 1.0 - std::cos(t(k)), 1e-12);
  // An integrator is stabilizable through its input and has an LQR (the textbook double integrator).
  const ctl::LqrResult lq = ctl::lqr(mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), Eigen::MatrixXd::Identity(2, 2),
                                     mat(1, 1, {1}));
  EXPECT_NEAR(lq.K(0, 0), 1.0, 1e-10);
  EXPECT_NEAR(lq.K(0, 1), std::sqrt(3.0), 1e-10);
}

TEST(Borderline, ImproperTransferFunctionIsAcceptedByTf) {
  // s (a differentiator, 演習6-4) is a valid G; only the functions that need properness refuse it.
  const ctl::TransferFunction s = ctl::tf(vec({1, 0}), vec({1}));
  EXPECT_FALSE(s.is_proper());
  EXPECT_EQ(s.order(), 0);
  EXPECT_EQ(s(std::complex<double>(0, 2)), std::complex<double>(0, 2));
  // A PID controller times a strictly proper plant is proper: feedback accepts the improper factor.
  const ctl::TransferFunction pid = ctl::tf(vec({1, 2, 1}), vec({1, 0}));
  const ctl::TransferFunction loop = ctl::feedback(ctl::series(pid, ctl::tf(vec({1}), vec({1, 1, 0}))), ctl::tf(vec({1}), vec({1})));
  EXPECT_TRUE(loop.is_proper());
}

TEST(Borderline, TransferFunctionAtItsPoleIsInfiniteByDesign) {
  // evalfr at a pole: the IEEE quotient 1/0 = Inf, documented as not an error (plots skip it).
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 1}));
  const std::complex<double> v = G(std::complex<double>(-1, 0));
  EXPECT_TRUE(std::isinf(v.real()));
}

TEST(Borderline, ZeroToleranceAndSingleStepAreValid) {
  // tol = 0 means "exact zeros only"; one RK4 step is a legal integration.
  EXPECT_EQ(ctl::trim_leading_zeros(vec({0, 1e-300, 1}), 0.0).size(), 2);
  const ctl::Trajectory tr = ctl::rk4([](double, const Eigen::VectorXd& x) { return Eigen::VectorXd(-x); }, vec({1}), 0, 0.1, 1);
  ASSERT_EQ(tr.t.size(), 2);
  EXPECT_NEAR(tr.x(1, 0), std::exp(-0.1), 1e-7);
}

TEST(Borderline, SingularRIsAcceptedByDareWhenRPlusBXBIsDefinite) {
  // dare needs R + B'XB ≻ 0, not R ≻ 0 (riccati.hpp): a free input weight is legal in discrete time.
  const Eigen::MatrixXd A = mat(1, 1, {2}), B = mat(1, 1, {1}), Q = mat(1, 1, {1}), R = mat(1, 1, {0});
  const ctl::DareResult d = ctl::dare_checked(A, B, Q, R);
  // X = A²X - A²X²/X + Q = Q when R = 0: X = 1, K = A = 2 (deadbeat), pole 0.
  EXPECT_NEAR(d.X(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(d.K(0, 0), 2.0, 1e-12);
  EXPECT_LT(std::abs(d.poles(0)), 1e-12);
}

TEST(Borderline, ScalarZeroDIsWidenedBySs) {
  // MATLAB's ss(A, B, C, 0): D = 0 (1 x 1) stands for the zero outputs x inputs matrix.
  const ctl::StateSpace sys = ctl::ss(Eigen::MatrixXd::Identity(2, 2) * -1.0, Eigen::MatrixXd::Identity(2, 2),
                                      Eigen::MatrixXd::Identity(3, 2), mat(1, 1, {0}));
  EXPECT_EQ(sys.D.rows(), 3);
  EXPECT_EQ(sys.D.cols(), 2);
  EXPECT_EQ(sys.D.norm(), 0.0);
}

}  // namespace
}  // namespace badinput
