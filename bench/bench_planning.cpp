// Planning time for a whole plan and per decision, with 10, 100 and 1000
// objects at a fixed density (issue: a 100-object plan in under 50 ms at the
// default settings, and growth no worse than about n log n per decision).
//
//   build/.../bench/bench_planning --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The layouts meet the paper's sufficient condition (gaps >= 2 R_MR, start
// places inside), so every plan clears the territory and the work is the
// same each run: 4 objects per square metre in a circle of radius
// sqrt(n / (4 pi)) metres.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"

namespace {

using namespace terraclean;

/// Objects per square metre.
constexpr double kDensity = 4.0;

scenario::Scenario spaced_scenario(int objects) {
  scenario::GeneratorOptions options;
  options.seed = 1;
  options.objects = objects;
  options.territory = scenario::TerritoryShape::circle;
  options.territory_size = std::sqrt(objects / (kDensity * std::numbers::pi));
  options.min_gap = 2.0 * options.robot.maneuver_radius;
  options.boundary_gap = options.min_gap;
  return scenario::generate(options);
}

void BM_WholePlan(benchmark::State& state) {
  const scenario::Scenario world = spaced_scenario(static_cast<int>(state.range(0)));
  planning::Planner planner;
  std::size_t decisions = 0;
  std::size_t expansions = 0;
  for (auto _ : state) {
    const planning::Plan plan = planner.plan_all(world);
    if (plan.outcome != planning::Outcome::cleared) {
      state.SkipWithError("the spaced layout was not cleared");
      return;
    }
    decisions = plan.stats.decisions;
    expansions = plan.stats.astar_expansions;
    benchmark::DoNotOptimize(plan);
  }
  state.counters["decisions"] = static_cast<double>(decisions);
  state.counters["astar_expansions"] = static_cast<double>(expansions);
  // Seconds per decision, so that the per-decision curve reads directly.
  state.counters["per_decision"] = benchmark::Counter(static_cast<double>(state.iterations() * decisions),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_WholePlan)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Complexity();

/// The first decision alone, from the robot's starting pose: selection,
/// corridor search and path, in a fresh world of n objects.
void BM_FirstDecision(benchmark::State& state) {
  const scenario::Scenario world = spaced_scenario(static_cast<int>(state.range(0)));
  planning::Planner planner;
  const planning::World view{world.territory, world.objects};
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.next_push(view, world.robot));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_FirstDecision)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->Complexity();

void BM_KegelringPlan(benchmark::State& state) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  planning::Planner planner;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.plan_all(ring));
  }
}
BENCHMARK(BM_KegelringPlan)->Unit(benchmark::kMicrosecond);

/// Example 2: proving the ring impossible.
void BM_ClosedRingImpossible(benchmark::State& state) {
  const scenario::Scenario ring = scenario::load_scenario("fig10");
  planning::Planner planner;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.plan_all(ring));
  }
}
BENCHMARK(BM_ClosedRingImpossible)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
