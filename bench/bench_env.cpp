// The C++ environment's step on the Kegelring example, random wheel speeds:
// the part of a Python env step that is not the interpreter.
//
//   build/.../bench/bench_env --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "terraclean/env/env.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/rng.hpp"

namespace {

using namespace terraclean;

void BM_EnvStep(benchmark::State& state) {
  env::Env environment({{scenario::load_scenario("kegelring")}, std::nullopt}, {});
  environment.reset(0);
  scenario::Rng random(1);
  for (auto _ : state) {
    const env::StepResult result = environment.step(random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0));
    if (result.terminated || result.truncated) {
      environment.reset(random.next_u64());
    }
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_EnvStep);

}  // namespace

BENCHMARK_MAIN();
