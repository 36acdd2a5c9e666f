// The quadcopter case study: one RK4 step of the full nonlinear model (17 states, motor dynamics,
// quaternion attitude; target under 1 µs), and the PI sweep of Figures A/B, 100 Ti × 1000 Kqp
// loop margins (target under 1 s).
#include <benchmark/benchmark.h>

#include "design.hpp"
#include "linearization.hpp"
#include "model.hpp"

namespace {

void BM_quad_step(benchmark::State& state) {
  const quad::Parameters p = quad::make_parameters();
  quad::State x = quad::hover_state(p);
  x(quad::iq) = 0.3;
  x(quad::iu) = 0.5;
  const quad::Voltages e(7.0, 7.1, 7.2, 6.9);
  for (auto _ : state) {
    x = quad::rk4_step(p, x, e, 2e-4);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_quad_step);

void BM_quad_sweep(benchmark::State& state) {
  const quad::Parameters p = quad::make_parameters();
  const quad::Gains k = quad::gains(p);
  const Eigen::VectorXd K = ctl::logspace(-1, 1.5, 1000), Ti = ctl::logspace(std::log10(1.5 * k.tau), 0, 100);
  for (auto _ : state) {
    double best = 0.0;
    for (Eigen::Index i = 0; i < Ti.size(); ++i) best += quad::pi_curve(k.Kq, k.tau, Ti(i), K).pm_deg.maxCoeff();
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BM_quad_sweep)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
