// Simulator step cost and memory, by object count: n cans at fixed density
// (a square territory growing with sqrt(n)) and the robot driving an arc
// through them. Run with
//   build/.../bench/bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "terraclean/scenario/generator.hpp"
#include "terraclean/sim/simulator.hpp"

#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
#include <malloc.h>
#define TERRACLEAN_HAVE_MALLINFO2 1
#endif

namespace {

using namespace terraclean;

scenario::Scenario scenario_for(int n) {
  scenario::GeneratorOptions options;
  options.seed = 1;
  options.objects = n;
  options.territory = scenario::TerritoryShape::square;
  options.territory_size = 0.5 * std::sqrt(static_cast<double>(n)) + 0.5;
  options.min_gap = 0.1;
  return scenario::generate(options);
}

/// A gentle arc, reversing its curvature every 4 s so the robot keeps
/// meeting cans.
sim::WheelCommand command_at(int step) {
  return (step / 240) % 2 == 0 ? sim::WheelCommand{0.35, 0.28} : sim::WheelCommand{0.28, 0.35};
}

constexpr int kStepsPerRun = 1200;  // 20 s, then a fresh simulator

void BM_SimStep(benchmark::State& state) {
  const scenario::Scenario s = scenario_for(static_cast<int>(state.range(0)));
  auto sim = std::make_unique<sim::Simulator>(s);
  int step = 0;
  for (auto _ : state) {
    if (step == kStepsPerRun) {
      state.PauseTiming();
      sim = std::make_unique<sim::Simulator>(s);
      step = 0;
      state.ResumeTiming();
    }
    sim->step(command_at(step++));
  }
  state.counters["collisions"] = static_cast<double>(sim->collisions());
  state.counters["removed"] = static_cast<double>(sim->removed_count());
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_SimStep)->Arg(10)->Arg(50)->Arg(200)->Complexity();

void BM_SimConstruct(benchmark::State& state) {
  const scenario::Scenario s = scenario_for(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    sim::Simulator sim(s);
    benchmark::DoNotOptimize(sim.time());
  }
#if defined(TERRACLEAN_HAVE_MALLINFO2)
  // Heap of one simulator after 2 s of driving (the Box2D world holds a
  // 100 KiB stack allocator inline, plus 16 KiB block-allocator chunks).
  const auto before = mallinfo2();
  auto sim = std::make_unique<sim::Simulator>(s);
  for (int i = 0; i < 120; ++i) {
    sim->step(command_at(i));
  }
  const auto after = mallinfo2();
  state.counters["heap_bytes"] =
      static_cast<double>((after.uordblks + after.hblkhd) - (before.uordblks + before.hblkhd));
#endif
}
BENCHMARK(BM_SimConstruct)->Arg(10)->Arg(50)->Arg(200);

}  // namespace

BENCHMARK_MAIN();
