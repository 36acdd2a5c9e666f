// MATLAB-like construction (matlab_syntax.hpp): each form against the function it names and
// against closed forms; what a student types compiles and means what it means in MATLAB.
#include <gtest/gtest.h>

#include <complex>
#include <ctl/ctl.hpp>

#include "expect_error.hpp"

namespace {

using cd = std::complex<double>;

// |G1(s) - G2(s)| small at a few points off the poles: the two are one rational function.
void expect_same(const ctl::TransferFunction& G1, const ctl::TransferFunction& G2) {
  for (cd s : {cd(0.3, 0.7), cd(-1.7, 2.1), cd(2.5, -0.4)})
    EXPECT_NEAR(std::abs(G1(s) - G2(s)), 0.0, 1e-12 * std::max(1.0, std::abs(G2(s)))) << "at s = " << s;
}

TEST(MatlabSyntax, BracedListsAreTheVectorsAndMatrices) {
  const double a = 3, b = 2;
  const ctl::TransferFunction G = ctl::tf({1}, {1, a, b});
  EXPECT_EQ(G.num, ctl::vec({1}));
  EXPECT_EQ(G.den, ctl::vec({1, 3, 2}));
  EXPECT_EQ(ctl::tf(ctl::vec({2, 1}), {1, 0}).num, ctl::vec({2, 1}));
  EXPECT_EQ(ctl::tf({4}, ctl::vec({2, 2})).den, ctl::vec({1, 1}));  // monic: 2/(s + 1)
  const Eigen::VectorXcd r = ctl::roots({1, 0, 1});                  // ±j, in the order of sort_roots
  ASSERT_EQ(r.size(), 2);
  EXPECT_NEAR(std::abs(r(0) - cd(0, -1)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(r(1) - cd(0, 1)), 0.0, 1e-15);
  EXPECT_EQ(ctl::poly({-1, -2}), ctl::vec({1, 3, 2}));
  // a number is the polynomial of degree 0: tf(1, [1 a b]), tf(K, 1), as the exercises' hints write them
  const Eigen::VectorXd ode = ctl::vec({1, 1, 1});
  const double K = 2.5;
  expect_same(ctl::tf(1, ode), ctl::tf({1}, {1, 1, 1}));
  expect_same(ctl::tf(1, {1, a, b}), G);
  EXPECT_EQ(ctl::tf(K, 1).num, ctl::vec({2.5}));
  EXPECT_EQ(ctl::tf(K, 1).den, ctl::vec({1}));
  EXPECT_THROW(ctl::tf(1, 0), ctl::ValueError);  // tf()'s own check: a zero denominator
  const ctl::StateSpace sys = ctl::ss({{0, 1}, {-2, -3}}, {{0}, {1}}, {{1, 0}}, {{0}});
  Eigen::Matrix2d A;
  A << 0, 1, -2, -3;
  EXPECT_EQ(sys.A, Eigen::MatrixXd(A));
  EXPECT_EQ(sys.B, Eigen::MatrixXd(Eigen::Vector2d(0, 1)));
  EXPECT_EQ(sys.C, Eigen::MatrixXd(Eigen::RowVector2d(1, 0)));
  EXPECT_THROW_MESSAGE(ctl::ss({{0, 1}, {-2}}, {{0}, {1}}, {{1, 0}}, {{0}}), ctl::DimensionError,
                       "^ss: the rows of A differ in length (2 and 1)$");
}

TEST(MatlabSyntax, TheLaplaceVariableWritesTransferFunctionsAsFormulas) {
  const ctl::TransferFunction s = ctl::tf_s();
  expect_same(s, ctl::tf({1, 0}, {1}));
  const double a = 3, b = 2;
  // 1/(s² + as + b) = 1/((s + 1)(s + 2)) = 1/(s + 1) - 1/(s + 2)
  const ctl::TransferFunction G = 1 / (s * s + a * s + b);
  EXPECT_EQ(G.num, ctl::vec({1}));
  EXPECT_EQ(G.den, ctl::vec({1, 3, 2}));
  expect_same(G, 1 / (s + 1) - 1 / (s + 2));
  expect_same((s + 1) / (s + 2) * 2.0, ctl::tf({2, 2}, {1, 2}));
  expect_same(2 - G, ctl::tf({2, 6, 3}, {1, 3, 2}));
  expect_same(G / 4, ctl::tf({0.25}, {1, 3, 2}));
  expect_same(-G + G * 1.0, ctl::tf({0}, {1}));
  // G - G is exactly zero (parallel drops the cancelled leading coefficients)
  EXPECT_EQ((G - G).num, ctl::vec({0}));
  EXPECT_THROW_MESSAGE(G / (G - G), ctl::ValueError, "^operator/: the divisor G2 is the zero transfer function$");
  const ctl::TransferFunction Gz = ctl::tf({1}, {1, -0.5}, 0.1);
  EXPECT_THROW(Gz + G, ctl::ValueError);  // different sample times
  EXPECT_EQ((Gz * 2.0).Ts, 0.1);
}

TEST(MatlabSyntax, FeedbackWithoutHIsUnityNegativeFeedback) {
  const ctl::TransferFunction s = ctl::tf_s();
  const ctl::TransferFunction L = 2 / (s * s + 3 * s + 2);
  // L/(1 + L) = 2/(s² + 3s + 4), as feedback(L, 1) and by the formula
  expect_same(ctl::feedback(L), ctl::tf({2}, {1, 3, 4}));
  expect_same(ctl::feedback(L), ctl::feedback(L, ctl::tf({1}, {1})));
  expect_same(ctl::feedback(L), L / (1 + L));
  expect_same(ctl::feedback(L, 1), ctl::feedback(L));
  expect_same(ctl::feedback(L, 2), ctl::tf({2}, {1, 3, 6}));   // L/(1 + 2L)
  expect_same(ctl::feedback(L, 1, +1), ctl::tf({2}, {1, 3, 0}));  // positive feedback: L/(1 - L)
  // the PID loop of the 演習6-3 hint, written as its formula: T = feedback(C P, 1), C = K_P + K_I/s + K_D s
  const double K_P = 2, K_I = 1, K_D = 0.5;
  const ctl::TransferFunction C = K_P + K_I / s + K_D * s, P = 1 / (s + 1);
  expect_same(ctl::feedback(ctl::series(C, P), 1), ctl::tf({0.5, 2, 1}, {1.5, 3, 1}));
}

}  // namespace
