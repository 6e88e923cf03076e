// Top-down pictures at picture size and at observation size, and image
// observations drawn by ObservationImage.

#include <benchmark/benchmark.h>

#include <vector>

#include "terraclean/render/observation_image.hpp"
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

/// One image observation of Kegelring at its start, range(0) px a side.
void BM_ObservationImageKegelring(benchmark::State& state) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  const int side = static_cast<int>(state.range(0));
  const render::ObservationImage image(ring, side, side);
  std::vector<render::ObjectPlacement> objects;
  for (const scenario::Object& o : ring.objects) {
    objects.push_back({o.position, o.angle});
  }
  std::vector<std::uint8_t> rgb(image.size());
  for (auto _ : state) {
    image.draw(objects, ring.robot.pose, rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
}
BENCHMARK(BM_ObservationImageKegelring)->Arg(96)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
