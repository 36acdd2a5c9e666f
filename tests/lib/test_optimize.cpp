// solve_nlp (Ipopt) against problems with known solutions: Rosenbrock, Hock-Schittkowski 71 (the
// example of Ipopt's documentation), active bounds with their multipliers, and the failure modes
// (infeasible, iteration limit, a throwing callback) that must come back as statuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/optimize.hpp"

#include "expect_error.hpp"

namespace {

using Eigen::VectorXd;
const double inf = std::numeric_limits<double>::infinity();

using ctl::vec;

auto rosenbrock = [](const auto& x) {
  const auto a = 1.0 - x[0], b = x[1] - x[0] * x[0];
  return a * a + 100.0 * b * b;
};

TEST(Optimize, RosenbrockFromTheClassicalStart) {
  for (ctl::NlpHessian h : {ctl::NlpHessian::exact, ctl::NlpHessian::limited_memory}) {
    ctl::NlpOptions o;
    o.hessian = h;
    const ctl::NlpResult r = ctl::solve_nlp(ctl::autodiff_nlp(rosenbrock, vec({-1.2, 1.0})), o);
    ASSERT_EQ(r.status, ctl::NlpStatus::solved) << r.message;
    EXPECT_TRUE(r.success());
    EXPECT_NEAR(r.x[0], 1.0, 1e-7);
    EXPECT_NEAR(r.x[1], 1.0, 1e-7);
    EXPECT_LT(r.objective, 1e-14);
    EXPECT_GT(r.iterations, 5);  // the valley takes Newton some 20 steps, BFGS more
    std::printf("[ measured ] Rosenbrock %s: %d iterations, f = %.3g, %.2g s\n",
                h == ctl::NlpHessian::exact ? "exact Hessian" : "L-BFGS", r.iterations, r.objective, r.solve_seconds);
  }
}

// HS071 in the general sparse interface, with the hand-written Hessian of Ipopt's example.
ctl::Nlp hs071() {
  ctl::Nlp p;
  p.x0 = vec({1, 5, 5, 1});
  p.x_lower = VectorXd::Constant(4, 1.0);
  p.x_upper = VectorXd::Constant(4, 5.0);
  p.g_lower = vec({25, 40});
  p.g_upper = vec({inf, 40});
  p.f = [](const VectorXd& x) { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; };
  p.grad_f = [](const VectorXd& x) {
    return vec({x[3] * (2 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1, x[0] * (x[0] + x[1] + x[2])});
  };
  p.g = [](const VectorXd& x) { return vec({x.prod(), x.squaredNorm()}); };
  p.jac_rows = {0, 0, 0, 0, 1, 1, 1, 1};
  p.jac_cols = {0, 1, 2, 3, 0, 1, 2, 3};
  p.jac_values = [](const VectorXd& x) {
    return vec({x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2], 2 * x[0], 2 * x[1],
                2 * x[2], 2 * x[3]});
  };
  p.hess_rows = {0, 1, 1, 2, 2, 2, 3, 3, 3, 3};
  p.hess_cols = {0, 0, 1, 0, 1, 2, 0, 1, 2, 3};
  p.hess_values = [](const VectorXd& x, double s, const VectorXd& l) {
    return vec({s * 2 * x[3] + 2 * l[1],
                s * x[3] + l[0] * x[2] * x[3], 2 * l[1],
                s * x[3] + l[0] * x[1] * x[3], l[0] * x[0] * x[3], 2 * l[1],
                s * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2], s * x[0] + l[0] * x[0] * x[2],
                s * x[0] + l[0] * x[0] * x[1], 2 * l[1]});
  };
  return p;
}

void expect_hs071_solution(const ctl::NlpResult& r, double tol) {
  ASSERT_EQ(r.status, ctl::NlpStatus::solved) << r.message;
  // Ipopt's documentation (hs071 example output) and Hock & Schittkowski (1981), problem 71.
  EXPECT_NEAR(r.x[0], 1.0, tol);
  EXPECT_NEAR(r.x[1], 4.74299963, tol);
  EXPECT_NEAR(r.x[2], 3.82114998, tol);
  EXPECT_NEAR(r.x[3], 1.37940829, tol);
  EXPECT_NEAR(r.objective, 17.0140173, 1e-6);
  // Ipopt relaxes inequality bounds by bound_relax_factor = 1e-8 relative: g₁ may end at 25 - 2.5e-7.
  EXPECT_LT(r.constraint_violation, 1.01e-8 * 25);
  EXPECT_NEAR(r.lambda[0], -0.552294, 1e-5);  // g1 >= 25 active (lower bound: λ < 0)
  EXPECT_NEAR(r.lambda[1], 0.161469, 1e-5);
  EXPECT_NEAR(r.z_lower[0], 1.087871, 1e-5);  // x1 >= 1 active
}

TEST(Optimize, Hs071SparseInterfaceExactHessian) {
  ctl::NlpOptions o;
  o.derivative_check = true;
  const ctl::Nlp p = hs071();
  const ctl::NlpResult r = ctl::solve_nlp(p, o);
  expect_hs071_solution(r, 1e-7);
  EXPECT_LT(r.derivative_error, 1e-6);  // the hand-written derivatives against central differences
  EXPECT_LE(r.iterations, 12);          // Ipopt's documented run takes 8
  // KKT stationarity with Ipopt's signs: ∇f + J'λ - z_L + z_U = 0.
  const VectorXd jv = p.jac_values(r.x);
  VectorXd kkt = p.grad_f(r.x) - r.z_lower + r.z_upper;
  for (std::size_t k = 0; k < p.jac_rows.size(); ++k) kkt[p.jac_cols[k]] += jv[static_cast<Eigen::Index>(k)] * r.lambda[p.jac_rows[k]];
  EXPECT_LT(kkt.cwiseAbs().maxCoeff(), 1e-7);
  std::printf("[ measured ] HS071 exact Hessian: %d iterations, f = %.10f, derivative check %.2g\n", r.iterations,
              r.objective, r.derivative_error);
}

TEST(Optimize, Hs071LimitedMemoryAndAutodiff) {
  ctl::NlpOptions o;
  o.hessian = ctl::NlpHessian::limited_memory;
  ctl::Nlp lm = hs071();
  int hessian_calls = 0;
  const auto hv = lm.hess_values;
  lm.hess_values = [&hessian_calls, hv](const VectorXd& x, double s, const VectorXd& l) {
    ++hessian_calls;
    return hv(x, s, l);
  };
  const ctl::NlpResult r = ctl::solve_nlp(lm, o);
  expect_hs071_solution(r, 1e-6);
  EXPECT_EQ(hessian_calls, 0);  // the exact Hessian is there but not used
  // The same problem from templated functions: duals give ∇f, the Jacobian and the Hessian.
  auto f = [](const auto& x) { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; };
  auto g = [](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    Eigen::Matrix<S, Eigen::Dynamic, 1> c(2);
    c << x[0] * x[1] * x[2] * x[3], x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return c;
  };
  ctl::Nlp p = ctl::autodiff_nlp(f, g, vec({1, 5, 5, 1}), vec({25, 40}), vec({inf, 40}));
  p.x_lower = VectorXd::Constant(4, 1.0);
  p.x_upper = VectorXd::Constant(4, 5.0);
  EXPECT_EQ(p.jac_rows.size(), 8u);
  EXPECT_EQ(p.hess_rows.size(), 10u);
  ctl::NlpOptions check;
  check.derivative_check = true;
  const ctl::NlpResult ra = ctl::solve_nlp(p, check);
  expect_hs071_solution(ra, 1e-7);
  EXPECT_LT(ra.derivative_error, 1e-6);
  std::printf("[ measured ] HS071 L-BFGS: %d iterations; autodiff exact: %d iterations\n", r.iterations, ra.iterations);
}

TEST(Optimize, ActiveBoundAndItsMultiplier) {
  // min (x - 3)² with x <= 1: x = 1; stationarity 2(x - 3) + z_U = 0 gives z_U = 4.
  auto f = [](const auto& x) { return (x[0] - 3.0) * (x[0] - 3.0); };
  ctl::Nlp p = ctl::autodiff_nlp(f, vec({0.0}));
  p.x_upper = vec({1.0});
  ctl::NlpResult r = ctl::solve_nlp(p);
  ASSERT_EQ(r.status, ctl::NlpStatus::solved) << r.message;
  EXPECT_NEAR(r.x[0], 1.0, 1e-7);
  EXPECT_NEAR(r.objective, 4.0, 1e-6);
  EXPECT_NEAR(r.z_upper[0], 4.0, 1e-6);
  EXPECT_NEAR(r.z_lower[0], 0.0, 1e-6);
  // The same bound as a constraint g(x) = x <= 1: λ = 4 (> 0 at an active upper bound).
  auto g = [](const auto& x) { return Eigen::Matrix<std::decay_t<decltype(x[0])>, Eigen::Dynamic, 1>::Constant(1, x[0]); };
  r = ctl::solve_nlp(ctl::autodiff_nlp(f, g, vec({0.0}), vec({-inf}), vec({1.0})));
  ASSERT_EQ(r.status, ctl::NlpStatus::solved) << r.message;
  EXPECT_NEAR(r.x[0], 1.0, 1e-7);
  EXPECT_NEAR(r.lambda[0], 4.0, 1e-6);
  // A lower bound: min (x + 2)² with x >= 0.5 → x = 0.5, z_L = 2(0.5 + 2) = 5.
  ctl::Nlp q = ctl::autodiff_nlp([](const auto& x) { return (x[0] + 2.0) * (x[0] + 2.0); }, vec({3.0}));
  q.x_lower = vec({0.5});
  r = ctl::solve_nlp(q);
  ASSERT_EQ(r.status, ctl::NlpStatus::solved) << r.message;
  EXPECT_NEAR(r.x[0], 0.5, 1e-7);
  EXPECT_NEAR(r.z_lower[0], 5.0, 1e-6);
}

TEST(Optimize, PrintLevelZeroPrintsNothing) {
  testing::internal::CaptureStdout();
  const ctl::NlpResult r = ctl::solve_nlp(hs071());
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(r.status, ctl::NlpStatus::solved);
  EXPECT_EQ(out, "");  // no banner, no iteration log
}

TEST(Optimize, InfeasibleProblemIsAStatus) {
  // x² + 1 <= 0 has no solution: Ipopt converges to the minimizer of the violation.
  auto f = [](const auto& x) { return x[0] * x[0] + x[1] * x[1]; };
  auto g = [](const auto& x) {
    using S = std::decay_t<decltype(x[0])>;
    Eigen::Matrix<S, Eigen::Dynamic, 1> c(1);
    c << x[0] * x[0] + 1.0;
    return c;
  };
  ctl::NlpResult r;
  EXPECT_NO_THROW(r = ctl::solve_nlp(ctl::autodiff_nlp(f, g, vec({2.0, 1.0}), vec({-inf}), vec({0.0}))));
  EXPECT_EQ(r.status, ctl::NlpStatus::infeasible) << r.message;
  EXPECT_FALSE(r.success());
  EXPECT_NEAR(r.constraint_violation, 1.0, 1e-4);  // the least violation, at x₁ = 0
  EXPECT_NE(r.message.find("infeasible"), std::string::npos) << r.message;
  // Contradictory equalities x₁ + x₂ = 1 and x₁ + x₂ = 2.
  auto h = [](const auto& x) {
    using S = std::decay_t<decltype(x[0])>;
    Eigen::Matrix<S, Eigen::Dynamic, 1> c(2);
    c << x[0] + x[1], x[0] + x[1];
    return c;
  };
  EXPECT_NO_THROW(r = ctl::solve_nlp(ctl::autodiff_nlp(f, h, vec({0.0, 0.0}), vec({1, 2}), vec({1, 2}))));
  EXPECT_FALSE(r.success()) << r.message;
  EXPECT_NEAR(r.constraint_violation, 0.5, 1e-4);
  std::printf("[ measured ] contradictory equalities: %s (%s)\n", ctl::status_name(r.status), r.message.c_str());
}

TEST(Optimize, IterationLimitIsAStatus) {
  ctl::NlpOptions o;
  o.max_iterations = 1;
  const ctl::NlpResult r = ctl::solve_nlp(ctl::autodiff_nlp(rosenbrock, vec({-1.2, 1.0})), o);
  EXPECT_EQ(r.status, ctl::NlpStatus::max_iterations) << r.message;
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.x.size(), 2);
  EXPECT_GT(r.objective, 1.0);  // far from the optimum after one step
  EXPECT_NE(r.message.find("iteration limit 1"), std::string::npos) << r.message;
}

TEST(Optimize, ThrowingCallbackIsAStatusNotACrash) {
  // ∇f throws once the iterate passes x₁ = 0 (it starts at -1.2 and must reach 1).
  ctl::Nlp p = ctl::autodiff_nlp(rosenbrock, vec({-1.2, 1.0}));
  const auto grad = p.grad_f;
  int calls = 0;
  p.grad_f = [grad, &calls](const VectorXd& x) {
    ++calls;
    if (x[0] > 0.0) throw std::runtime_error("model left its domain");
    return grad(x);
  };
  ctl::NlpResult r;
  EXPECT_NO_THROW(r = ctl::solve_nlp(p));
  EXPECT_EQ(r.status, ctl::NlpStatus::callback_error);
  EXPECT_FALSE(r.success());
  EXPECT_NE(r.message.find("grad_f threw"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("model left its domain"), std::string::npos) << r.message;
  EXPECT_GT(calls, 1);  // it really ran inside Ipopt
  // A function that throws at x0 already: the same status, Ipopt is not started.
  ctl::Nlp q = ctl::autodiff_nlp(rosenbrock, vec({-1.2, 1.0}));
  q.f = [](const VectorXd&) -> double { throw std::logic_error("not ready"); };
  EXPECT_NO_THROW(r = ctl::solve_nlp(q));
  EXPECT_EQ(r.status, ctl::NlpStatus::callback_error);
  EXPECT_NE(r.message.find("not ready"), std::string::npos) << r.message;
  EXPECT_EQ(r.iterations, 0);
}

TEST(Optimize, IllFormedProblemsThrow) {
  const ctl::Nlp good = hs071();
  {
    ctl::Nlp p = good;
    p.x0.resize(0);
    EXPECT_THROW(ctl::solve_nlp(p), ctl::DimensionError);
  }
  {
    ctl::Nlp p = good;
    p.x_lower = vec({1, 1, 1});
    EXPECT_THROW(ctl::solve_nlp(p), ctl::DimensionError);
  }
  {
    ctl::Nlp p = good;
    p.g_upper = vec({inf});
    EXPECT_THROW(ctl::solve_nlp(p), ctl::DimensionError);
  }
  {
    ctl::Nlp p = good;
    p.x_lower[2] = 3;
    p.x_upper[2] = 1;
    EXPECT_THROW_MESSAGE(ctl::solve_nlp(p), ctl::ValueError, "^solve_nlp: x_lower(2) = 3 > x_upper(2) = 1$");
  }
  {
    ctl::Nlp p = good;
    p.g_lower[1] = 41;
    EXPECT_THROW(ctl::solve_nlp(p), ctl::ValueError);
  }
  {
    ctl::Nlp p = good;
    p.x0[1] = std::nan("");
    EXPECT_THROW(ctl::solve_nlp(p), ctl::ValueError);
  }
  {
    ctl::Nlp p = good;
    p.f = nullptr;
    EXPECT_THROW(ctl::solve_nlp(p), ctl::ValueError);
  }
  {
    ctl::Nlp p = good;
    p.jac_values = nullptr;
    EXPECT_THROW(ctl::solve_nlp(p), ctl::ValueError);
  }
  {
    ctl::Nlp p = good;
    p.jac_cols[3] = 4;  // column 4 of a 4-variable problem
    EXPECT_THROW(ctl::solve_nlp(p), ctl::ValueError);
  }
  {
    ctl::Nlp p = good;
    p.jac_rows.pop_back();
    EXPECT_THROW(ctl::solve_nlp(p), ctl::DimensionError);
  }
  {
    ctl::Nlp p = good;
    std::swap(p.hess_rows[1], p.hess_cols[1]);  // (0, 1): above the diagonal
    EXPECT_THROW(ctl::solve_nlp(p), ctl::ValueError);
  }
  {
    ctl::Nlp p = good;
    p.grad_f = [](const VectorXd&) { return VectorXd::Zero(3).eval(); };
    EXPECT_THROW(ctl::solve_nlp(p), ctl::DimensionError);
  }
  {
    ctl::Nlp p = good;
    p.hess_values = nullptr;
    ctl::NlpOptions o;
    o.hessian = ctl::NlpHessian::exact;
    EXPECT_THROW(ctl::solve_nlp(p, o), ctl::ValueError);
  }
  {
    ctl::NlpOptions o;
    o.tolerance = 0;
    EXPECT_THROW(ctl::solve_nlp(good, o), ctl::ValueError);
  }
  EXPECT_THROW(ctl::autodiff_nlp(rosenbrock, VectorXd()), ctl::DimensionError);
  auto g = [](const auto& x) { return x; };
  EXPECT_THROW(ctl::autodiff_nlp(rosenbrock, g, vec({0, 0}), vec({0}), vec({0})), ctl::DimensionError);
}

}  // namespace
