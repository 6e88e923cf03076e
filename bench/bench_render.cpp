// Top-down pictures at picture size and at observation size.

#include <benchmark/benchmark.h>

#include "terraclean/render/top_down.hpp"
#include "terraclean/scenario/json.hpp"

namespace {

using namespace terraclean;

void BM_RenderKegelring(benchmark::State& state) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  render::TopDownOptions options;
  options.width_px = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(render::render_scenario(ring, options));
  }
}
BENCHMARK(BM_RenderKegelring)->Arg(96)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
