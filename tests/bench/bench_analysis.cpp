#include <benchmark/benchmark.h>

#include <ctl/ctl.hpp>
#include <ctl/model_reduction.hpp>
#include <ctl/norms.hpp>

namespace {

// A 20th-order loop: L(s) = K·∏ᵢ₌₁⁵(s + i)/∏ₖ₌₁²⁰(s + k/2), K such that L(0) = 10 (several
// crossovers of each kind come from the spread poles).
ctl::TransferFunction order20_loop() {
  Eigen::VectorXcd zeros(5), poles(20);
  for (int i = 0; i < 5; ++i) zeros(i) = -(i + 1.0);
  for (int k = 0; k < 20; ++k) poles(k) = -(k + 1.0) / 2.0;
  const Eigen::VectorXd num = ctl::poly(zeros), den = ctl::poly(poles);
  const double K = 10.0 * den(den.size() - 1) / num(num.size() - 1);
  return ctl::tf(K * num, den);
}

// margin: gain and phase crossovers by polynomial roots, the stability margin, the closed loop.
void BM_margin_order20(benchmark::State& state) {
  const ctl::TransferFunction L = order20_loop();
  for (auto _ : state) benchmark::DoNotOptimize(ctl::margin(L));
}
BENCHMARK(BM_margin_order20);

// The same margins from 2000 points of frequency-response data (the interpolation alone).
void BM_margin_from_data_order20(benchmark::State& state) {
  const ctl::TransferFunction L = order20_loop();
  const ctl::BodeData b = ctl::bode(L, ctl::logspace(-2, 2, 2000));
  const Eigen::VectorXd mag = (b.mag_db.array() / 20.0 * std::log(10.0)).exp().matrix();
  for (auto _ : state) benchmark::DoNotOptimize(ctl::margin(mag, b.phase_deg, b.w));
}
BENCHMARK(BM_margin_from_data_order20);

// H∞ norm of the 20-state realization of the loop's sensitivity 1/(1 + L) (two-step Hamiltonian).
void BM_hinfnorm_order20(benchmark::State& state) {
  const ctl::TransferFunction L = order20_loop();
  const ctl::StateSpace S = ctl::tf2ss(ctl::tf(L.den, ctl::polyadd(L.den, L.num)));
  for (auto _ : state) benchmark::DoNotOptimize(ctl::hinfnorm(S));
}
BENCHMARK(BM_hinfnorm_order20);

// Balanced truncation of the 20-state loop to 6 states (Gramians, square-root balancing; its
// trailing Hankel singular values are at rounding level, so MatchDC, which needs all 20, would refuse).
void BM_balred_order20(benchmark::State& state) {
  const ctl::StateSpace G = ctl::tf2ss(order20_loop());
  for (auto _ : state) benchmark::DoNotOptimize(ctl::balred(G, 6, ctl::StateElimination::Truncate));
}
BENCHMARK(BM_balred_order20);

}  // namespace
