// Loading, validating and generating scenarios, by object count.

#include <benchmark/benchmark.h>

#include <cmath>

#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/validate.hpp"

namespace {

using namespace terraclean::scenario;

/// n objects at fixed density: a square territory growing with sqrt(n).
GeneratorOptions options_for(int n) {
  GeneratorOptions options;
  options.seed = 1;
  options.objects = n;
  options.territory = TerritoryShape::square;
  options.territory_size = 0.5 * std::sqrt(static_cast<double>(n)) + 0.5;
  options.min_gap = 0.1;
  return options;
}

void BM_ParseKegelring(benchmark::State& state) {
  const std::string_view text = find_example("kegelring")->json;
  for (auto _ : state) {
    benchmark::DoNotOptimize(parse_scenario(text));
  }
}
BENCHMARK(BM_ParseKegelring);

void BM_ParseGenerated(benchmark::State& state) {
  const std::string text = dump_scenario(generate(options_for(static_cast<int>(state.range(0)))));
  for (auto _ : state) {
    benchmark::DoNotOptimize(parse_scenario(text));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ParseGenerated)->RangeMultiplier(10)->Range(10, 10000)->Complexity();

void BM_Validate(benchmark::State& state) {
  const Scenario scenario = generate(options_for(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    benchmark::DoNotOptimize(validate(scenario));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_Validate)->RangeMultiplier(10)->Range(10, 10000)->Complexity();

void BM_Generate(benchmark::State& state) {
  const GeneratorOptions options = options_for(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(generate(options));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_Generate)->RangeMultiplier(10)->Range(10, 10000)->Complexity();

}  // namespace

BENCHMARK_MAIN();
