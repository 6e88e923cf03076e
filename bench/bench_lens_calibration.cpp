// Lens calibration: a synthetic 1280x720 chessboard view, the corner finder
// on one view (with a board and without), and OpenCV's calibration of 15
// views of the tilted, distorted Kegelring camera. OpenCV runs on one thread.

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "terraclean/vision/chessboard_renderer.hpp"
#include "terraclean/vision/lens_calibration.hpp"

namespace {

using namespace terraclean;

/// 20 degrees from vertical with barrel distortion (k1 -0.08, k2 0.02).
vision::PinholeCamera distorted_camera() {
  vision::OverheadView view;
  view.tilt = 0.349;
  view.distortion.k1 = -0.08;
  view.distortion.k2 = 0.02;
  return vision::PinholeCamera::overhead(view);
}

const vision::Chessboard kBoard{9, 6, 0.025};

struct Fixture {
  vision::PinholeCamera camera = distorted_camera();
  std::vector<vision::BoardPose> poses = vision::board_poses(camera, kBoard, 15, 1);
  std::vector<cv::Mat> images;
  std::vector<std::optional<vision::BoardView>> views;
  Fixture() {
    std::uint64_t frame = 0;
    for (const vision::BoardPose& pose : poses) {
      images.push_back(vision::render_chessboard(camera, kBoard, pose, vision::CameraNoise::moderate(3), frame++));
      views.push_back(vision::chessboard_view(images.back(), kBoard));
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_RenderChessboard(benchmark::State& state, double noise_level) {
  cv::setNumThreads(1);
  const vision::CameraNoise noise = vision::CameraNoise::scaled(noise_level, 7);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    const cv::Mat image = vision::render_chessboard(fixture().camera, kBoard, fixture().poses[frame % 15], noise, frame);
    ++frame;
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK_CAPTURE(BM_RenderChessboard, clean, 0.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderChessboard, moderate, 1.0)->Unit(benchmark::kMillisecond);

void BM_FindChessboard(benchmark::State& state) {
  cv::setNumThreads(1);
  std::size_t n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vision::find_chessboard(fixture().images[n++ % 15], kBoard));
  }
}
BENCHMARK(BM_FindChessboard)->Unit(benchmark::kMillisecond);

void BM_FindNoChessboard(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat blank(720, 1280, CV_8UC3, cv::Scalar(110, 110, 110));
  for (auto _ : state) {
    benchmark::DoNotOptimize(vision::find_chessboard(blank, kBoard));
  }
}
BENCHMARK(BM_FindNoChessboard)->Unit(benchmark::kMillisecond);

/// calibrateCamera alone, on the 15 views' corners.
void BM_CalibrateFifteenViews(benchmark::State& state) {
  cv::setNumThreads(1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(vision::calibrate_lens(fixture().views, {1280, 720}).rms);
  }
}
BENCHMARK(BM_CalibrateFifteenViews)->Unit(benchmark::kMillisecond);

/// From the 15 images: corners, then the calibration.
void BM_CalibrateFifteenImages(benchmark::State& state) {
  cv::setNumThreads(1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(vision::calibrate_lens(fixture().images, kBoard).rms);
  }
}
BENCHMARK(BM_CalibrateFifteenImages)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
