// Time responses: lsim of a 4-state model over 10,000 samples (the c2d included) and dopri45 on
// Van der Pol. Reference point: SciPy's lsim on the same problem takes about 31 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctl/ctl.hpp>

namespace {

// 1/(s + 1)⁴ in the controllable canonical form (7-7): last row -(1, 4, 6, 4).
ctl::StateSpace fourfold_lag() {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4), B = Eigen::MatrixXd::Zero(4, 1), C = Eigen::MatrixXd::Zero(1, 4);
  A.diagonal(1).setOnes();
  A.row(3) << -1, -4, -6, -4;
  B(3, 0) = 1;
  C(0, 0) = 1;
  return ctl::ss(A, B, C, Eigen::MatrixXd::Zero(1, 1));
}

void BM_lsim(benchmark::State& state) {
  const Eigen::Index N = state.range(0);
  const ctl::StateSpace sys = fourfold_lag();
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(N, 0.0, 100.0);
  const Eigen::MatrixXd u = t.array().sin().matrix();
  for (auto _ : state) {
    ctl::Response r = ctl::lsim(sys, u, t);
    benchmark::DoNotOptimize(r.y.data());
  }
  state.SetItemsProcessed(state.iterations() * N);
}
BENCHMARK(BM_lsim)->Arg(10000)->Unit(benchmark::kMicrosecond);

// Five lightly damped oscillators (ω = 1..5 rad/s, ζ = 0.1), B = C' = ones: 10 states, sampled by
// ZOH at Ts = 0.01 s.
ctl::StateSpace ten_state_sampled() {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(10, 10);
  for (int k = 0; k < 5; ++k) {
    const double w = k + 1.0;
    A(2 * k, 2 * k + 1) = 1;
    A(2 * k + 1, 2 * k) = -w * w;
    A(2 * k + 1, 2 * k + 1) = -0.2 * w;
  }
  return ctl::c2d(ctl::ss(A, Eigen::MatrixXd::Ones(10, 1), Eigen::MatrixXd::Ones(1, 10), Eigen::MatrixXd::Zero(1, 1)),
                  0.01);
}

// A discrete step of N samples (x[k+1] = Ax[k] + Bu[k], t = k·Ts). Measured in the same minutes
// (machine load about 17 on 2 cores, so CPU time is the fair figure) on the same model, same
// outputs to 1e-15: this benchmark 0.44 ms CPU (4.1-4.6 ms wall); SciPy 1.10.1 dstep 57 ms CPU
// (560-700 ms wall), dlsim 56 ms CPU (both loop over the samples in Python).
void BM_discrete_step(benchmark::State& state) {
  const Eigen::Index N = state.range(0);
  const ctl::StateSpace sys = ten_state_sampled();
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(N, 0.0, static_cast<double>(N - 1)) * sys.Ts;
  for (auto _ : state) {
    ctl::Response r = ctl::step(sys, t);
    benchmark::DoNotOptimize(r.y.data());
  }
  state.SetItemsProcessed(state.iterations() * N);
}
BENCHMARK(BM_discrete_step)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_dopri45(benchmark::State& state) {
  const ctl::OdeRhs vdp = [](double, const Eigen::VectorXd& x) {
    Eigen::VectorXd d(2);
    d << x(1), (1 - x(0) * x(0)) * x(1) - x(0);
    return d;
  };
  Eigen::VectorXd x0(2);
  x0 << 2, 0;
  for (auto _ : state) {
    ctl::Trajectory tr = ctl::dopri45(vdp, x0, 0.0, 20.0);
    benchmark::DoNotOptimize(tr.x.data());
  }
}
BENCHMARK(BM_dopri45)->Unit(benchmark::kMicrosecond);

}  // namespace
