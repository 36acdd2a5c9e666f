// Benchmarks of ctl::expm on A = randn(N)/√N (seeded std::mt19937_64): the norm stays O(1) as N
// grows, as in SciPy's timing problems (the benchmark collection's timing.json: about 0.66 ms at
// n = 100 with one OpenBLAS thread).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <random>

#include "ctl/expm.hpp"

namespace {

Eigen::MatrixXd random_matrix(int n) {
  std::mt19937_64 rng(20090101u + static_cast<unsigned>(n));
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd A(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = normal(rng) / std::sqrt(static_cast<double>(n));
  return A;
}

void BM_expm(benchmark::State& state) {
  const Eigen::MatrixXd A = random_matrix(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Eigen::MatrixXd E = ctl::expm(A);
    benchmark::DoNotOptimize(E.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(BM_expm)->Arg(4)->Arg(10)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);
