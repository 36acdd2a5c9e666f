// Riccati and Lyapunov benchmarks (names fixed so results compare over time). Shapes of the
// design issue: A = randn(N)/√N, B = randn(N, max(1, N/4)), Q = I, R = I, seeded. The relative
// CARE residual is reported as a counter (SciPy's, same shapes: about 2e-18 to 6e-17).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctl/regulator.hpp>
#include <ctl/riccati.hpp>
#include <random>

namespace {

Eigen::MatrixXd bench_randn(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = normal(rng);
  return M;
}

// BM_care/N: ctl::care on the shapes above (includes every check, balancing and refinement).
void BM_care(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const Eigen::Index m = std::max<Eigen::Index>(1, n / 4);
  std::mt19937_64 rng(1000 + static_cast<unsigned>(n));
  const Eigen::MatrixXd A = bench_randn(n, n, rng) / std::sqrt(static_cast<double>(n));
  const Eigen::MatrixXd B = bench_randn(n, m, rng);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n), R = Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd X;
  for (auto _ : state) {
    X = ctl::care(A, B, Q, R);
    benchmark::DoNotOptimize(X.data());
  }
  state.counters["rel_residual"] = ctl::care_residual(A, B, Q, R, X);
}
BENCHMARK(BM_care)->Arg(10)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

// BM_lqr/N: ctl::lqr (care, gain K = R⁻¹B'S and the closed-loop poles) on the same shapes.
void BM_lqr(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const Eigen::Index m = std::max<Eigen::Index>(1, n / 4);
  std::mt19937_64 rng(2000 + static_cast<unsigned>(n));
  const Eigen::MatrixXd A = bench_randn(n, n, rng) / std::sqrt(static_cast<double>(n));
  const Eigen::MatrixXd B = bench_randn(n, m, rng);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n), R = Eigen::MatrixXd::Identity(m, m);
  for (auto _ : state) benchmark::DoNotOptimize(ctl::lqr(A, B, Q, R).K.data());
}
BENCHMARK(BM_lqr)->Arg(4)->Unit(benchmark::kMicrosecond);

// BM_lyap/N: ctl::lyap(A, BB') for a stable A (A shifted by -2I).
void BM_lyap(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  std::mt19937_64 rng(3000 + static_cast<unsigned>(n));
  const Eigen::MatrixXd A = bench_randn(n, n, rng) / std::sqrt(static_cast<double>(n)) -
                            2.0 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd B = bench_randn(n, std::max<Eigen::Index>(1, n / 4), rng);
  const Eigen::MatrixXd Q = B * B.transpose();
  for (auto _ : state) benchmark::DoNotOptimize(ctl::lyap(A, Q).data());
}
BENCHMARK(BM_lyap)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
