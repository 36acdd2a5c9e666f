// Lagrange's equations by automatic differentiation: the cost of one forward-dynamics evaluation
// q̈ = M⁻¹(F − h) of the capstone's cart-pole (target: under 2 µs), and of its linearization.
#include <benchmark/benchmark.h>

#include "cart_pole.hpp"

#include <ctl/collocation.hpp>

namespace {

void BM_lagrange_cartpole(benchmark::State& state) {
  const auto model = cart_pole::model();
  Eigen::VectorXd q(2), qd(2), u(1);
  q << 0.1, 0.3;
  qd << -0.2, 1.0;
  u << 2.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q.data());
    Eigen::VectorXd a = model.accelerations(q, qd, u);
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(BM_lagrange_cartpole);

void BM_lagrange_cartpole_linearize(benchmark::State& state) {
  const auto model = cart_pole::model();
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(4), u = Eigen::VectorXd::Zero(1);
  for (auto _ : state) {
    ctl::Jacobians J = model.jacobians(x, u);
    benchmark::DoNotOptimize(J.A.data());
  }
}
BENCHMARK(BM_lagrange_cartpole_linearize);

}  // namespace

namespace {

// The capstone's swing-up: the whole Ipopt solve of the Hermite-Simpson transcription (N = 50,
// 4 states, 1 input; target: under 2 s on one core).
void BM_swingup_solve(benchmark::State& state) {
  const cart_pole::Parameters p;
  const cart_pole::SwingUp s;
  for (auto _ : state) {
    const ctl::OcpResult r = cart_pole::swing_up(p, s);
    if (!r.nlp.success()) state.SkipWithError(r.nlp.message.c_str());
    benchmark::DoNotOptimize(r.cost);
  }
}
BENCHMARK(BM_swingup_solve)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
