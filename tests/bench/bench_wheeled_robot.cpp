// The wheeled-robot case study: one 2 m run of the program of appendix E on the simulated robot at
// the program's loop rate (≈ 17 ms passes, ≈ 1200 passes, 1 ms integration steps; target < 5 ms).
#include <benchmark/benchmark.h>

#include "experiment.hpp"

namespace {

void BM_robot_run(benchmark::State& state) {
  const robot::ExperimentConfig c = robot::experiment(2);
  for (auto _ : state) {
    robot::RunResult r = robot::run_experiment(c);
    benchmark::DoNotOptimize(r.truth.final_error);
  }
}
BENCHMARK(BM_robot_run)->Unit(benchmark::kMillisecond);

}  // namespace
