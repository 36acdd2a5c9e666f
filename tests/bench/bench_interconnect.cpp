#include <benchmark/benchmark.h>

#include <ctl/ctl.hpp>
#include <random>

namespace {

// A random n-state model with m inputs and p outputs (fixed seed): the sizes are what costs.
ctl::StateSpace random_model(Eigen::Index n, Eigen::Index m, Eigen::Index p, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd;
  auto randn = [&](Eigen::Index r, Eigen::Index c) {
    Eigen::MatrixXd M(r, c);
    for (Eigen::Index i = 0; i < M.size(); ++i) M(i) = nd(gen);
    return M;
  };
  return ctl::ss(randn(n, n), randn(n, m), randn(p, n), randn(p, m));
}

// feedback(P, K) of two n-state models, 2 inputs and 2 outputs each, direct feedthrough in both
// (the algebraic loop's LU solve included): the block assembly of a 2n-state closed loop.
void BM_feedback_ss(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const ctl::StateSpace P = random_model(n, 2, 2, 1), K = random_model(n, 2, 2, 2);
  for (auto _ : state) benchmark::DoNotOptimize(ctl::feedback(P, K));
}
BENCHMARK(BM_feedback_ss)->Arg(50);

// freqresp of a 50-state, 2 x 2 model at 100 frequencies (one Hessenberg reduction, then an
// O(n²) solve per frequency).
void BM_freqresp_ss(benchmark::State& state) {
  const ctl::StateSpace P = random_model(state.range(0), 2, 2, 3);
  const Eigen::VectorXd w = ctl::logspace(-2, 2, 100);
  for (auto _ : state) benchmark::DoNotOptimize(ctl::freqresp(P, w));
}
BENCHMARK(BM_freqresp_ss)->Arg(50);

}  // namespace
