// Seeded randomised properties of the time responses and of the integrators on random stable
// models: exact closed forms through expm, the semigroup law of c2d, scaling of the automatic
// time vector, dopri45 against expm.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include <ctl/ctl.hpp>

namespace {

Eigen::MatrixXd gaussian(std::mt19937& gen, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < M.size(); ++i) M(i) = g(gen);
  return M;
}

// A random model whose poles lie in Re s <= -0.2 (A shifted by its spectral abscissa).
ctl::StateSpace random_stable(std::mt19937& gen, Eigen::Index n, Eigen::Index m, Eigen::Index p) {
  Eigen::MatrixXd A = gaussian(gen, n, n);
  const double abscissa = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().real().maxCoeff();
  A -= (abscissa + 0.2) * Eigen::MatrixXd::Identity(n, n);
  return ctl::ss(A, gaussian(gen, n, m), gaussian(gen, p, n), gaussian(gen, p, m));
}

TEST(ResponseProperty, StepAndImpulseMatchExpmClosedForms) {
  std::mt19937 gen(4242);
  std::uniform_int_distribution<int> nd(1, 8), md(1, 3);
  for (int trial = 0; trial < 60; ++trial) {
    const ctl::StateSpace sys = random_stable(gen, nd(gen), md(gen), md(gen));
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(51, 0.0, 5.0);
    const int input = static_cast<int>(sys.inputs()) - 1;
    const ctl::Response s = ctl::step(sys, t, input);
    const ctl::Response g = ctl::impulse(sys, t, input);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(sys.A);
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(sys.states(), sys.states());
    for (Eigen::Index k = 0; k < t.size(); ++k) {
      const Eigen::MatrixXd E = ctl::expm(sys.A * t(k));
      // Step: y = C A⁻¹(e^{At} - I) b + d; impulse: y = C e^{At} b.
      const Eigen::VectorXd ys = sys.C * lu.solve((E - I) * sys.B.col(input)) + sys.D.col(input);
      const Eigen::VectorXd yi = sys.C * E * sys.B.col(input);
      const double scale = 1.0 + ys.norm() + yi.norm();
      EXPECT_LT((s.y.row(k).transpose() - ys).norm(), 1e-10 * scale) << "trial " << trial << " t = " << t(k);
      EXPECT_LT((g.y.row(k).transpose() - yi).norm(), 1e-10 * scale) << "trial " << trial << " t = " << t(k);
    }
  }
}

TEST(ResponseProperty, C2dSemigroup) {
  // Exact discretization over 2T is two steps over T: Φ(2T) = Φ(T)², Γ(2T) = Φ(T)Γ(T) + Γ(T).
  std::mt19937 gen(77);
  std::uniform_int_distribution<int> nd(1, 8), md(1, 3);
  std::uniform_real_distribution<double> Td(0.01, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const ctl::StateSpace sys = random_stable(gen, nd(gen), md(gen), 1);
    const double T = Td(gen);
    const ctl::StateSpace d1 = ctl::c2d(sys, T), d2 = ctl::c2d(sys, 2 * T);
    const double scale = 1.0 + d1.A.norm() * d1.A.norm();
    EXPECT_LT((d2.A - d1.A * d1.A).norm(), 1e-13 * scale) << "trial " << trial;
    EXPECT_LT((d2.B - (d1.A * d1.B + d1.B)).norm(), 1e-13 * scale * (1.0 + d1.B.norm())) << "trial " << trial;
  }
}

TEST(ResponseProperty, DefaultTimeVectorScalesWithTime) {
  // Speeding the model up by α (A → αA, B → αB) divides tfinal by α; the vector is always uniform
  // from 0 with 100..10000 samples, and the step response has settled at its end.
  std::mt19937 gen(9);
  std::uniform_int_distribution<int> nd(1, 6);
  std::uniform_real_distribution<double> ad(0.1, 10.0);
  for (int trial = 0; trial < 60; ++trial) {
    const ctl::StateSpace sys = random_stable(gen, nd(gen), 1, 1);
    const double alpha = ad(gen);
    ctl::StateSpace fast = sys;
    fast.A *= alpha;
    fast.B *= alpha;
    const Eigen::VectorXd t = ctl::default_time_vector(sys), tf = ctl::default_time_vector(fast);
    ASSERT_GE(t.size(), 100);
    ASSERT_LE(t.size(), 10000);
    EXPECT_EQ(t(0), 0.0);
    EXPECT_NEAR(tf(tf.size() - 1), t(t.size() - 1) / alpha, 1e-9 * t(t.size() - 1) / alpha) << "trial " << trial;
    const ctl::Response r = ctl::step(sys);
    const double yfinal = (sys.D - sys.C * sys.A.partialPivLu().solve(sys.B))(0, 0);
    const double yscale = r.y.cwiseAbs().maxCoeff();
    EXPECT_LT(std::abs(r.y(r.y.rows() - 1, 0) - yfinal), 0.01 * yscale + 1e-12) << "trial " << trial;
  }
}

TEST(ResponseProperty, Dopri45MatchesExpmOnRandomLinearSystems) {
  std::mt19937 gen(31337);
  std::uniform_int_distribution<int> nd(1, 8);
  for (int trial = 0; trial < 40; ++trial) {
    const ctl::StateSpace sys = random_stable(gen, nd(gen), 1, 1);
    const Eigen::VectorXd x0 = gaussian(gen, sys.states(), 1);
    ctl::OdeOptions opt;
    opt.rtol = 1e-9;
    opt.atol = 1e-12;
    opt.t_out = Eigen::VectorXd::LinSpaced(11, 0.0, 3.0);
    const Eigen::MatrixXd A = sys.A;
    const ctl::Trajectory tr = ctl::dopri45([&A](double, const Eigen::VectorXd& x) { return Eigen::VectorXd(A * x); },
                                            x0, 0.0, 3.0, opt);
    for (Eigen::Index k = 0; k < opt.t_out.size(); ++k) {
      const Eigen::VectorXd exact = ctl::expm(A * opt.t_out(k)) * x0;
      EXPECT_LT((tr.x.row(k).transpose() - exact).norm(), 1e-7 * (1.0 + x0.norm())) << "trial " << trial;
    }
  }
}

}  // namespace
