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

/// One image observation of Kegelring, range(0) px a side, with the robot
/// turning and range(1) of its objects moving every image (the pushed
/// ones; the others stand still, as most do from one step to the next).
/// The moving ones are the first: the worst case for that many, since every
/// object after a moving one is drawn again too.
void BM_ObservationImageKegelring(benchmark::State& state) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  const int side = static_cast<int>(state.range(0));
  const auto moving = static_cast<std::size_t>(state.range(1));
  const render::ObservationImage image(ring, side, side);
  std::vector<render::ObjectPlacement> objects;
  for (const scenario::Object& o : ring.objects) {
    objects.push_back({o.position, o.angle});
  }
  scenario::Pose robot = ring.robot.pose;
  std::vector<std::uint8_t> rgb(image.size());
  double wobble = 1e-4;
  for (auto _ : state) {
    wobble = -wobble;
    for (std::size_t i = 0; i < moving && i < objects.size(); ++i) {
      objects[i].position.x() += wobble;
    }
    robot.heading += 0.01;
    image.draw(objects, robot, rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
}
BENCHMARK(BM_ObservationImageKegelring)
    ->ArgNames({"px", "moving"})
    ->Args({96, 0})
    ->Args({96, 1})
    ->Args({96, 8})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
