// The detector's time per 1280x720 frame on one core: a steady frame (the
// territory known, the marker found in its window), the first frame (the
// territory found too) and a frame whose marker is lost (the whole-frame
// search). Counters give each stage's median [ms] from DetectionTimes.
//
//   build/.../bench/bench_vision_detect --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numbers>
#include <vector>

#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/detector.hpp"

namespace {

using namespace terraclean;
using namespace terraclean::vision;

PinholeCamera camera_for(bool tilted) {
  OverheadView view;
  if (tilted) {
    view.tilt = 20.0 * std::numbers::pi / 180.0;
    view.distortion.k1 = -0.08;
    view.distortion.k2 = 0.02;
  }
  return PinholeCamera::overhead(view);
}

DetectorConfig config_for(const scenario::Scenario& scene) {
  DetectorConfig config;
  config.marker_size = scene.robot.marker_size;
  config.robot_footprint = scene.robot.footprint;
  config.line_width = scene.line_width;
  return config;
}

/// Two frames of the Kegelring at moderate noise, the robot a little apart.
std::vector<cv::Mat> kegelring_frames(const scenario::Scenario& scene, const PinholeCamera& camera, bool with_robot) {
  const CameraRenderer renderer(scene, camera, CameraNoise::moderate(1));
  SceneState state = initial_scene(scene);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 2; ++i) {
    if (with_robot) {
      state.robot = scenario::Pose{scene.robot.pose.position + Vec2(0.01 * i, 0.0), 0.1 * i};
    } else {
      state.robot.reset();
    }
    frames.push_back(renderer.render(state, static_cast<std::uint64_t>(i)));
  }
  return frames;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

/// Runs detect() on `frames` in turn; `refind` forces the territory search.
void run(benchmark::State& state, Detector& detector, const std::vector<cv::Mat>& frames, bool refind) {
  std::vector<double> territory;
  std::vector<double> marker;
  std::vector<double> objects;
  std::size_t i = 0;
  for (auto _ : state) {
    if (refind) detector.refind_territory();
    const FrameDetections found = detector.detect(frames[i++ % frames.size()]);
    territory.push_back(found.times.territory);
    marker.push_back(found.times.marker);
    objects.push_back(found.times.objects);
    benchmark::DoNotOptimize(found.objects.data());
  }
  state.counters["territory_ms"] = median(territory);
  state.counters["marker_ms"] = median(marker);
  state.counters["objects_ms"] = median(objects);
}

/// A steady frame: what every control step pays.
void BM_DetectFrame(benchmark::State& state) {
  const scenario::Scenario scene = scenario::load_scenario("kegelring");
  const PinholeCamera camera = camera_for(state.range(0) != 0);
  const std::vector<cv::Mat> frames = kegelring_frames(scene, camera, true);
  Detector detector(Calibration::of(camera), config_for(scene));
  detector.detect(frames[0]);
  run(state, detector, frames, false);
}
BENCHMARK(BM_DetectFrame)->ArgName("tilted")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// The first frame: the territory is found as well.
void BM_DetectFirstFrame(benchmark::State& state) {
  const scenario::Scenario scene = scenario::load_scenario("kegelring");
  const PinholeCamera camera = camera_for(state.range(0) != 0);
  const std::vector<cv::Mat> frames = kegelring_frames(scene, camera, true);
  Detector detector(Calibration::of(camera), config_for(scene));
  run(state, detector, frames, true);
}
BENCHMARK(BM_DetectFirstFrame)->ArgName("tilted")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// No marker in view: the window misses and the whole frame is searched.
void BM_DetectFrameMarkerLost(benchmark::State& state) {
  const scenario::Scenario scene = scenario::load_scenario("kegelring");
  const PinholeCamera camera = camera_for(false);
  Detector detector(Calibration::of(camera), config_for(scene));
  detector.detect(kegelring_frames(scene, camera, true)[0]);
  run(state, detector, kegelring_frames(scene, camera, false), false);
}
BENCHMARK(BM_DetectFrameMarkerLost)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
