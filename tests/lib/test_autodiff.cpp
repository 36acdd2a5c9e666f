// Dual numbers against closed-form derivatives (演習2-1, 2-2) and finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "ctl/autodiff.hpp"

namespace {

using ctl::Dual;

TEST(Autodiff, Exercise2_1DerivativesMatchClosedForms) {
  const double t = 0.7;
  EXPECT_NEAR(ctl::derivative([](auto s) { return s * s; }, t), 2 * t, 1e-15);
  EXPECT_NEAR(ctl::derivative([](auto s) { using std::exp; return exp(s); }, t), std::exp(t), 1e-15);
  EXPECT_NEAR(ctl::derivative([](auto s) { using std::log; return log(s); }, t), 1 / t, 1e-15);
  EXPECT_NEAR(ctl::derivative([](auto s) { return 1.0 / (s + 1.0); }, t), -1 / ((t + 1) * (t + 1)), 1e-15);
  EXPECT_NEAR(ctl::derivative([](auto s) { using std::sin; return sin(s); }, t), std::cos(t), 1e-15);
  // ½ m v(t)² with v(t) = sin t: d/dt = m v v' = m sin t cos t.
  const double m = 2.5;
  auto kinetic = [m](auto s) { using std::sin; const auto v = sin(s); return 0.5 * m * v * v; };
  EXPECT_NEAR(ctl::derivative(kinetic, t), m * std::sin(t) * std::cos(t), 1e-15);
}

TEST(Autodiff, Exercise2_2PartialsOfKineticEnergy) {
  // L = ½ m (ẋ + ẏ)²: ∂L/∂ẋ = ∂L/∂ẏ = m (ẋ + ẏ); the Hessian is m [1 1; 1 1].
  const double m = 3.0;
  auto L = [m](const auto& v) { const auto s = v[0] + v[1]; return 0.5 * m * s * s; };
  const Eigen::Vector2d v(0.4, -1.1);
  const Eigen::VectorXd g = ctl::gradient(L, v);
  EXPECT_NEAR(g[0], m * (v[0] + v[1]), 1e-15);
  EXPECT_NEAR(g[1], m * (v[0] + v[1]), 1e-15);
  const Eigen::MatrixXd H = ctl::hessian(L, v);
  EXPECT_TRUE(H.isApprox(m * Eigen::Matrix2d::Ones(), 1e-15));
}

TEST(Autodiff, SecondDerivativesByNesting) {
  const double t = 1.3;
  auto f = [](auto s) { using std::sin; using std::exp; return sin(s) * exp(s); };
  // (sin t eᵗ)'' = 2 cos t eᵗ
  EXPECT_NEAR(ctl::second_derivative(f, t), 2 * std::cos(t) * std::exp(t), 1e-13);
  auto g = [](auto s) { using std::sqrt; using std::atan; return sqrt(s) * atan(s); };
  const double h = 1e-4;
  const double fd = (g(t + h) - 2 * g(t) + g(t - h)) / (h * h);
  EXPECT_NEAR(ctl::second_derivative(g, t), fd, 1e-6);
}

TEST(Autodiff, EveryElementaryFunctionMatchesCentralDifferences) {
  auto check = [](auto f, double t) {
    const double h = 1e-6;
    const double fd = (f(t + h) - f(t - h)) / (2 * h);
    EXPECT_NEAR(ctl::derivative(f, t), fd, 1e-8 * std::max(1.0, std::abs(fd)));
  };
  const double t = 0.4;
  check([](auto s) { using std::tan; return tan(s); }, t);
  check([](auto s) { using std::sqrt; return sqrt(s); }, t);
  check([](auto s) { using std::sinh; return sinh(s); }, t);
  check([](auto s) { using std::cosh; return cosh(s); }, t);
  check([](auto s) { using std::tanh; return tanh(s); }, t);
  check([](auto s) { using std::asin; return asin(s); }, t);
  check([](auto s) { using std::acos; return acos(s); }, t);
  check([](auto s) { using std::atan; return atan(s); }, t);
  check([](auto s) { using std::cos; return cos(s); }, t);
  check([](auto s) { using std::pow; return pow(s, 2.5); }, t);
  check([](auto s) { using std::abs; return abs(s - 1.0); }, t);
  check([](auto s) { using std::atan2; using std::sin; using std::cos; return atan2(sin(s) + 2.0 * s, cos(s) - 1.0); }, t);
  check([](auto s) { return (3.0 - s) / (s * s + 2.0) - 1.0 + s; }, t);
}

TEST(Autodiff, JacobianOfAVectorFunction) {
  auto f = [](const auto& x) {
    using std::sin;
    using S = std::decay_t<decltype(x[0])>;
    Eigen::Matrix<S, 2, 1> y;
    y[0] = x[0] * x[1];
    y[1] = sin(x[0]) + x[1] * x[1] * x[1];
    return y;
  };
  const Eigen::Vector2d x(0.3, 2.0);
  Eigen::Matrix2d expected;
  expected << x[1], x[0], std::cos(x[0]), 3 * x[1] * x[1];
  EXPECT_TRUE(ctl::jacobian(f, x).isApprox(expected, 1e-15));
}

TEST(Autodiff, ComparisonsUseValuesAndValueOfStripsAllLevels) {
  const Dual<Dual<double>> x(Dual<double>(2.0, 1.0), Dual<double>(1.0, 0.0));
  EXPECT_TRUE(x > 1.0);
  EXPECT_TRUE(1.0 < x);
  EXPECT_DOUBLE_EQ(ctl::value_of(x * x), 4.0);
  EXPECT_DOUBLE_EQ((x * x).d.d, 2.0);
}

}  // namespace
