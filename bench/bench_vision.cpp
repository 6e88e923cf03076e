// The synthetic overhead camera: whole 1280x720 Kegelring frames, clean and
// at moderate noise, and the stages a frame is made of. OpenCV runs on one
// thread, as the renderer does inside a vector env.

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/camera_renderer.hpp"

namespace {

using namespace terraclean;

/// The Kegelring ring filling a 1280x720 image from straight above.
vision::PinholeCamera kegelring_camera() {
  vision::OverheadView view;
  view.view_height = 1.3;
  return vision::PinholeCamera::overhead(view);
}

struct Fixture {
  scenario::Scenario ring = scenario::load_scenario("kegelring");
  vision::SceneState scene = vision::initial_scene(ring);
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_RenderFrame(benchmark::State& state, double noise_level) {
  cv::setNumThreads(1);
  const vision::CameraRenderer renderer(fixture().ring, kegelring_camera(), vision::CameraNoise::scaled(noise_level, 7));
  cv::Mat frame;
  std::uint64_t index = 0;
  for (auto _ : state) {
    renderer.render(fixture().scene, index++, frame);
    benchmark::DoNotOptimize(frame.data);
  }
}
BENCHMARK_CAPTURE(BM_RenderFrame, clean, 0.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, moderate, 1.0)->Unit(benchmark::kMillisecond);

/// Stage 1: the copy of the static floor (a scene with no bodies, no noise).
void BM_BackgroundCopy(benchmark::State& state) {
  cv::setNumThreads(1);
  const vision::CameraRenderer renderer(fixture().ring, kegelring_camera());
  const vision::SceneState empty;
  cv::Mat frame;
  for (auto _ : state) {
    renderer.draw_scene(empty, frame);
    benchmark::DoNotOptimize(frame.data);
  }
}
BENCHMARK(BM_BackgroundCopy)->Unit(benchmark::kMillisecond);

/// Stage 2: floor copy plus the eight cans and the robot, without blur.
void BM_DynamicBodies(benchmark::State& state) {
  cv::setNumThreads(1);
  const vision::CameraRenderer renderer(fixture().ring, kegelring_camera());
  cv::Mat frame;
  for (auto _ : state) {
    renderer.draw_scene(fixture().scene, frame);
    benchmark::DoNotOptimize(frame.data);
  }
}
BENCHMARK(BM_DynamicBodies)->Unit(benchmark::kMillisecond);

/// Stage 3: floor copy plus the bodies with the moderate lens blur (blurred
/// patches around the bodies only).
void BM_BlurredBodies(benchmark::State& state) {
  cv::setNumThreads(1);
  vision::CameraNoise blur_only;
  blur_only.blur = vision::CameraNoise::moderate().blur;
  const vision::CameraRenderer renderer(fixture().ring, kegelring_camera(), blur_only);
  cv::Mat frame;
  for (auto _ : state) {
    renderer.draw_scene(fixture().scene, frame);
    benchmark::DoNotOptimize(frame.data);
  }
}
BENCHMARK(BM_BlurredBodies)->Unit(benchmark::kMillisecond);

/// For comparison: the same blur over the whole frame.
void BM_FullFrameBlur(benchmark::State& state) {
  cv::setNumThreads(1);
  const vision::CameraRenderer renderer(fixture().ring, kegelring_camera());
  const cv::Mat sharp = renderer.render(fixture().scene);
  const double sigma = vision::CameraNoise::moderate().blur;
  const int size = cvRound(sigma * 6.0 + 1.0) | 1;
  cv::Mat frame;
  for (auto _ : state) {
    cv::GaussianBlur(sharp, frame, cv::Size(size, size), sigma, sigma);
    benchmark::DoNotOptimize(frame.data);
  }
}
BENCHMARK(BM_FullFrameBlur)->Unit(benchmark::kMillisecond);

/// Stage 4: the sensor noise pass (moderate Gaussian and salt) on a frame.
void BM_NoisePass(benchmark::State& state) {
  const vision::CameraRenderer renderer(fixture().ring, kegelring_camera());
  const cv::Mat sharp = renderer.render(fixture().scene);
  const vision::CameraNoise noise = vision::CameraNoise::moderate(7);
  cv::Mat frame = sharp.clone();
  std::uint64_t index = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sharp.copyTo(frame);
    state.ResumeTiming();
    vision::add_sensor_noise(frame, noise, index++);
    benchmark::DoNotOptimize(frame.data);
  }
}
BENCHMARK(BM_NoisePass)->Unit(benchmark::kMillisecond);

/// Once per scenario: the per-pixel floor map and the static floor.
void BM_RendererConstruction(benchmark::State& state) {
  cv::setNumThreads(1);
  const vision::CameraNoise noise = vision::CameraNoise::moderate(7);
  for (auto _ : state) {
    const vision::CameraRenderer renderer(fixture().ring, kegelring_camera(), noise);
    benchmark::DoNotOptimize(renderer.background().data);
  }
}
BENCHMARK(BM_RendererConstruction)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
