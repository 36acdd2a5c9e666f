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
  ctl::Margins m{};
  for (auto _ : state) benchmark::DoNotOptimize(m = ctl::margin(L));
  state.counters["gm"] = m.gm;
  state.counters["pm"] = m.pm;
  state.counters["sm"] = m.sm;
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

// A well-conditioned 20-state model with the loop's poles: A = diag(-k/2) plus ones on the
// superdiagonal, B and C' all ones (the companion realization of a 20th-order polynomial is too
// ill-conditioned for its poles to be computed to any accuracy).
ctl::StateSpace order20_model() {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(20, 20);
  for (int k = 0; k < 20; ++k) A(k, k) = -(k + 1.0) / 2.0;
  for (int k = 0; k + 1 < 20; ++k) A(k, k + 1) = 1.0;
  return ctl::ss(A, Eigen::MatrixXd::Ones(20, 1), Eigen::MatrixXd::Ones(1, 20), Eigen::MatrixXd::Zero(1, 1));
}

// H∞ norm of the 20-state model (two-step Hamiltonian iteration).
void BM_hinfnorm_order20(benchmark::State& state) {
  const ctl::StateSpace G = order20_model();
  ctl::HinfNorm h{};
  for (auto _ : state) benchmark::DoNotOptimize(h = ctl::hinfnorm(G));
  state.counters["value"] = h.value;
  state.counters["fpeak"] = h.fpeak;
}
BENCHMARK(BM_hinfnorm_order20);

// Balanced truncation of the 20-state model to 6 states (Gramians, square-root balancing; its
// last Hankel singular values are at rounding level, where MatchDC, which needs all 20, refuses).
void BM_balred_order20(benchmark::State& state) {
  const ctl::StateSpace G = order20_model();
  for (auto _ : state) benchmark::DoNotOptimize(ctl::balred(G, 6, ctl::StateElimination::Truncate));
}
BENCHMARK(BM_balred_order20);

}  // namespace
