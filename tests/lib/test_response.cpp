#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <ctl/ctl.hpp>
#include <functional>
#include <limits>
#include <string>

#include "expect_error.hpp"

namespace {

const double kPi = std::acos(-1.0);

using ctl::vec;

Eigen::MatrixXd mat(Eigen::Index r, Eigen::Index c, std::initializer_list<double> v) {
  Eigen::MatrixXd M(r, c);
  Eigen::Index i = 0;
  for (const double x : v) {
    M(i / c, i % c) = x;
    ++i;
  }
  return M;
}

// (3-17): c/(s² + as + b) as x1 = y, x2 = y'.
ctl::StateSpace second_order(double a, double b, double c = 1.0) {
  return ctl::ss(mat(2, 2, {0, 1, -b, -a}), mat(2, 1, {0, c}), mat(1, 2, {1, 0}), Eigen::MatrixXd::Zero(1, 1));
}

ctl::StateSpace first_order(double a) {
  return ctl::ss(mat(1, 1, {-a}), mat(1, 1, {1}), mat(1, 1, {1}), Eigen::MatrixXd::Zero(1, 1));
}

double max_abs_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

// Samples of a closed-form function.
Eigen::VectorXd sample(const Eigen::VectorXd& t, const std::function<double(double)>& f) {
  Eigen::VectorXd y(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) y(k) = f(t(k));
  return y;
}

// First time after `from` at which f crosses `level`, by scanning and bisection.
double first_crossing(const std::function<double(double)>& f, double level, double from, double to) {
  const int n = 200000;
  double a = from;
  for (int k = 1; k <= n; ++k) {
    const double b = from + (to - from) * k / n;
    if ((f(a) - level) * (f(b) - level) <= 0) {
      double lo = a, hi = b;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((f(lo) - level) * (f(mid) - level) <= 0 ? hi : lo) = mid;
      }
      return 0.5 * (lo + hi);
    }
    a = b;
  }
  return std::nan("");
}

// ----------------------------------------------------------------------------------------------
// (4-2) first-order step responses

TEST(Response, FirstOrderStepIsExactAtTheSamples) {
  for (const double a : {1.0, 5.0}) {
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(301, 0.0, 6.0);
    // a/(s + a): y = 1 - e^{-at}.
    const ctl::Response r = ctl::step(ctl::tf(vec({a}), vec({1, a})), t);
    const Eigen::VectorXd exact = sample(t, [a](double s) { return 1 - std::exp(-a * s); });
    EXPECT_LT(max_abs_diff(r.y.col(0), exact), 1e-13) << "a = " << a;
    // 1/(s + a) as ẋ = -ax + u: y = (1 - e^{-at})/a, and x = y.
    const ctl::Response s = ctl::step(first_order(a), t);
    EXPECT_LT(max_abs_diff(s.y.col(0), exact / a), 1e-14) << "a = " << a;
    EXPECT_LT(max_abs_diff(s.x.col(0), exact / a), 1e-14);
    EXPECT_EQ(s.u.rows(), t.size());
    EXPECT_EQ(s.u.minCoeff(), 1.0);
    EXPECT_EQ(s.t, t);
  }
}

// 演習4-2: ÿ + ẏ + y = u, u = 1, zero initial state, in three ways.
TEST(Response, Exercise4_2ThreeWaysAgree) {
  const double r3 = std::sqrt(3.0);
  const auto closed = [r3](double t) {
    return 1 - std::exp(-t / 2) * (std::cos(r3 * t / 2) + std::sin(r3 * t / 2) / r3);
  };
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(1001, 0.0, 20.0);
  const Eigen::VectorXd exact = sample(t, closed);

  // 2) step() of the transfer function 1/(s² + s + 1).
  const ctl::Response by_tf = ctl::step(ctl::tf(vec({1}), vec({1, 1, 1})), t);
  EXPECT_LT(max_abs_diff(by_tf.y.col(0), exact), 1e-12);

  // 3a) the state equation (3-17) with lsim.
  const ctl::StateSpace sys = second_order(1, 1);
  const ctl::Response by_lsim = ctl::lsim(sys, Eigen::MatrixXd::Ones(t.size(), 1), t);
  EXPECT_LT(max_abs_diff(by_lsim.y.col(0), exact), 1e-12);
  // ẏ is the second state: ẏ = e^{-t/2}·(2/√3)·sin(√3t/2).
  const Eigen::VectorXd dy = sample(t, [r3](double s) { return std::exp(-s / 2) * 2 / r3 * std::sin(r3 * s / 2); });
  EXPECT_LT(max_abs_diff(by_lsim.x.col(1), dy), 1e-12);

  // 3b) the state equation integrated by dopri45 with dense output at t.
  ctl::OdeOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  opt.t_out = t;
  const ctl::Trajectory tr = ctl::dopri45(
      [](double, const Eigen::VectorXd& x) {
        Eigen::VectorXd d(2);
        d << x(1), 1.0 - x(0) - x(1);
        return d;
      },
      Eigen::VectorXd::Zero(2), 0.0, 20.0, opt);
  EXPECT_LT(max_abs_diff(tr.x.col(0), exact), 1e-10);
  EXPECT_LT(max_abs_diff(tr.x.col(0), by_tf.y.col(0)), 1e-10);
}

// 演習4-3: step responses of 1/(s² + as + b).
TEST(Response, Exercise4_3SecondOrderClosedForms) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(801, 0.0, 16.0);
  // (4, 1): distinct real poles p₁,₂ = -2 ± √3;
  // y = 1/(p₁p₂) + e^{p₁t}/(p₁(p₁-p₂)) + e^{p₂t}/(p₂(p₂-p₁)).
  {
    const double p1 = -2 + std::sqrt(3.0), p2 = -2 - std::sqrt(3.0);
    const Eigen::VectorXd exact = sample(t, [&](double s) {
      return 1 / (p1 * p2) + std::exp(p1 * s) / (p1 * (p1 - p2)) + std::exp(p2 * s) / (p2 * (p2 - p1));
    });
    EXPECT_LT(max_abs_diff(ctl::step(ctl::tf(vec({1}), vec({1, 4, 1})), t).y.col(0), exact), 1e-12);
    EXPECT_LT(max_abs_diff(ctl::step(second_order(4, 1), t).y.col(0), exact), 1e-12);
  }
  // (2, 1): double pole at -1: y = 1 - e^{-t}(1 + t).
  {
    const Eigen::VectorXd exact = sample(t, [](double s) { return 1 - std::exp(-s) * (1 + s); });
    EXPECT_LT(max_abs_diff(ctl::step(ctl::tf(vec({1}), vec({1, 2, 1})), t).y.col(0), exact), 1e-12);
    EXPECT_LT(max_abs_diff(ctl::step(second_order(2, 1), t).y.col(0), exact), 1e-12);
  }
  // (1, 1): complex poles -1/2 ± j√3/2 (the response of 演習4-2).
  {
    const double r3 = std::sqrt(3.0);
    const Eigen::VectorXd exact = sample(t, [r3](double s) {
      return 1 - std::exp(-s / 2) * (std::cos(r3 * s / 2) + std::sin(r3 * s / 2) / r3);
    });
    EXPECT_LT(max_abs_diff(ctl::step(ctl::tf(vec({1}), vec({1, 1, 1})), t).y.col(0), exact), 1e-12);
  }
}

// (4-2) variation of constants with u = sin ωt: the forced response in closed form.
TEST(Response, SinusoidalInputMatchesVariationOfConstants) {
  const double w = 2.0;
  // First order ẋ = -ax + u, x(0) = 0: x = (a sin ωt - ω cos ωt + ω e^{-at})/(a² + ω²).
  const double a = 1.5;
  const auto first = [&](double t) {
    return (a * std::sin(w * t) - w * std::cos(w * t) + w * std::exp(-a * t)) / (a * a + w * w);
  };
  // Second order ÿ + 2ζωₙẏ + ωₙ²y = u from rest: y = |G|sin(ωt + φ) + e^{σt}(c₁cos ω_d t + c₂ sin ω_d t)
  // with G = G(jω), σ = -ζωₙ, ω_d = ωₙ√(1-ζ²), and c₁, c₂ from y(0) = ẏ(0) = 0.
  const double zeta = 0.3, wn = 1.2;
  const std::complex<double> G = 1.0 / (std::complex<double>(wn * wn - w * w, 2 * zeta * wn * w));
  const double mag = std::abs(G), phi = std::arg(G), sigma = -zeta * wn, wd = wn * std::sqrt(1 - zeta * zeta);
  const double c1 = -mag * std::sin(phi), c2 = (-mag * w * std::cos(phi) - sigma * c1) / wd;
  const auto second = [&](double t) {
    return mag * std::sin(w * t + phi) + std::exp(sigma * t) * (c1 * std::cos(wd * t) + c2 * std::sin(wd * t));
  };

  double previous_foh[2] = {0, 0}, previous_zoh[2] = {0, 0};
  for (const int N : {2001, 4001}) {
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(N, 0.0, 10.0);
    const Eigen::MatrixXd u = sample(t, [w](double s) { return std::sin(w * s); });
    const ctl::StateSpace systems[2] = {first_order(a), second_order(2 * zeta * wn, wn * wn)};
    const std::function<double(double)> exact[2] = {first, second};
    for (int i = 0; i < 2; ++i) {
      const Eigen::VectorXd ye = sample(t, exact[i]);
      const double e_foh = max_abs_diff(ctl::lsim(systems[i], u, t, {}, ctl::Hold::FOH).y.col(0), ye);
      const double e_zoh = max_abs_diff(ctl::lsim(systems[i], u, t, {}, ctl::Hold::ZOH).y.col(0), ye);
      EXPECT_LT(e_foh, 1e-5);  // ~ dt²·max|ü|/8
      EXPECT_LT(e_zoh, 1e-2);
      if (previous_foh[i] > 0) {
        // FOH is second order in the sample time, ZOH first order.
        EXPECT_NEAR(previous_foh[i] / e_foh, 4.0, 0.4) << "system " << i;
        EXPECT_NEAR(previous_zoh[i] / e_zoh, 2.0, 0.2) << "system " << i;
      }
      previous_foh[i] = e_foh;
      previous_zoh[i] = e_zoh;
    }
  }
}

// ----------------------------------------------------------------------------------------------
// c2d

TEST(Response, C2dZohDoubleIntegratorAndFirstOrder) {
  const ctl::StateSpace dint = ctl::ss(mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), mat(1, 2, {1, 0}),
                                       Eigen::MatrixXd::Zero(1, 1));
  for (const double T : {0.1, 0.5, 2.0}) {
    const ctl::StateSpace d = ctl::c2d(dint, T);
    EXPECT_DOUBLE_EQ(d.Ts, T);
    EXPECT_TRUE(d.is_discrete());
    EXPECT_LT((d.A - mat(2, 2, {1, T, 0, 1})).norm(), 1e-15);
    EXPECT_LT((d.B - mat(2, 1, {T * T / 2, T})).norm(), 1e-15);
    EXPECT_EQ(d.C, dint.C);
    EXPECT_EQ(d.D, dint.D);
  }
  for (const double a : {0.5, 3.0}) {
    const double T = 0.2;
    const ctl::StateSpace d = ctl::c2d(first_order(a), T);
    EXPECT_NEAR(d.A(0, 0), std::exp(-a * T), 1e-15);
    EXPECT_NEAR(d.B(0, 0), (1 - std::exp(-a * T)) / a, 1e-15);
  }
}

TEST(Response, C2dFohFormReproducesLsimFoh) {
  // First order ẋ = -ax + u over h: Γ1 = (1/h)∫₀ʰ e^{-a(h-s)} s ds = 1/a - (1 - e^{-ah})/(a²h), and
  // the FOH model of the shifted state ξ = x - Γ1u has B_d = Γ0 + (Φ - 1)Γ1, D_d = D + Γ1.
  {
    const double a = 1.7, h = 0.3, Phi = std::exp(-a * h), G0 = (1 - Phi) / a;
    const double G1 = 1 / a - (1 - Phi) / (a * a * h);
    const ctl::StateSpace d = ctl::c2d(first_order(a), h, ctl::Hold::FOH);
    EXPECT_NEAR(d.A(0, 0), Phi, 1e-15);
    EXPECT_NEAR(d.B(0, 0), G0 + (Phi - 1) * G1, 1e-15);
    EXPECT_NEAR(d.D(0, 0), G1, 1e-15);
    EXPECT_EQ(d.C(0, 0), 1.0);
  }
  // Stepping the discrete FOH model from ξ(0) = x(0) - Γ1u(0) gives the outputs of lsim's direct
  // triangle-hold recursion. Γ1 = (Φ - I)⁻¹(B_d,FOH - B_d,ZOH), and CΓ1 = D_d - D.
  const ctl::StateSpace sys = ctl::ss(mat(2, 2, {0, 1, -2, -0.4}), mat(2, 1, {0.5, 1}), mat(1, 2, {1, 0.3}),
                                      mat(1, 1, {0.2}));
  const double T = 0.05;
  const ctl::StateSpace d = ctl::c2d(sys, T, ctl::Hold::FOH);
  const ctl::StateSpace z = ctl::c2d(sys, T);
  EXPECT_LT((d.A - z.A).norm(), 1e-15);
  EXPECT_EQ(d.C, sys.C);
  const Eigen::MatrixXd G1 = (d.A - Eigen::MatrixXd::Identity(2, 2)).fullPivLu().solve(d.B - z.B);
  EXPECT_LT((d.D - sys.D - sys.C * G1).norm(), 1e-13);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(201, 0.0, 10.0);
  const Eigen::MatrixXd u = sample(t, [](double s) { return std::cos(1.3 * s) + 0.1 * s; });
  const Eigen::VectorXd x0 = vec({0.4, -1});
  const ctl::Response r = ctl::lsim(sys, u, t, x0, ctl::Hold::FOH);
  Eigen::VectorXd xi = x0 - G1 * u(0, 0);
  double err = 0;
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const double yk = (d.C * xi)(0, 0) + d.D(0, 0) * u(k, 0);
    err = std::max(err, std::abs(yk - r.y(k, 0)));
    xi = d.A * xi + d.B * u(k, 0);
  }
  EXPECT_LT(err, 1e-12);
}

TEST(Response, FohIsExactForRamps) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(51, 0.0, 5.0);
  const Eigen::MatrixXd ramp = t;
  // ẋ = -ax + t from rest: x = t/a - 1/a² + e^{-at}/a².
  const double a = 2.0;
  const Eigen::VectorXd exact1 = sample(t, [a](double s) { return s / a - 1 / (a * a) + std::exp(-a * s) / (a * a); });
  const ctl::Response r1 = ctl::lsim(first_order(a), ramp, t, {}, ctl::Hold::FOH);
  EXPECT_LT(max_abs_diff(r1.y.col(0), exact1), 1e-13);
  // Double integrator: y = t³/6, ẏ = t²/2.
  const ctl::StateSpace dint = ctl::ss(mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), mat(1, 2, {1, 0}),
                                       Eigen::MatrixXd::Zero(1, 1));
  const ctl::Response r2 = ctl::lsim(dint, ramp, t, {}, ctl::Hold::FOH);
  EXPECT_LT(max_abs_diff(r2.y.col(0), sample(t, [](double s) { return s * s * s / 6; })), 1e-12);
  EXPECT_LT(max_abs_diff(r2.x.col(1), sample(t, [](double s) { return s * s / 2; })), 1e-12);
  // ZOH holds the ramp as a staircase and lags behind it.
  const ctl::Response z = ctl::lsim(dint, ramp, t, {}, ctl::Hold::ZOH);
  EXPECT_GT(max_abs_diff(z.y.col(0), r2.y.col(0)), 0.1);
}

TEST(Response, ImpulseOfFirstOrderIsExponential) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(201, 0.0, 4.0);
  for (const double a : {1.0, 5.0}) {
    const Eigen::VectorXd exact = sample(t, [a](double s) { return std::exp(-a * s); });
    EXPECT_LT(max_abs_diff(ctl::impulse(first_order(a), t).y.col(0), exact), 1e-14);
    EXPECT_LT(max_abs_diff(ctl::impulse(ctl::tf(vec({1}), vec({1, a})), t).y.col(0), exact), 1e-14);
  }
  // Second order ωₙ²/(s² + 2ζωₙs + ωₙ²): g = ωₙ/√(1-ζ²)·e^{-ζωₙt} sin(ω_d t).
  const double zeta = 0.2, wn = 3.0, wd = wn * std::sqrt(1 - zeta * zeta);
  const Eigen::VectorXd g = sample(t, [&](double s) { return wn * wn / wd * std::exp(-zeta * wn * s) * std::sin(wd * s); });
  const ctl::Response r = ctl::impulse(ctl::tf(vec({wn * wn}), vec({1, 2 * zeta * wn, wn * wn})), t);
  EXPECT_LT(max_abs_diff(r.y.col(0), g), 1e-12);
  EXPECT_EQ(r.u.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Response, InitialIsExpmTimesX0) {
  const ctl::StateSpace sys = ctl::ss(mat(3, 3, {0, 1, 0, 0, 0, 1, -6, -11, -6}), mat(3, 1, {0, 0, 1}),
                                      mat(2, 3, {1, 0, 0, 0, 1, 1}), Eigen::MatrixXd::Zero(2, 1));
  const Eigen::VectorXd x0 = vec({1, -0.5, 2});
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(101, 0.0, 5.0);
  const ctl::Response r = ctl::initial(sys, x0, t);
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const Eigen::VectorXd x = ctl::expm(sys.A * t(k)) * x0;
    EXPECT_LT((r.x.row(k).transpose() - x).norm(), 1e-13 * std::max(1.0, x.norm())) << "t = " << t(k);
    EXPECT_LT((r.y.row(k).transpose() - sys.C * x).norm(), 1e-13);
  }
  // Automatic time vector: the slowest mode (-1) sets about 7 s.
  const ctl::Response a = ctl::initial(sys, x0);
  EXPECT_GT(a.t(a.t.size() - 1), 6.0);
  EXPECT_LT(a.t(a.t.size() - 1), 12.0);
  EXPECT_LT(r.x.row(r.x.rows() - 1).norm(), 0.05);
}

TEST(Response, MimoSuperpositionAndFeedthrough) {
  const ctl::StateSpace sys = ctl::ss(mat(2, 2, {-1, 0.5, -0.3, -2}), mat(2, 2, {1, 0, 0.4, 1}),
                                      mat(2, 2, {1, 0, 0.2, 1}), mat(2, 2, {0, 0.1, 0.5, 0}));
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(301, 0.0, 6.0);
  Eigen::MatrixXd u(t.size(), 2);
  u.col(0) = sample(t, [](double s) { return std::sin(s); });
  u.col(1) = sample(t, [](double s) { return 0.5 - 0.1 * s; });
  const Eigen::VectorXd x0 = vec({0.3, -0.2});
  const ctl::Response full = ctl::lsim(sys, u, t, x0, ctl::Hold::FOH);
  Eigen::MatrixXd u0 = u, u1 = u;
  u0.col(1).setZero();
  u1.col(0).setZero();
  const ctl::Response r0 = ctl::lsim(sys, u0, t, {}, ctl::Hold::FOH);
  const ctl::Response r1 = ctl::lsim(sys, u1, t, {}, ctl::Hold::FOH);
  const ctl::Response ri = ctl::initial(sys, x0, t);
  EXPECT_LT((full.y - r0.y - r1.y - ri.y).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((full.y.row(0).transpose() - (sys.C * x0 + sys.D * u.row(0).transpose())).norm(), 1e-15);
  // step() of input 1 equals lsim with a unit second input.
  Eigen::MatrixXd ustep = Eigen::MatrixXd::Zero(t.size(), 2);
  ustep.col(1).setOnes();
  EXPECT_LT((ctl::step(sys, t, 1).y - ctl::lsim(sys, ustep, t).y).cwiseAbs().maxCoeff(), 1e-15);
  // impulse of input 0 is the free response from x0 = B e₀.
  EXPECT_LT((ctl::impulse(sys, t, 0).y - ctl::initial(sys, sys.B.col(0), t).y).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Response, StartTimeNeedNotBeZero) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(101, 2.0, 4.0);
  const Eigen::VectorXd u = sample(t, [](double s) { return s; });
  const ctl::Response r = ctl::lsim(first_order(1.0), u, t, vec({0.7}), ctl::Hold::FOH);
  // ẋ = -x + t, x(2) = 0.7: x = t - 1 + (0.7 - 1)e^{-(t-2)}.
  EXPECT_LT(max_abs_diff(r.y.col(0), sample(t, [](double s) { return s - 1 - 0.3 * std::exp(-(s - 2)); })), 1e-13);
}

// ----------------------------------------------------------------------------------------------
// Automatic time vector

double tfinal_of(const Eigen::VectorXd& t) { return t(t.size() - 1); }

// 0, Ts, ..., K·Ts.
Eigen::VectorXd time_grid_of(double Ts, Eigen::Index K) {
  return Eigen::VectorXd::LinSpaced(K + 1, 0.0, static_cast<double>(K)).array() * Ts;
}
double dt_of(const Eigen::VectorXd& t) { return t(1) - t(0); }

TEST(Response, DefaultTimeVectorFirstOrder) {
  const Eigen::VectorXd t = ctl::default_time_vector(first_order(1.0));
  EXPECT_GE(tfinal_of(t), 7.0);
  EXPECT_LE(tfinal_of(t), 10.0);
  EXPECT_GE(t.size(), 100);
  EXPECT_LE(t.size(), 10000);
  EXPECT_EQ(t(0), 0.0);
  // Uniform, and the response has settled to 0.1 %.
  EXPECT_LT(((t.tail(t.size() - 1) - t.head(t.size() - 1)).array() - dt_of(t)).abs().maxCoeff(), 1e-12);
  const ctl::Response r = ctl::step(first_order(1.0));
  EXPECT_NEAR(r.y(r.y.rows() - 1, 0), 1.0, 1e-3);
  // Faster pole, shorter window.
  EXPECT_NEAR(tfinal_of(ctl::default_time_vector(first_order(10.0))), tfinal_of(t) / 10, 1e-9);
}

TEST(Response, DefaultTimeVectorUndampedModesDoNotBlowUp) {
  const double period = 2 * kPi;
  struct Case {
    const char* name;
    ctl::TransferFunction G;
    double w;  // oscillation frequency
  };
  const Case cases[] = {
      {"1/(s^2+1)", ctl::tf(vec({1}), vec({1, 0, 1})), 1.0},
      {"1/(s(s^2+1))", ctl::tf(vec({1}), vec({1, 0, 1, 0})), 1.0},
      // python-control issue #384: 60/((s+6)(s² + 11)) from a P loop around 6/((s+1)(s+2)(s+3)).
      {"issue 384", ctl::tf(vec({60}), vec({1, 6, 11, 66})), std::sqrt(11.0)},
  };
  for (const Case& c : cases) {
    const Eigen::VectorXd t = ctl::default_time_vector(ctl::tf2ss(c.G));
    const double P = period / c.w;
    EXPECT_TRUE(std::isfinite(tfinal_of(t))) << c.name;
    EXPECT_LT(tfinal_of(t), 100.0) << c.name;
    EXPECT_GE(tfinal_of(t), 2 * P) << c.name;  // a few periods
    EXPECT_GE(P / dt_of(t), 20.0) << c.name;  // ≥ 20 samples per period
    const ctl::Response r = ctl::step(c.G);
    EXPECT_TRUE(r.y.allFinite()) << c.name;
    if (std::string(c.name) == "issue 384") {
      // Octave: after the transient the output oscillates between 0.113 and 1.705.
      EXPECT_LT(r.y.maxCoeff(), 1.75);
      EXPECT_GT(r.y.maxCoeff(), 1.65);
    }
  }
  // A fast stable mode with a marginal integrator: 1/(s(s + 10)).
  const Eigen::VectorXd t = ctl::default_time_vector(ctl::tf2ss(ctl::tf(vec({1}), vec({1, 10, 0}))));
  EXPECT_TRUE(std::isfinite(tfinal_of(t)));
  EXPECT_LT(tfinal_of(t), 100.0);
  EXPECT_GE(tfinal_of(t), 0.5);
  EXPECT_LE(dt_of(t), 0.1 / 10);
}

TEST(Response, DefaultTimeVectorUnstableAndRepeatedAndHiddenModes) {
  // 1/(s - 1): until growth by e³.
  const Eigen::VectorXd tu = ctl::default_time_vector(first_order(-1.0));
  EXPECT_TRUE(std::isfinite(tfinal_of(tu)));
  EXPECT_NEAR(tfinal_of(tu), 3.0, 1e-12);
  EXPECT_EQ(tu.size(), 100);
  // 1/(s + 1)⁴ (a 4-fold pole, spread by rounding): the step settles within the window.
  const ctl::TransferFunction G4 = ctl::tf(vec({1}), vec({1, 4, 6, 4, 1}));
  const ctl::Response r4 = ctl::step(G4);
  EXPECT_NEAR(r4.y(r4.y.rows() - 1, 0), 1.0, 2e-3);
  EXPECT_LT(tfinal_of(r4.t), 40.0);
  // A slow mode that the input cannot reach does not set the window: diag(-1, -0.001), B = e₁.
  const ctl::StateSpace hidden = ctl::ss(mat(2, 2, {-1, 0, 0, -0.001}), mat(2, 1, {1, 0}), mat(1, 2, {1, 1}),
                                         Eigen::MatrixXd::Zero(1, 1));
  EXPECT_LT(tfinal_of(ctl::default_time_vector(hidden)), 10.0);
  // ... but it does for a free response that starts in it.
  EXPECT_GT(tfinal_of(ctl::initial(hidden, vec({0, 1})).t), 1000.0);
  // Widely separated modes: capped at 10000 samples.
  const ctl::StateSpace stiff = ctl::ss(mat(2, 2, {-1000, 0, 0, -0.01}), mat(2, 1, {1, 1}), mat(1, 2, {1, 1}),
                                        Eigen::MatrixXd::Zero(1, 1));
  EXPECT_EQ(ctl::default_time_vector(stiff).size(), 10000);
}

// ----------------------------------------------------------------------------------------------
// stepinfo

TEST(Response, StepinfoFirstOrderFromSamples) {
  const double a = 2.0;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(4001, 0.0, 8.0);
  const Eigen::VectorXd y = sample(t, [a](double s) { return 3 * (1 - std::exp(-a * s)); });
  const ctl::StepInfo s = ctl::stepinfo(y, t, 3.0);
  EXPECT_NEAR(s.rise_time, std::log(9.0) / a, 1e-6);      // t90 - t10
  EXPECT_NEAR(s.settling_time, std::log(50.0) / a, 1e-6);  // e^{-at} = 2 %
  EXPECT_NEAR(s.overshoot, 0.0, 1e-12);
  EXPECT_EQ(s.undershoot, 0.0);
  EXPECT_NEAR(s.peak, y.maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(s.peak_time, 8.0);
  EXPECT_DOUBLE_EQ(s.final_value, 3.0);
  EXPECT_GE(s.settling_min, 0.9 * 3.0 - 1e-3);
  // From below, never reaching 3: the supremum of y over t >= t90 is the final value itself,
  // not the last sample (issue 21).
  EXPECT_LT(y.maxCoeff(), 3.0);
  EXPECT_DOUBLE_EQ(s.settling_max, 3.0);
  // Negative final value: the same times, peak is max |y|, the infimum is the final value.
  const ctl::StepInfo n = ctl::stepinfo(-y, t, -3.0);
  EXPECT_DOUBLE_EQ(n.settling_min, -3.0);
  EXPECT_DOUBLE_EQ(n.settling_max, -s.settling_min);
  EXPECT_NEAR(n.rise_time, s.rise_time, 1e-12);
  EXPECT_NEAR(n.settling_time, s.settling_time, 1e-12);
  EXPECT_NEAR(n.peak, s.peak, 1e-15);
}

TEST(Response, StepinfoSecondOrderMatchesClosedForms) {
  for (const double zeta : {0.2, 0.5, 0.7}) {
    const double wn = 2.0, wd = wn * std::sqrt(1 - zeta * zeta), beta = std::acos(zeta);
    const double K = 1.5;
    const auto y = [&](double t) {
      return K * (1 - std::exp(-zeta * wn * t) * std::sin(wd * t + beta) / std::sqrt(1 - zeta * zeta));
    };
    const ctl::TransferFunction G = ctl::tf(vec({K * wn * wn}), vec({1, 2 * zeta * wn, wn * wn}));
    const ctl::StepInfo s = ctl::stepinfo(G);
    const double Mp = 100 * std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta));
    const double tp = kPi / wd;
    EXPECT_NEAR(s.overshoot, Mp, 1e-4) << "zeta = " << zeta;
    EXPECT_NEAR(s.peak_time, tp, 1e-4) << "zeta = " << zeta;
    EXPECT_NEAR(s.peak, K * (1 + Mp / 100), 1e-5) << "zeta = " << zeta;
    EXPECT_NEAR(s.final_value, K, 1e-12);
    EXPECT_EQ(s.undershoot, 0.0);
    // Rise and settling times against bisection on the closed form.
    const double t10 = first_crossing(y, 0.1 * K, 0, 20), t90 = first_crossing(y, 0.9 * K, 0, 20);
    EXPECT_NEAR(s.rise_time, t90 - t10, 1e-4) << "zeta = " << zeta;
    // Last exit from the 2 % band: scan backwards for the last time |y - K| = 0.02K.
    double ts = 0;
    for (double tt = 30; tt > 0; tt -= 1e-3)
      if (std::abs(y(tt) - K) > 0.02 * K) {
        const double edge = y(tt) > K ? 1.02 * K : 0.98 * K;
        ts = first_crossing(y, edge, tt, tt + 1e-3);
        break;
      }
    EXPECT_NEAR(s.settling_time, ts, 1e-4) << "zeta = " << zeta;
    EXPECT_LE(s.settling_min, K);
    EXPECT_NEAR(s.settling_max, s.peak, 1e-4);
  }
}

TEST(Response, StepinfoSettlingMaxOfAMonotoneModelIsItsDcGain) {
  // 2/((s + 1)(s + 2)): y = 1 - 2e^{-t} + e^{-2t} rises monotonically to 1 (= dcgain).
  const ctl::StepInfo s = ctl::stepinfo(ctl::tf(vec({2}), vec({1, 3, 2})));
  EXPECT_DOUBLE_EQ(s.settling_max, 1.0);
  EXPECT_NEAR(s.overshoot, 0.0, 1e-12);
  // settling_min is the response at the 90 % crossing, which is the smallest value after it.
  EXPECT_NEAR(s.settling_min, 0.9, 1e-3);
  EXPECT_GE(s.settling_min, 0.9);
}

TEST(Response, StepinfoNearlyCancelledSlowPairKeepsTheFastTimes) {
  // python-control issue 440: a slow pole-zero pair that nearly cancels made the automatic grid
  // span its 7 time constants (7000 s) in at most 10000 samples, a step of 0.7 s against the
  // fast mode's time constant of 1 s. G0 = 4/(s² + 2s + 4) (ζ = 0.5, ωn = 2) times the unit-DC
  // pair (p/z)(s + z)/(s + p), p = 1e-3, z = p(1 + 1e-4): its tail is 1e-4 of the step, far
  // inside the 2 % band, so the times must be those of G0 (within 1 %).
  const ctl::TransferFunction G0 = ctl::tf(vec({4}), vec({1, 2, 4}));
  const double p = 1e-3, z = p * (1 + 1e-4);
  const ctl::TransferFunction pair = ctl::tf(vec({p / z, p}), vec({1, p}));
  const ctl::TransferFunction G = ctl::series(pair, G0);
  const ctl::StepInfo s0 = ctl::stepinfo(G0), s = ctl::stepinfo(G);
  EXPECT_NEAR(s.rise_time, s0.rise_time, 0.01 * s0.rise_time);
  EXPECT_NEAR(s.settling_time, s0.settling_time, 0.01 * s0.settling_time);
  EXPECT_NEAR(s.peak_time, s0.peak_time, 0.01 * s0.peak_time);
  EXPECT_NEAR(s.overshoot, s0.overshoot, 0.01 * s0.overshoot);
  // G0's own times against its closed form y = 1 - e^{-t} sin(√3 t + π/3)/(√3/2).
  const auto y0 = [](double t) { return 1 - std::exp(-t) * std::sin(std::sqrt(3.0) * t + kPi / 3) / (std::sqrt(3.0) / 2); };
  EXPECT_NEAR(s0.rise_time, first_crossing(y0, 0.9, 0, 10) - first_crossing(y0, 0.1, 0, 10), 1e-4);
  EXPECT_NEAR(s0.peak_time, kPi / std::sqrt(3.0), 1e-4);
  // The automatic grid of step() resolves the fast mode: at least 20 samples per time constant.
  const Eigen::VectorXd t = ctl::default_time_vector(ctl::tf2ss(G));
  EXPECT_LE(t(1) - t(0), 1.0 / 20 + 1e-12);
  EXPECT_NEAR(tfinal_of(t), tfinal_of(ctl::default_time_vector(ctl::tf2ss(G0))), 1e-9);
}

TEST(Response, StepinfoUndershootOfNonMinimumPhase) {
  // (1 - s)/(s + 1)², a zero in the right half plane: the step first goes the wrong way.
  const ctl::TransferFunction G = ctl::tf(vec({-1, 1}), vec({1, 2, 1}));
  // Y = (1 - s)/(s(s+1)²) ⇒ y = 1 - e^{-t} - 2t e^{-t}; minimum at t = 1/2: 1 - 2e^{-1/2}.
  const ctl::StepInfo s = ctl::stepinfo(G);
  EXPECT_NEAR(s.undershoot, -100 * (1 - 2 * std::exp(-0.5)), 1e-4);
  EXPECT_NEAR(s.overshoot, 0.0, 1e-9);
}

TEST(Response, StepinfoErrors) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(10, 0, 1);
  EXPECT_THROW(ctl::stepinfo(t, t, 0.0), ctl::ValueError);
  EXPECT_THROW(ctl::stepinfo(t, t, std::nan("")), ctl::ValueError);
  EXPECT_THROW(ctl::stepinfo(Eigen::VectorXd::Ones(9), t, 1.0), ctl::DimensionError);
  EXPECT_THROW(ctl::stepinfo(t, vec({0, 1, 1, 2, 3, 4, 5, 6, 7, 8}), 1.0), ctl::ValueError);
  EXPECT_THROW_MESSAGE(ctl::stepinfo(ctl::tf(vec({1}), vec({1, 0, 1}))), ctl::StructureError, "stepinfo");
  EXPECT_THROW(ctl::stepinfo(ctl::tf(vec({1}), vec({1, -1}))), ctl::StructureError);
  // Not settled inside the data: NaN (MATLAB's convention).
  const Eigen::VectorXd y = sample(t, [](double s) { return 1 - std::exp(-s); });
  EXPECT_TRUE(std::isnan(ctl::stepinfo(y, t, 1.0).settling_time));
}

// ----------------------------------------------------------------------------------------------
// Argument checks

TEST(Response, TimeGridIsZeroToTEndInStepsOfDt) {
  const Eigen::VectorXd quarters = ctl::time_grid(1.0, 0.25), one_step = ctl::time_grid(2.0, 2.0);
  ASSERT_EQ(quarters.size(), 5);
  EXPECT_EQ(quarters, vec({0, 0.25, 0.5, 0.75, 1}));
  ASSERT_EQ(one_step.size(), 2);
  EXPECT_EQ(one_step, vec({0, 2}));
  const Eigen::VectorXd t = ctl::time_grid(20.0, 0.005);  // 0.005 is not a binary fraction
  ASSERT_EQ(t.size(), 4001);
  EXPECT_EQ(t(0), 0.0);
  EXPECT_EQ(t(4000), 20.0);
  for (Eigen::Index k = 0; k < t.size(); ++k) EXPECT_NEAR(t(k), 0.005 * static_cast<double>(k), 1e-13) << k;
  EXPECT_EQ(ctl::time_grid(1.0, 1e-6).size(), 1000001);  // the most steps allowed
}

TEST(Response, TimeGridChecksItsArguments) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {0.0, -1.0, nan, inf}) {
    EXPECT_THROW_MESSAGE(ctl::time_grid(bad, 0.1), ctl::ValueError, "time_grid: t_end must be finite and > 0");
    EXPECT_THROW_MESSAGE(ctl::time_grid(1.0, bad), ctl::ValueError, "time_grid: dt must be finite and > 0");
  }
  EXPECT_THROW_MESSAGE(ctl::time_grid(1.0, 0.3), ctl::ValueError, "time_grid: t_end must be a multiple of dt");
  EXPECT_THROW_MESSAGE(ctl::time_grid(1.0, 1e-7), ctl::ValueError, "time_grid: dt must give at most 1e6 steps");
}

TEST(Response, ArgumentErrorsNameTheFunction) {
  const ctl::StateSpace sys = second_order(1, 1);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0, 1);
  const Eigen::MatrixXd u = Eigen::MatrixXd::Ones(11, 1);
  EXPECT_THROW_MESSAGE(ctl::lsim(sys, Eigen::MatrixXd::Ones(10, 1), t), ctl::DimensionError, "lsim: u");
  EXPECT_THROW_MESSAGE(ctl::lsim(sys, Eigen::MatrixXd::Ones(11, 2), t), ctl::DimensionError, "lsim: u");
  EXPECT_THROW_MESSAGE(ctl::lsim(sys, u, t, vec({1, 2, 3})), ctl::DimensionError, "lsim: x0");
  Eigen::VectorXd bad = t;
  bad(5) += 0.01;
  EXPECT_THROW_MESSAGE(ctl::lsim(sys, u, bad), ctl::ValueError, "lsim: t must be uniformly spaced");
  EXPECT_THROW_MESSAGE(ctl::lsim(sys, u, Eigen::VectorXd(-t)), ctl::ValueError, "lsim: t must be increasing");
  EXPECT_THROW_MESSAGE(ctl::lsim(sys, Eigen::MatrixXd::Ones(1, 1), vec({0})), ctl::DimensionError, "lsim: t");
  Eigen::MatrixXd unan = u;
  unan(3, 0) = std::nan("");
  EXPECT_THROW_MESSAGE(ctl::lsim(sys, unan, t), ctl::ValueError, "lsim: u");
  EXPECT_THROW_MESSAGE(ctl::c2d(sys, 0.0), ctl::ValueError, "c2d: Ts");
  EXPECT_THROW_MESSAGE(ctl::c2d(sys, -1.0), ctl::ValueError, "c2d: Ts");
  const ctl::StateSpace d = ctl::c2d(sys, 0.1);
  EXPECT_THROW_MESSAGE(ctl::c2d(d, 0.1), ctl::ValueError, "c2d: sys must be continuous");
  EXPECT_THROW_MESSAGE(ctl::step(d, Eigen::VectorXd::LinSpaced(11, 0.0, 0.5)), ctl::ValueError,
                       "step: t must advance by the sample time");
  EXPECT_THROW_MESSAGE(ctl::step(sys, t, 1), ctl::DimensionError, "step: input");
  EXPECT_THROW_MESSAGE(ctl::impulse(sys, t, -1), ctl::DimensionError, "impulse: input");
  EXPECT_THROW_MESSAGE(ctl::initial(sys, vec({1})), ctl::DimensionError, "initial: x0");
  ctl::StateSpace broken = sys;
  broken.B = Eigen::MatrixXd::Ones(3, 1);
  EXPECT_THROW_MESSAGE(ctl::default_time_vector(broken), ctl::DimensionError, "default_time_vector: sys.B");
  // Improper G is rejected by the realization.
  EXPECT_THROW(ctl::step(ctl::tf(vec({1, 0}), vec({1}))), ctl::ValueError);
}

}  // namespace

namespace {

TEST(Response, LsimMatchesTheModalClosedFormSmallAndLarge) {
  // ẋ = diag(-1, ..., -n)x + 1·u, y = 1'x, u = 1: y(t) = Σᵢ (1 - e^{-it})/i and xᵢ(t) = (1 - e^{-it})/i
  // (ZOH is exact for a constant input). n = 3 runs the fixed-size recursion, n = 12 the dynamic one.
  for (const Eigen::Index n : {3, 12}) {
    const Eigen::VectorXd rates = Eigen::VectorXd::LinSpaced(n, 1.0, static_cast<double>(n));
    const ctl::StateSpace sys = ctl::ss(Eigen::MatrixXd((-rates).asDiagonal()), Eigen::MatrixXd::Ones(n, 1),
                                        Eigen::MatrixXd::Ones(1, n), Eigen::MatrixXd::Zero(1, 1));
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(501, 0.0, 5.0);
    const ctl::Response r = ctl::lsim(sys, Eigen::MatrixXd::Ones(t.size(), 1), t);
    double worst = 0;
    for (Eigen::Index k = 0; k < t.size(); ++k) {
      double y = 0;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double xi = (1 - std::exp(-rates(i) * t(k))) / rates(i);
        worst = std::max(worst, std::abs(r.x(k, i) - xi));
        y += xi;
      }
      worst = std::max(worst, std::abs(r.y(k, 0) - y));
    }
    EXPECT_LT(worst, 1e-13) << "n = " << n;
  }
}

}  // namespace

// ----------------------------------------------------------------------------------------------
// Discrete models: x[k+1] = Ax[k] + Bu[k] on t = k·Ts

namespace {

// y[k] of x[k+1] = Ax[k] + Bu[k], y[k] = Cx[k] + Du[k] by the plain loop (u row k at sample k).
Eigen::MatrixXd recursion(const ctl::StateSpace& d, const Eigen::MatrixXd& u, Eigen::VectorXd x) {
  Eigen::MatrixXd y(u.rows(), d.outputs());
  for (Eigen::Index k = 0; k < u.rows(); ++k) {
    y.row(k) = (d.C * x + d.D * u.row(k).transpose()).transpose();
    x = d.A * x + d.B * u.row(k).transpose();
  }
  return y;
}

TEST(DiscreteResponse, ZohStepIsTheContinuousStepSampled) {
  // Two inputs, two outputs, a lightly damped pair and a real pole: with a step held by the ZOH
  // the sampled model is exact at t = kTs.
  const ctl::StateSpace sys = ctl::ss(mat(3, 3, {0, 1, 0, -4, -0.6, 1, 0, 0, -2}), mat(3, 2, {0, 0, 1, 0, 0.5, 1}),
                                      mat(2, 3, {1, 0, 0, 0, 1, 1}), mat(2, 2, {0, 0, 0.3, 0}));
  const double Ts = 0.1;
  const ctl::StateSpace d = ctl::c2d(sys, Ts);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(301, 0.0, 30.0);
  for (int input = 0; input < 2; ++input) {
    const ctl::Response rd = ctl::step(d, t, input), rc = ctl::step(sys, t, input);
    EXPECT_LT((rd.y - rc.y).cwiseAbs().maxCoeff(), 1e-12) << "input " << input;
    EXPECT_LT((rd.x - rc.x).cwiseAbs().maxCoeff(), 1e-12) << "input " << input;
  }
  // The automatic time vector is k·Ts and covers the settling of the slowest mode (σ = -0.3).
  const ctl::Response ra = ctl::step(d);
  for (Eigen::Index k = 0; k < ra.t.size(); ++k) EXPECT_DOUBLE_EQ(ra.t(k), k * Ts);
  EXPECT_GE(tfinal_of(ra.t), 7.0 / 0.3 - Ts);
  // First order, closed form: y[k] = (1 - e^{-akTs})/a.
  const ctl::Response r1 = ctl::step(ctl::c2d(first_order(2.0), 0.25), time_grid_of(0.25, 40));
  for (Eigen::Index k = 0; k < r1.t.size(); ++k) EXPECT_NEAR(r1.y(k, 0), (1 - std::exp(-2.0 * 0.25 * k)) / 2, 1e-15);
}

TEST(DiscreteResponse, LsimAndInitialRunTheRecursion) {
  const ctl::StateSpace d = ctl::ss(mat(2, 2, {0.9, 0.2, -0.1, 0.7}), mat(2, 1, {1, 0.5}), mat(1, 2, {1, -1}),
                                    mat(1, 1, {0.25}), 0.01);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(200, 0.0, 1.99);
  const Eigen::MatrixXd u = t.array().sin().matrix() * 3.0;
  const Eigen::VectorXd x0 = vec({1, -2});
  const ctl::Response r = ctl::lsim(d, u, t, x0);
  EXPECT_LT((r.y - recursion(d, u, x0)).cwiseAbs().maxCoeff(), 1e-13);
  const ctl::Response f = ctl::initial(d, x0, t);
  EXPECT_LT((f.y - recursion(d, Eigen::MatrixXd::Zero(t.size(), 1), x0)).cwiseAbs().maxCoeff(), 1e-14);
  // Starting at another multiple of Ts is the same sequence.
  const Eigen::VectorXd later = t.array() + 0.5;
  EXPECT_LT((ctl::lsim(d, u, later, x0).y - r.y).cwiseAbs().maxCoeff(), 0.0 + 1e-15);
  // t must be k·Ts; an FOH makes no sense for a sequence.
  EXPECT_THROW_MESSAGE(ctl::lsim(d, u, Eigen::VectorXd(t * 1.5), x0), ctl::ValueError, "lsim: t must advance by the sample time");
  EXPECT_THROW_MESSAGE(ctl::lsim(d, u, Eigen::VectorXd(t.array() + 0.005), x0), ctl::ValueError,
                       "lsim: t must start at a multiple");
  EXPECT_THROW_MESSAGE(ctl::lsim(d, u, t, x0, ctl::Hold::FOH), ctl::ValueError, "lsim: hold must be ZOH");
}

TEST(DiscreteResponse, ImpulseIsTheUnitAreaPulse) {
  // MATLAB's discrete impulse: u[0] = 1/Ts. Of the impulse-invariant model it is the continuous
  // impulse response sampled: h(kTs) = C e^{AkTs} B.
  const ctl::StateSpace sys = second_order(0.8, 5.0, 2.0);
  const double Ts = 0.05;
  const ctl::StateSpace d = ctl::c2d(sys, Ts, ctl::C2dMethod::Impulse);
  const Eigen::VectorXd t = time_grid_of(Ts, 200);
  const ctl::Response rd = ctl::impulse(d, t);
  EXPECT_DOUBLE_EQ(rd.u(0, 0), 1.0 / Ts);
  EXPECT_EQ(rd.u.bottomRows(t.size() - 1).cwiseAbs().maxCoeff(), 0.0);
  // 2/(s² + 0.8s + 5): h(t) = (2/ωd)e^{-0.4t} sin(ωd t), ωd = √(5 - 0.16).
  const double wd = std::sqrt(5.0 - 0.16);
  for (Eigen::Index k = 0; k < t.size(); ++k)
    EXPECT_NEAR(rd.y(k, 0), 2 / wd * std::exp(-0.4 * t(k)) * std::sin(wd * t(k)), 1e-12) << "k = " << k;
}

TEST(DiscreteResponse, StepinfoOfASampledSecondOrder) {
  // ZOH at Ts = 0.01 of 4/(s² + 2s + 4): the samples are exact, so the characteristics are the
  // continuous closed forms up to the interpolation between samples (and the peak's parabola).
  const ctl::TransferFunction G = ctl::tf(vec({4}), vec({1, 2, 4}));
  const double Ts = 0.01;
  const ctl::TransferFunction Gd = ctl::c2d(G, Ts);
  EXPECT_DOUBLE_EQ(Gd.Ts, Ts);
  const ctl::StepInfo sd = ctl::stepinfo(Gd), sc = ctl::stepinfo(G);
  const double zeta = 0.5;
  EXPECT_NEAR(sd.overshoot, 100 * std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)), 1e-3);
  EXPECT_NEAR(sd.peak_time, kPi / std::sqrt(3.0), 1e-3);
  EXPECT_NEAR(sd.rise_time, sc.rise_time, 1e-4);
  EXPECT_NEAR(sd.settling_time, sc.settling_time, 1e-4);
  EXPECT_NEAR(sd.final_value, 1.0, 1e-12);
  // An unstable discrete model has no final value.
  EXPECT_THROW_MESSAGE(ctl::stepinfo(ctl::tf(vec({1}), vec({1, -1.1}), 0.1)), ctl::StructureError, "stepinfo");
}

TEST(DiscreteResponse, DeadbeatModelsSettleInNSamples) {
  // A = shift (nilpotent): every mode at z = 0, the step is final after n = 3 samples.
  const ctl::StateSpace d = ctl::ss(mat(3, 3, {0, 1, 0, 0, 0, 1, 0, 0, 0}), mat(3, 1, {0, 0, 1}), mat(1, 3, {1, 1, 1}),
                                    mat(1, 1, {0}), 0.5);
  const ctl::Response r = ctl::step(d);
  EXPECT_GE(r.t.size(), 20);
  EXPECT_DOUBLE_EQ(r.t(1), 0.5);
  // y = 0, 1, 2, 3, 3, 3, ...
  for (Eigen::Index k = 0; k < r.t.size(); ++k) EXPECT_DOUBLE_EQ(r.y(k, 0), static_cast<double>(std::min<Eigen::Index>(k, 3)));
}

}  // namespace
