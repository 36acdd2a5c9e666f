// solve_ocp (direct collocation + Ipopt) against optimal-control problems with closed-form or
// independently computed solutions: minimum-energy and minimum-time double integrators, a
// scalar problem with a hyperbolic solution (for the orders of convergence), and the
// finite-horizon LQ problem against the Riccati differential equation and the LQR (8-16)-(8-19).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "ctl/collocation.hpp"
#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/ode.hpp"
#include "ctl/regulator.hpp"

namespace {

using ctl::Collocation;
using Eigen::MatrixXd;
using Eigen::VectorXd;
const double inf = std::numeric_limits<double>::infinity();

template <class X>
using Vec = Eigen::Matrix<typename std::decay_t<X>::Scalar, Eigen::Dynamic, 1>;

using ctl::vec;

const char* name(Collocation m) { return m == Collocation::trapezoidal ? "trapezoidal" : "Hermite-Simpson"; }

// x₁' = x₂, x₂' = u.
auto double_integrator = [](const auto& x, const auto& u) {
  Vec<decltype(x)> dx(2);
  dx << x[1], u[0];
  return dx;
};
auto input_energy = [](const auto&, const auto& u) { return u[0] * u[0]; };

ctl::OcpProblem rest_to_rest(double T, int N, Collocation method) {
  ctl::OcpProblem p;
  p.x0 = vec({0, 0});
  p.xf_lower = p.xf_upper = vec({1, 0});
  p.T = T;
  p.N = N;
  p.method = method;
  return p;
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

TEST(Collocation, MinimumEnergyDoubleIntegrator) {
  // u(t) = 6/T² - 12t/T³, J = ∫u² dt = 12/T³ (x cubic, u linear in t).
  const double T = 2.0;
  auto u_exact = [T](double t) { return 6 / (T * T) - 12 * t / (T * T * T); };
  const double J = 12 / (T * T * T);
  for (Collocation method : {Collocation::trapezoidal, Collocation::hermite_simpson}) {
    std::vector<double> cost_err, u_err, u_end_err;
    for (int N : {10, 20, 40}) {
      const ctl::OcpResult r = ctl::solve_ocp(rest_to_rest(T, N, method), double_integrator, input_energy);
      ASSERT_EQ(r.nlp.status, ctl::NlpStatus::solved) << r.nlp.message;
      EXPECT_LT(r.nlp.constraint_violation, 1e-9);
      EXPECT_NEAR(r.X(N, 0), 1.0, 1e-12);  // x(T) fixed by bounds
      EXPECT_NEAR(r.X(0, 1), 0.0, 1e-12);
      double e = 0, e_end = 0;  // interior nodes, end nodes
      for (int k = 0; k <= N; ++k) {
        const double ek = std::abs(r.U(k, 0) - u_exact(r.t[k]));
        if (k == 0 || k == N)
          e_end = std::max(e_end, ek);
        else
          e = std::max(e, ek);
      }
      cost_err.push_back(std::abs(r.cost - J));
      u_err.push_back(e);
      u_end_err.push_back(e_end);
      std::printf("[ measured ] min-energy %s N = %d: |J - 12/T³| = %.3g, max |u - u*| interior nodes %.3g, end nodes %.3g, "
                  "%d iterations, %.3f s\n",
                  name(method), N, cost_err.back(), e, e_end, r.nlp.iterations, r.nlp.solve_seconds);
    }
    if (method == Collocation::trapezoidal) {
      // Second order in the cost and at the interior nodes; the end nodes' controls converge
      // more slowly (the trapezoid's discrete adjoint is inconsistent at the ends).
      EXPECT_LT(cost_err[0], 0.05 * J);
      EXPECT_NEAR(order(cost_err[0], cost_err[1]), 2.0, 0.15);
      EXPECT_NEAR(order(cost_err[1], cost_err[2]), 2.0, 0.15);
      EXPECT_NEAR(order(u_err[0], u_err[1]), 2.0, 0.3);
      EXPECT_NEAR(order(u_err[1], u_err[2]), 2.0, 0.3);
      EXPECT_LT(u_err[2], 0.005);
      EXPECT_LT(u_end_err[2], u_end_err[1]);
      EXPECT_LT(u_end_err[1], u_end_err[0]);
    } else {
      // The solution is a cubic x(t) with linear u: Hermite interpolation and Simpson's rule are
      // exact for it, so Hermite-Simpson reproduces it up to the solver's tolerance at every N.
      for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_LT(cost_err[i], 1e-8 * J);
        EXPECT_LT(std::max(u_err[i], u_end_err[i]), 1e-6);
      }
    }
  }
}

TEST(Collocation, ControlBetweenTheNodes) {
  const double T = 2.0;
  auto u_exact = [T](double t) { return 6 / (T * T) - 12 * t / (T * T * T); };
  const ctl::OcpResult hs = ctl::solve_ocp(rest_to_rest(T, 8, Collocation::hermite_simpson), double_integrator, input_energy);
  ASSERT_TRUE(hs.nlp.success()) << hs.nlp.message;
  ASSERT_EQ(hs.U_mid.rows(), 8);
  EXPECT_NEAR(hs.t_mid[0], T / 16, 1e-15);
  for (double t : {0.0, 0.1, 0.37, 1.0, 1.55, 2.0}) EXPECT_NEAR(ctl::ocp_control(hs, t)[0], u_exact(t), 1e-6) << t;
  EXPECT_NEAR(ctl::ocp_control(hs, hs.t_mid[3])[0], hs.U_mid(3, 0), 1e-14);  // the quadratic passes u_mid
  const ctl::OcpResult tr = ctl::solve_ocp(rest_to_rest(T, 8, Collocation::trapezoidal), double_integrator, input_energy);
  ASSERT_TRUE(tr.nlp.success()) << tr.nlp.message;
  const double t = 0.3;  // between nodes 1 (0.25) and 2 (0.5): linear interpolation
  EXPECT_NEAR(ctl::ocp_control(tr, t)[0], 0.8 * tr.U(1, 0) + 0.2 * tr.U(2, 0), 1e-14);
  EXPECT_NEAR(ctl::ocp_control(tr, T)[0], tr.U(8, 0), 1e-14);
  EXPECT_THROW(ctl::ocp_control(tr, T + 0.1), ctl::ValueError);
  EXPECT_THROW(ctl::ocp_control(tr, -0.1), ctl::ValueError);
  EXPECT_THROW(ctl::ocp_control(ctl::OcpResult{}, 0.0), ctl::ValueError);
}

TEST(Collocation, OrdersOfConvergenceTrapezoidVersusHermiteSimpson) {
  // x' = u, min ∫(x² + u²)dt, x(0) = 1, x(T) = 0: x = sinh(T - t)/sinh T, u = -cosh(T - t)/sinh T,
  // J = coth T (the Euler-Lagrange equation x'' = x).
  const double T = 1.0;
  auto f = [](const auto&, const auto& u) { return Vec<decltype(u)>(u); };
  auto l = [](const auto& x, const auto& u) { return x[0] * x[0] + u[0] * u[0]; };
  const double J = std::cosh(T) / std::sinh(T);
  auto u_exact = [T](double t) { return -std::cosh(T - t) / std::sinh(T); };
  for (Collocation method : {Collocation::trapezoidal, Collocation::hermite_simpson}) {
    std::vector<double> cost_err, u_err;
    for (int N : {10, 20, 40}) {
      ctl::OcpProblem p;
      p.x0 = vec({1});
      p.xf_lower = p.xf_upper = vec({0});
      p.T = T;
      p.N = N;
      p.method = method;
      p.exact_hessian = true;
      p.nlp.tolerance = 1e-12;
      const ctl::OcpResult r = ctl::solve_ocp(p, f, l);
      ASSERT_EQ(r.nlp.status, ctl::NlpStatus::solved) << r.nlp.message;
      double e = 0;
      for (int k = 0; k <= N; ++k) e = std::max(e, std::abs(r.U(k, 0) - u_exact(r.t[k])));
      cost_err.push_back(std::abs(r.cost - J));
      u_err.push_back(e);
      std::printf("[ measured ] x'=u, x²+u² %s N = %d: |J - coth T| = %.3g, max |u - u*| at the nodes = %.3g, %d iterations\n",
                  name(method), N, cost_err.back(), e, r.nlp.iterations);
    }
    const double o1 = order(cost_err[0], cost_err[1]), o2 = order(cost_err[1], cost_err[2]);
    const double ou = order(u_err[1], u_err[2]);
    std::printf("[ measured ] %s observed orders: cost %.3f, %.3f; u %.3f\n", name(method), o1, o2, ou);
    // The cost converges at the method's order (2, 4); the nodal controls one order lower here
    // (1 and 2: the largest error sits at the end nodes).
    const double expected = method == Collocation::trapezoidal ? 2.0 : 4.0;
    EXPECT_NEAR(o1, expected, 0.2);
    EXPECT_NEAR(o2, expected, 0.2);
    EXPECT_NEAR(ou, expected / 2, 0.2);
    if (method == Collocation::hermite_simpson) {
      EXPECT_LT(cost_err[2], 1e-8);
      EXPECT_LT(cost_err[2], cost_err.front() / 200);  // two halvings: 16² = 256 times better
    }
  }
}

TEST(Collocation, MinimumTimeBangBang) {
  // x'' = u, |u| <= 1, (0, 0) → (d, 0) in least time: T* = 2√d, u = +1 then -1 (switch at T/2).
  auto zero = [](const auto& x, const auto&) { return typename std::decay_t<decltype(x)>::Scalar(0.0); };
  for (Collocation method : {Collocation::trapezoidal, Collocation::hermite_simpson}) {
    for (double d : {1.0, 2.25}) {
      ctl::OcpProblem p;
      p.x0 = vec({0, 0});
      p.xf_lower = p.xf_upper = vec({d, 0});
      p.u_lower = vec({-1});
      p.u_upper = vec({1});
      p.free_final_time = true;
      p.T = 5.0;
      p.T_min = 0.1;
      p.T_max = 20;
      p.time_weight = 1.0;
      p.N = 40;
      p.method = method;
      p.exact_hessian = true;
      const ctl::OcpResult r = ctl::solve_ocp(p, double_integrator, zero);
      ASSERT_TRUE(r.nlp.success()) << r.nlp.message;
      std::printf("[ measured ] minimum time %s d = %.2f: T = %.8f (2√d = %.8f), %d iterations\n", name(method), d, r.T,
                  2 * std::sqrt(d), r.nlp.iterations);
      const double T_star = 2 * std::sqrt(d), h = r.T / p.N;
      // The switch of u from +1 to -1 is smeared over one interval: the trapezoid's T is long by
      // about T*/N², Hermite-Simpson's is exact to the solver's tolerance.
      if (method == Collocation::trapezoidal) {
        EXPECT_NEAR(r.T / T_star - 1, 1.0 / (p.N * p.N), 0.05 / (p.N * p.N));
      } else {
        EXPECT_NEAR(r.T, T_star, 1e-6 * T_star);
      }
      EXPECT_NEAR(r.cost, r.T, 1e-12);
      EXPECT_NEAR(r.U(1, 0), 1.0, 1e-6);       // accelerate...
      EXPECT_NEAR(r.U(p.N - 1, 0), -1.0, 1e-6);  // ...then brake
      EXPECT_NEAR(r.X.col(1).maxCoeff(), std::sqrt(d), h * std::sqrt(d));  // top speed √d, near T/2
    }
  }
}

// P(0) of the Riccati differential equation -P' = A'P + PA - PBR⁻¹B'P + Q, P(T) = 0, by RK4
// backwards in time (τ = T - t): the exact finite-horizon cost is x0'P(0)x0.
MatrixXd riccati_P0(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, double T) {
  const Eigen::Index n = A.rows();
  const MatrixXd BRB = B * R.inverse() * B.transpose();
  auto rhs = [&](double, const VectorXd& p) {
    const MatrixXd P = Eigen::Map<const MatrixXd>(p.data(), n, n);
    const MatrixXd dP = A.transpose() * P + P * A - P * BRB * P + Q;
    return VectorXd(Eigen::Map<const VectorXd>(dP.data(), n * n));
  };
  const ctl::Trajectory tr = ctl::rk4(rhs, VectorXd::Zero(n * n), 0.0, T, static_cast<int>(400 * T));
  const VectorXd last = tr.x.row(tr.x.rows() - 1).transpose();
  return Eigen::Map<const MatrixXd>(last.data(), n, n);
}

TEST(Collocation, FiniteHorizonLqApproachesTheLqr) {
  // Double integrator, Q = diag(1, 0), R = 1: S = [√2 1; 1 √2], K = (1 √2) in closed form, so
  // from x0 = (1, 0) the LQR's cost is x0'Sx0 = √2 and u(0) = -Kx0 = -1; the closed-loop poles
  // (-1 ± j)/√2 make the finite-horizon gap fall like e^{-√2 T}.
  MatrixXd A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  Q << 1, 0, 0, 0;
  R << 1;
  const VectorXd x0 = vec({1, 0});
  const ctl::LqrResult lqr = ctl::lqr(A, B, Q, R);
  MatrixXd S(2, 2);
  S << std::sqrt(2.0), 1, 1, std::sqrt(2.0);
  ASSERT_LT((lqr.S - S).cwiseAbs().maxCoeff(), 1e-12);
  const double J_inf = x0.dot(lqr.S * x0);
  const double u_inf = -(lqr.K * x0)(0);
  auto f = [A, B](const auto& x, const auto& u) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    return Vec<decltype(x)>(A.cast<S>() * x + B.cast<S>() * u);
  };
  auto l = [Q, R](const auto& x, const auto& u) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    return S((x.transpose() * Q.cast<S>() * x).value() + (u.transpose() * R.cast<S>() * u).value());
  };
  const double h = 0.05;
  std::vector<double> gaps, u_gaps;
  for (double T : {2.0, 5.0, 10.0}) {
    ctl::OcpProblem p;
    p.x0 = x0;
    p.T = T;
    p.N = static_cast<int>(std::lround(T / h));
    p.method = Collocation::hermite_simpson;
    p.exact_hessian = true;
    p.nlp.tolerance = 1e-10;
    const ctl::OcpResult r = ctl::solve_ocp(p, f, l);
    ASSERT_EQ(r.nlp.status, ctl::NlpStatus::solved) << r.nlp.message;
    const MatrixXd P0 = riccati_P0(A, B, Q, R, T);
    const double J_T = x0.dot(P0 * x0);
    const double u0_T = -(R.inverse() * B.transpose() * P0 * x0)(0);
    // The transcription solves the finite-horizon problem: the cost to O(h⁴), the end node's
    // control to O(h²) (measured 0.17 h² on another system; allow h²).
    EXPECT_NEAR(r.cost, J_T, 1e-7 * J_T) << T;
    EXPECT_NEAR(r.U(0, 0), u0_T, h * h) << T;
    gaps.push_back((J_inf - r.cost) / J_inf);
    u_gaps.push_back(std::abs(r.U(0, 0) - u_inf));
    std::printf("[ measured ] LQ T = %4.1f: NLP J = %.10f, Riccati DE J_T = %.10f, x0'Sx0 = %.10f, gap %.3e, "
                "u(0) = %.8f (Riccati DE %.8f) vs -Kx0 = %.8f, %d iterations, %.3f s\n",
                T, r.cost, J_T, J_inf, gaps.back(), r.U(0, 0), u0_T, u_inf, r.nlp.iterations, r.nlp.solve_seconds);
  }
  EXPECT_GT(gaps[0], gaps[1]);
  EXPECT_GT(gaps[1], gaps[2]);
  EXPECT_GT(gaps[2], 0.0);  // J_T < J_∞: the discretization error (< 1e-7) is below the gap
  EXPECT_LT(gaps[2], 1e-4);
  EXPECT_GT(u_gaps[0], u_gaps[2]);
  EXPECT_LT(u_gaps[2], h * h);
}

TEST(Collocation, JacobianIsBlockSparse) {
  auto pendulum = [](const auto& x, const auto& u) {
    using std::sin;
    Vec<decltype(x)> dx(2);
    dx << x[1], -sin(x[0]) - 0.1 * x[1] + u[0];
    return dx;
  };
  auto l = [](const auto& x, const auto& u) { return u[0] * u[0] + 0.1 * x[0] * x[0] * x[1] * x[1]; };
  auto phi = [](const auto& x) { using std::cos; return 10.0 * (1.0 + cos(x[0])) + x[1] * x[1]; };
  const Eigen::Index nx = 2, nu = 1, nz = nx + nu;
  for (Collocation method : {Collocation::trapezoidal, Collocation::hermite_simpson}) {
    for (bool free_T : {false, true}) {
      ctl::OcpProblem p;
      p.x0 = vec({0, 0});
      p.xf_lower = vec({-inf, -inf});  // x(T) free: the terminal cost wants the pendulum up
      p.xf_upper = vec({inf, inf});
      p.u_lower = vec({-2});
      p.u_upper = vec({2});
      p.T = 4.0;
      p.free_final_time = free_T;
      p.T_min = 1.0;
      p.T_max = 8.0;
      p.time_weight = free_T ? 0.5 : 0.0;
      p.N = 15;
      p.method = method;
      p.exact_hessian = true;
      p.nlp.derivative_check = true;
      const ctl::OcpResult r = ctl::solve_ocp(p, pendulum, l, phi);
      const Eigen::Index N = p.N, t = free_T ? 1 : 0;
      const bool hs = method == Collocation::hermite_simpson;
      // Trapezoidal: each of the N·nx defect rows sees two nodes (2 nz) and T.
      // Hermite-Simpson: interpolation rows see x_mid's own entry, two nodes and T; Simpson rows
      // see two nodes, the midpoint and T.
      const Eigen::Index nnz = hs ? N * nx * (1 + 2 * nz + t) + N * nx * (3 * nz + t) : N * nx * (2 * nz + t);
      const Eigen::Index n = (hs ? 2 * N + 1 : N + 1) * nz + t, m = (hs ? 2 : 1) * N * nx;
      EXPECT_EQ(r.jacobian_nonzeros, nnz);
      EXPECT_EQ(r.variables, n);
      EXPECT_EQ(r.constraints, m);
      EXPECT_LT(r.jacobian_nonzeros, m * n / 5);  // far from dense
      const Eigen::Index points = hs ? 2 * N + 1 : N + 1;
      EXPECT_EQ(r.hessian_nonzeros, points * nz * (nz + 1) / 2 + t * points * nz);
      // Jacobian, gradient and Hessian (with the T column, the terminal cost) against central differences.
      EXPECT_LT(r.nlp.derivative_error, 1e-6) << name(method) << " free T " << free_T;
      EXPECT_TRUE(r.nlp.success()) << r.nlp.message;
      std::printf("[ measured ] pendulum %s free T %d: n = %ld, m = %ld, Jacobian nnz = %d (dense %ld), derivative check "
                  "%.2g, %s in %d iterations, T = %.4f, cost %.6f\n",
                  name(method), free_T ? 1 : 0, static_cast<long>(n), static_cast<long>(m), r.jacobian_nonzeros,
                  static_cast<long>(m * n), r.nlp.derivative_error, ctl::status_name(r.nlp.status), r.nlp.iterations, r.T,
                  r.cost);
    }
  }
}

TEST(Collocation, ExactHessianAndLimitedMemoryAgree) {
  ctl::OcpProblem p = rest_to_rest(1.5, 12, Collocation::trapezoidal);
  p.u_upper = vec({2.0});  // active near t = 0: the unconstrained u(0) = 6/T² = 2.67
  const ctl::OcpResult lbfgs = ctl::solve_ocp(p, double_integrator, input_energy);
  p.exact_hessian = true;
  const ctl::OcpResult exact = ctl::solve_ocp(p, double_integrator, input_energy);
  ASSERT_TRUE(lbfgs.nlp.success()) << lbfgs.nlp.message;
  ASSERT_TRUE(exact.nlp.success()) << exact.nlp.message;
  EXPECT_NEAR(lbfgs.cost, exact.cost, 1e-7 * exact.cost);
  EXPECT_LT((lbfgs.U - exact.U).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LE(exact.U.maxCoeff(), 2.0 + 1e-7);
  EXPECT_GT(exact.cost, 12 / std::pow(1.5, 3));  // the bound costs energy
  std::printf("[ measured ] bounded min-energy: L-BFGS %d iterations, exact %d iterations, cost %.8f\n",
              lbfgs.nlp.iterations, exact.nlp.iterations, exact.cost);
}

TEST(Collocation, UserGuessIsUsed) {
  ctl::OcpProblem p = rest_to_rest(2.0, 10, Collocation::hermite_simpson);
  p.X_guess = MatrixXd::Zero(11, 2);
  p.U_guess = MatrixXd::Ones(11, 1);
  p.nlp.max_iterations = 0;  // return the starting point
  const ctl::OcpResult r = ctl::solve_ocp(p, double_integrator, input_energy);
  EXPECT_EQ(r.nlp.status, ctl::NlpStatus::max_iterations);
  EXPECT_NEAR(r.U(5, 0), 1.0, 1e-2);  // Ipopt pushes off bounds only; u is unbounded
  EXPECT_NEAR(r.X(5, 0), 0.0, 1e-2);
  // The default guess: x linear from x0 to the target x(T) = (1, 0).
  p.X_guess.resize(0, 0);
  p.U_guess.resize(0, 0);
  const ctl::OcpResult d = ctl::solve_ocp(p, double_integrator, input_energy);
  EXPECT_NEAR(d.X(5, 0), 0.5, 1e-2);
  EXPECT_NEAR(d.U(5, 0), 0.0, 1e-2);
}

TEST(Collocation, IllFormedProblemsThrow) {
  auto solve = [](const ctl::OcpProblem& p) { return ctl::solve_ocp(p, double_integrator, input_energy); };
  const ctl::OcpProblem good = rest_to_rest(2.0, 10, Collocation::trapezoidal);
  ctl::OcpProblem p = good;
  p.N = 0;
  EXPECT_THROW(solve(p), ctl::ValueError);
  p = good;
  p.T = 0;
  EXPECT_THROW(solve(p), ctl::ValueError);
  p = good;
  p.x0.resize(0);
  EXPECT_THROW(solve(p), ctl::DimensionError);
  p = good;
  p.nu = 0;
  EXPECT_THROW(solve(p), ctl::DimensionError);
  p = good;
  p.u_lower = vec({1, 2});
  EXPECT_THROW(solve(p), ctl::DimensionError);
  p = good;
  p.u_lower = vec({1});
  p.u_upper = vec({-1});
  EXPECT_THROW(solve(p), ctl::ValueError);
  p = good;
  p.xf_lower = vec({1, 1});  // x(T) in [1, 0]
  EXPECT_THROW(solve(p), ctl::ValueError);
  p = good;
  p.x_upper = vec({0.5, inf});  // x(T) = 1 outside the path bound x₁ <= 0.5
  EXPECT_THROW(solve(p), ctl::ValueError);
  p = good;
  p.x_lower = vec({0.5, -inf});  // x0 outside the path bound
  EXPECT_THROW(solve(p), ctl::ValueError);
  p = good;
  p.free_final_time = true;
  p.T_min = 0;
  EXPECT_THROW(solve(p), ctl::ValueError);
  p.T_min = 3;  // guess T = 2 below T_min
  EXPECT_THROW(solve(p), ctl::ValueError);
  p = good;
  p.X_guess = MatrixXd::Zero(10, 2);
  EXPECT_THROW(solve(p), ctl::DimensionError);
  p = good;
  auto three_states = [](const auto& x, const auto& u) {
    Vec<decltype(x)> dx(3);
    dx << x[1], u[0], x[0];
    return dx;
  };
  EXPECT_THROW(ctl::solve_ocp(p, three_states, input_energy), ctl::DimensionError);
}

}  // namespace
