#include <gtest/gtest.h>

#include <cmath>
#include <ctl/ctl.hpp>
#include <limits>
#include <string>

#include "expect_error.hpp"

namespace {

using ctl::vec;

Eigen::VectorXd decay(double, const Eigen::VectorXd& x) { return -x; }

// x'' = -x as x1' = x2, x2' = -x1.
Eigen::VectorXd oscillator(double, const Eigen::VectorXd& x) {
  Eigen::VectorXd d(2);
  d << x(1), -x(0);
  return d;
}

// Van der Pol, μ = 1.
Eigen::VectorXd van_der_pol(double, const Eigen::VectorXd& x) {
  Eigen::VectorXd d(2);
  d << x(1), (1 - x(0) * x(0)) * x(1) - x(0);
  return d;
}

// Lotka-Volterra x' = αx - βxy, y' = δxy - γy with α = 1.5, β = 1, δ = 1, γ = 3.
constexpr double kAlpha = 1.5, kBeta = 1.0, kDelta = 1.0, kGamma = 3.0;
Eigen::VectorXd lotka_volterra(double, const Eigen::VectorXd& x) {
  Eigen::VectorXd d(2);
  d << kAlpha * x(0) - kBeta * x(0) * x(1), kDelta * x(0) * x(1) - kGamma * x(1);
  return d;
}
// Its first integral V = δx - γ ln x + βy - α ln y.
double lv_invariant(const Eigen::VectorXd& x) {
  return kDelta * x(0) - kGamma * std::log(x(0)) + kBeta * x(1) - kAlpha * std::log(x(1));
}

double final_error_rk4_decay(int steps) {
  const ctl::Trajectory tr = ctl::rk4(decay, vec({1.0}), 0.0, 1.0, steps);
  return std::abs(tr.x(steps, 0) - std::exp(-1.0));
}

TEST(Ode, Rk4IsFourthOrder) {
  // x' = -x: halving h divides the error by about 2⁴ = 16.
  const double e1 = final_error_rk4_decay(10), e2 = final_error_rk4_decay(20), e3 = final_error_rk4_decay(40);
  EXPECT_NEAR(e1 / e2, 16.0, 1.0);
  EXPECT_NEAR(e2 / e3, 16.0, 1.0);
  EXPECT_LT(e3, 1e-8);
  // Harmonic oscillator over one period from (1, 0): exact (cos t, -sin t).
  const double T = 2 * std::acos(-1.0);
  double previous = 0;
  for (const int steps : {20, 40, 80}) {
    const ctl::Trajectory tr = ctl::rk4(oscillator, vec({1, 0}), 0.0, T, steps);
    const double e = (tr.x.row(steps).transpose() - vec({1, 0})).norm();
    if (previous > 0) {
      EXPECT_NEAR(previous / e, 16.0, 1.5) << steps;
    }
    previous = e;
  }
}

TEST(Ode, Rk4StepOnLinearDecayIsTheTaylorPolynomial) {
  // x' = λx: one step is x·(1 + z + z²/2 + z³/6 + z⁴/24), z = λh. With h = 3/8 and λ = -1, 2 every
  // operation is exact in binary floating point, so the two agree to the last bit.
  const double h = 0.375;
  const Eigen::VectorXd lambda = vec({-1.0, 2.0});
  const ctl::OdeRhs f = [&](double, const Eigen::VectorXd& x) { return Eigen::VectorXd(lambda.cwiseProduct(x)); };
  const Eigen::VectorXd x = vec({1.0, -2.0});
  const Eigen::VectorXd x1 = ctl::rk4_step(f, 1.5, x, h);
  for (Eigen::Index i = 0; i < 2; ++i) {
    const double z = lambda(i) * h;
    EXPECT_EQ(x1(i), x(i) * (1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24)) << i;
  }
}

TEST(Ode, Rk4StepIsSimpsonsRuleInTime) {
  // x' = 3t²: the stages reduce to Simpson's rule, exact for cubics, x(t + h) = x(t) + (t + h)³ - t³.
  const ctl::OdeRhs f = [](double t, const Eigen::VectorXd&) { return vec({3 * t * t}); };
  const double t = 0.5, h = 0.375;
  EXPECT_EQ(ctl::rk4_step(f, t, vec({1.0}), h)(0), 1.0 + (t + h) * (t + h) * (t + h) - t * t * t);
}

TEST(Ode, Rk4IsRepeatedRk4Steps) {
  const int steps = 10;
  const double t0 = 1.0, t1 = 4.0, h = (t1 - t0) / steps;
  const ctl::Trajectory tr = ctl::rk4(van_der_pol, vec({2, 0}), t0, t1, steps);
  Eigen::VectorXd x = vec({2, 0});
  for (int k = 0; k < steps; ++k) {
    x = ctl::rk4_step(van_der_pol, t0 + k * h, x, h);
    EXPECT_EQ(x, tr.x.row(k + 1).transpose().eval()) << k;
  }
}

TEST(Ode, Rk4ReturnsEveryStep) {
  const ctl::Trajectory tr = ctl::rk4(decay, vec({2.0, -1.0}), 1.0, 3.0, 8);
  ASSERT_EQ(tr.t.size(), 9);
  ASSERT_EQ(tr.x.rows(), 9);
  ASSERT_EQ(tr.x.cols(), 2);
  EXPECT_EQ(tr.t(0), 1.0);
  EXPECT_EQ(tr.t(8), 3.0);
  EXPECT_NEAR(tr.t(4), 2.0, 1e-15);
  EXPECT_EQ(tr.rhs_evaluations, 32);
  EXPECT_EQ(tr.rejected_steps, 0);
  for (Eigen::Index k = 0; k < 9; ++k) EXPECT_NEAR(tr.x(k, 0), 2 * std::exp(-(tr.t(k) - 1)), 1e-4);
}

TEST(Ode, Dopri45VanDerPolAgainstFineRk4) {
  const Eigen::VectorXd t_out = Eigen::VectorXd::LinSpaced(41, 0.0, 20.0);
  // Reference: rk4 with h = 1e-4 (error ~ h⁴ ≈ 1e-13 per unit time).
  const int steps = 200000;
  const ctl::Trajectory ref = ctl::rk4(van_der_pol, vec({2, 0}), 0.0, 20.0, steps);
  ctl::OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  opt.t_out = t_out;
  const ctl::Trajectory tr = ctl::dopri45(van_der_pol, vec({2, 0}), 0.0, 20.0, opt);
  ASSERT_EQ(tr.t.size(), 41);
  double err = 0;
  for (Eigen::Index k = 0; k < 41; ++k) err = std::max(err, (tr.x.row(k) - ref.x.row(k * steps / 40)).norm());
  EXPECT_LT(err, 1e-7);
  // Looser tolerance: fewer steps, error still controlled.
  opt.rtol = 1e-6;
  opt.atol = 1e-9;
  const ctl::Trajectory coarse = ctl::dopri45(van_der_pol, vec({2, 0}), 0.0, 20.0, opt);
  double err_c = 0;
  for (Eigen::Index k = 0; k < 41; ++k) err_c = std::max(err_c, (coarse.x.row(k) - ref.x.row(k * steps / 40)).norm());
  EXPECT_LT(err_c, 1e-3);
  EXPECT_LT(coarse.rhs_evaluations, tr.rhs_evaluations / 4);
}

TEST(Ode, Dopri45LotkaVolterraKeepsItsInvariant) {
  ctl::OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  const Eigen::VectorXd x0 = vec({10, 5});
  const ctl::Trajectory tr = ctl::dopri45(lotka_volterra, x0, 0.0, 15.0, opt);
  const double V0 = lv_invariant(x0);
  double drift = 0;
  for (Eigen::Index k = 0; k < tr.x.rows(); ++k)
    drift = std::max(drift, std::abs(lv_invariant(tr.x.row(k).transpose()) - V0));
  EXPECT_LT(drift, 1e-7 * std::abs(V0));
  // And the end point agrees with a fine rk4.
  const ctl::Trajectory ref = ctl::rk4(lotka_volterra, x0, 0.0, 15.0, 150000);
  EXPECT_LT((tr.x.row(tr.x.rows() - 1) - ref.x.row(150000)).norm(), 1e-6 * x0.norm());
}

TEST(Ode, Dopri45StiffishLinearSystemAgainstExpm) {
  Eigen::MatrixXd A(3, 3);
  A << -1, 1, 0, 0, -50, 10, 0, 0, -200;
  const Eigen::VectorXd x0 = vec({1, 2, -1});
  const Eigen::VectorXd t_out = Eigen::VectorXd::LinSpaced(21, 0.0, 2.0);
  ctl::OdeOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  opt.t_out = t_out;
  const ctl::Trajectory tr = ctl::dopri45([&A](double, const Eigen::VectorXd& x) { return Eigen::VectorXd(A * x); },
                                          x0, 0.0, 2.0, opt);
  for (Eigen::Index k = 0; k < t_out.size(); ++k) {
    const Eigen::VectorXd exact = ctl::expm(A * t_out(k)) * x0;
    EXPECT_LT((tr.x.row(k).transpose() - exact).norm(), 1e-7) << "t = " << t_out(k);
  }
  // Stability-limited: the step stays near the explicit stability bound ~3.3/200, so the number
  // of steps is a few hundred, not millions.
  EXPECT_LT(tr.rhs_evaluations, 6 * 400);
}

TEST(Ode, Dopri45HarmonicOscillatorEnergyDrift) {
  ctl::OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  const ctl::Trajectory tr = ctl::dopri45(oscillator, vec({1, 0}), 0.0, 100.0, opt);
  double drift = 0;
  for (Eigen::Index k = 0; k < tr.x.rows(); ++k) drift = std::max(drift, std::abs(tr.x.row(k).squaredNorm() - 1.0));
  EXPECT_LT(drift, 1e-8);
  const Eigen::Index last = tr.x.rows() - 1;
  EXPECT_EQ(tr.t(last), 100.0);
  EXPECT_LT(std::abs(tr.x(last, 0) - std::cos(100.0)), 1e-8);
  EXPECT_LT(std::abs(tr.x(last, 1) + std::sin(100.0)), 1e-8);
}

TEST(Ode, Dopri45DenseOutput) {
  // Dense output between steps matches the exact solution to the order of the tolerance ...
  ctl::OdeOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-12;
  opt.t_out = Eigen::VectorXd::LinSpaced(1001, 0.0, 10.0);
  const ctl::Trajectory tr = ctl::dopri45(oscillator, vec({1, 0}), 0.0, 10.0, opt);
  ASSERT_EQ(tr.t, opt.t_out);
  double err = 0;
  for (Eigen::Index k = 0; k < tr.t.size(); ++k)
    err = std::max(err, std::hypot(tr.x(k, 0) - std::cos(tr.t(k)), tr.x(k, 1) + std::sin(tr.t(k))));
  EXPECT_LT(err, 1e-8);
  // ... and at the step times it reproduces the steps themselves (the steps do not depend on t_out).
  ctl::OdeOptions steps = opt;
  steps.t_out.resize(0);
  const ctl::Trajectory st = ctl::dopri45(van_der_pol, vec({2, 0}), 0.0, 5.0, steps);
  ctl::OdeOptions at_steps = steps;
  at_steps.t_out = st.t;
  const ctl::Trajectory de = ctl::dopri45(van_der_pol, vec({2, 0}), 0.0, 5.0, at_steps);
  EXPECT_LT((de.x - st.x).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_EQ(de.rhs_evaluations, st.rhs_evaluations);
  // Repeated and end-point output times are allowed.
  ctl::OdeOptions rep = opt;
  rep.t_out = vec({0, 0, 2.5, 2.5, 10});
  const ctl::Trajectory r = ctl::dopri45(oscillator, vec({1, 0}), 0.0, 10.0, rep);
  EXPECT_EQ(r.x(0, 0), 1.0);
  EXPECT_EQ(r.x(1, 0), 1.0);
  EXPECT_EQ(r.x(2, 1), r.x(3, 1));
  EXPECT_NEAR(r.x(4, 0), std::cos(10.0), 1e-8);
}

TEST(Ode, Dopri45CountsAndStepControl) {
  ctl::OdeOptions opt;
  opt.rtol = 1e-8;
  const ctl::Trajectory tr = ctl::dopri45(van_der_pol, vec({2, 0}), 0.0, 20.0, opt);
  const int attempts = static_cast<int>(tr.t.size()) - 1 + tr.rejected_steps;
  // FSAL: 6 new evaluations per attempted step, plus f(t0) and one for the initial-step estimate.
  EXPECT_EQ(tr.rhs_evaluations, 6 * attempts + 2);
  opt.h0 = 1e-3;
  const ctl::Trajectory given = ctl::dopri45(van_der_pol, vec({2, 0}), 0.0, 20.0, opt);
  EXPECT_EQ(given.rhs_evaluations, 6 * (static_cast<int>(given.t.size()) - 1 + given.rejected_steps) + 1);
  EXPECT_NEAR(given.t(1), 1e-3, 1e-18);
  // hmax bounds every step.
  opt.h0 = 0;
  opt.hmax = 0.05;
  const ctl::Trajectory capped = ctl::dopri45(van_der_pol, vec({2, 0}), 0.0, 20.0, opt);
  const Eigen::Index N = capped.t.size();
  EXPECT_LE((capped.t.tail(N - 1) - capped.t.head(N - 1)).maxCoeff(), 0.05 + 1e-15);
  EXPECT_GE(N - 1, 400);
  // Times strictly increase and end on t1.
  EXPECT_GT((tr.t.tail(tr.t.size() - 1) - tr.t.head(tr.t.size() - 1)).minCoeff(), 0.0);
  EXPECT_EQ(tr.t(tr.t.size() - 1), 20.0);
}

TEST(Ode, CloseLoopFeedsTheInputLaw) {
  // x' = Ax + Bu with u = -Kx: the closed loop (A - BK) = -2 on a scalar, x = x0 e^{-2t}.
  const ctl::ControlledRhs f = [](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    return Eigen::VectorXd(x + 3 * u);
  };
  const ctl::InputLaw law = [](double, const Eigen::VectorXd& x) { return Eigen::VectorXd(-x); };
  const ctl::OdeRhs g = ctl::close_loop(f, law);
  const Eigen::VectorXd x = vec({1.5});
  EXPECT_DOUBLE_EQ(g(0.0, x)(0), -3.0);
  const ctl::Trajectory tr = ctl::rk4(g, x, 0.0, 1.0, 200);
  EXPECT_NEAR(tr.x(200, 0), 1.5 * std::exp(-2.0), 1e-9);
  // A time-varying law u = sin t on x' = u: x = 1 - cos t.
  const ctl::OdeRhs h = ctl::close_loop(
      [](double, const Eigen::VectorXd&, const Eigen::VectorXd& u) { return u; },
      [](double t, const Eigen::VectorXd&) { return vec({std::sin(t)}); });
  ctl::OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  const ctl::Trajectory th = ctl::dopri45(h, vec({0}), 0.0, 3.0, opt);
  EXPECT_NEAR(th.x(th.x.rows() - 1, 0), 1 - std::cos(3.0), 1e-9);
  EXPECT_THROW(ctl::close_loop(ctl::ControlledRhs(), law), ctl::ValueError);
  EXPECT_THROW(ctl::close_loop(f, ctl::InputLaw()), ctl::ValueError);
}

TEST(Ode, Rk4StepChecksItsArguments) {
  const auto wrong_size = [](double, const Eigen::VectorXd&) { return Eigen::VectorXd::Zero(3).eval(); };
  const auto nan_rhs = [](double, const Eigen::VectorXd& x) {
    return Eigen::VectorXd::Constant(x.size(), std::numeric_limits<double>::quiet_NaN()).eval();
  };
  const Eigen::VectorXd x = vec({1, 2});
  const double nan = std::nan("");
  for (const double h : {0.0, -0.1, nan, std::numeric_limits<double>::infinity()})
    EXPECT_THROW_MESSAGE(ctl::rk4_step(decay, 0.0, x, h), ctl::ValueError, "rk4_step: h must be finite and > 0");
  EXPECT_THROW_MESSAGE(ctl::rk4_step(decay, nan, x, 0.1), ctl::ValueError, "rk4_step: t must be finite");
  EXPECT_THROW_MESSAGE(ctl::rk4_step(decay, 0.0, Eigen::VectorXd(), 0.1), ctl::DimensionError, "rk4_step: x");
  EXPECT_THROW_MESSAGE(ctl::rk4_step(decay, 0.0, vec({1, nan}), 0.1), ctl::ValueError, "rk4_step: x");
  EXPECT_THROW_MESSAGE(ctl::rk4_step(ctl::OdeRhs(), 0.0, x, 0.1), ctl::ValueError, "rk4_step: f must be callable");
  EXPECT_THROW_MESSAGE(ctl::rk4_step(wrong_size, 0.0, x, 0.1), ctl::ValueError,
                       "rk4_step: f(t, x) must return a vector of size 2");
  EXPECT_THROW_MESSAGE(ctl::rk4_step(nan_rhs, 0.0, x, 0.1), ctl::ValueError,
                       "rk4_step: f(t, x) must return finite values");
}

TEST(Ode, ErrorsNameTheFunction) {
  const auto wrong_size = [](double, const Eigen::VectorXd&) { return Eigen::VectorXd::Zero(3).eval(); };
  const auto nan_at_1 = [](double t, const Eigen::VectorXd& x) {
    return t > 1.0 ? Eigen::VectorXd::Constant(x.size(), std::numeric_limits<double>::quiet_NaN()).eval() : -x;
  };
  const Eigen::VectorXd x0 = vec({1, 2});
  EXPECT_THROW_MESSAGE(ctl::rk4(wrong_size, x0, 0, 1, 10), ctl::ValueError,
                       "rk4: f(t, x) must return a vector of size 2");
  EXPECT_THROW_MESSAGE(ctl::dopri45(wrong_size, x0, 0, 1), ctl::ValueError,
                       "dopri45: f(t, x) must return a vector of size 2");
  EXPECT_THROW_MESSAGE(ctl::rk4(nan_at_1, x0, 0, 2, 10), ctl::ValueError, "rk4: f(t, x) must return finite values");
  EXPECT_THROW_MESSAGE(ctl::dopri45(nan_at_1, x0, 0, 2), ctl::ValueError, "dopri45: f(t, x) must return finite values");
  EXPECT_THROW_MESSAGE(ctl::rk4(decay, x0, 0, 1, 0), ctl::ValueError, "rk4: steps");
  EXPECT_THROW_MESSAGE(ctl::rk4(decay, x0, 1, 1, 10), ctl::ValueError, "rk4: t1");
  EXPECT_THROW_MESSAGE(ctl::dopri45(decay, x0, 2, 1), ctl::ValueError, "dopri45: t1");
  EXPECT_THROW_MESSAGE(ctl::dopri45(decay, x0, 0, std::nan("")), ctl::ValueError, "dopri45: t1");
  EXPECT_THROW_MESSAGE(ctl::rk4(decay, vec({1, std::nan("")}), 0, 1, 10), ctl::ValueError, "rk4: x0");
  EXPECT_THROW_MESSAGE(ctl::dopri45(decay, Eigen::VectorXd(), 0, 1), ctl::DimensionError, "dopri45: x0");
  EXPECT_THROW_MESSAGE(ctl::rk4(ctl::OdeRhs(), x0, 0, 1, 10), ctl::ValueError, "rk4: f");
  ctl::OdeOptions opt;
  opt.rtol = -1;
  EXPECT_THROW_MESSAGE(ctl::dopri45(decay, x0, 0, 1, opt), ctl::ValueError, "dopri45: options.rtol");
  opt = {};
  opt.t_out = vec({0.5, 0.2});
  EXPECT_THROW_MESSAGE(ctl::dopri45(decay, x0, 0, 1, opt), ctl::ValueError, "dopri45: options.t_out");
  opt.t_out = vec({0.5, 1.5});
  EXPECT_THROW_MESSAGE(ctl::dopri45(decay, x0, 0, 1, opt), ctl::ValueError, "dopri45: options.t_out");
  opt = {};
  opt.max_steps = 5;
  EXPECT_THROW_MESSAGE(ctl::dopri45(van_der_pol, x0, 0, 20, opt), ctl::ConvergenceError, "dopri45: options.max_steps");
  opt = {};
  opt.max_steps = 0;
  EXPECT_THROW_MESSAGE(ctl::dopri45(decay, x0, 0, 1, opt), ctl::ValueError, "dopri45: options.max_steps");
  // Finite-time blow-up x' = x², x(0) = 1 at t = 1: the step size collapses.
  EXPECT_THROW_MESSAGE(
      ctl::dopri45([](double, const Eigen::VectorXd& x) { return Eigen::VectorXd(x.array().square()); }, vec({1}), 0,
                   2),
      ctl::ConvergenceError, "dopri45: step size underflow at t = 1");
}

}  // namespace
