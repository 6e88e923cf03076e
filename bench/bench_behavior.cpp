// A whole closed-loop Kegelring run on one core, with no rendering:
// planning, control and physics together. The goal is a real-time
// factor of at least 2000.
//
//   build/.../bench/bench_behavior --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/scenario/json.hpp"

namespace {

using namespace terraclean;

void BM_KegelringRun(benchmark::State& state) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  double simulated = 0.0;
  for (auto _ : state) {
    const behavior::RunResult run = sim_loop::simulate(ring);
    if (run.outcome != behavior::RunOutcome::cleared) {
      state.SkipWithError("the Kegelring run was not cleared");
      return;
    }
    simulated += run.sim_time;
  }
  // Simulated seconds per wall second.
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KegelringRun)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
