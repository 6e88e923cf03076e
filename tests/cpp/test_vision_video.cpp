// A video file round trip: the synthetic camera's frames of a moving robot
// written to MP4, read back through cv::VideoCapture (CaptureSource), and
// detected frame by frame with stable object ids.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include <unistd.h>

#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/detector.hpp"
#include "terraclean/vision/frame_source.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::vision {
namespace {

constexpr int kFrames = 100;

/// The robot's pose in frame `i`: driving a slow arc across the ring.
scenario::Pose robot_at(int i) {
  const double t = i / 25.0;
  return {{-0.3 + 0.12 * t, -0.05 + 0.03 * std::sin(t)}, 0.2 * t};
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

TEST(VisionVideo, RenderedMp4IsDetectedFrameByFrame) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  const PinholeCamera camera = PinholeCamera::overhead(OverheadView{});  // 1.2 m across 720 px
  const CameraRenderer renderer(ring, camera, CameraNoise::moderate(7));
  const auto folder = std::filesystem::temp_directory_path() / ("tc-video-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "run.mp4").string();
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 25.0,
                           cv::Size(camera.image().width, camera.image().height));
    ASSERT_TRUE(writer.isOpened()) << "OpenCV cannot write MP4 here";
    writer.set(cv::VIDEOWRITER_PROP_QUALITY, 100.0);
    SceneState scene = initial_scene(ring);
    for (int i = 0; i < kFrames; ++i) {
      scene.robot = robot_at(i);
      writer.write(renderer.render(scene, static_cast<std::uint64_t>(i)));
    }
  }

  CaptureSource video(path);
  DetectorConfig detection;
  detection.marker_size = ring.robot.marker_size;
  detection.robot_footprint = ring.robot.footprint;
  Detector detector(Calibration::of(camera), detection);
  TrackerConfig tracking;
  tracking.robot_footprint = ring.robot.footprint;
  Tracker tracker(tracking);
  std::vector<double> position_errors;
  std::vector<double> heading_errors;
  std::vector<std::string> first_ids;
  int frames = 0;
  while (const auto frame = video.next()) {
    EXPECT_NEAR(frame->time, frames / 25.0, 1e-3);
    const Detections& seen = tracker.update(detector.detect(frame->image));
    ASSERT_TRUE(seen.territory);
    ASSERT_TRUE(seen.robot) << "frame " << frames;
    EXPECT_FALSE(seen.robot_lost);
    const scenario::Pose truth = robot_at(frames);
    position_errors.push_back((seen.robot->pose.position - truth.position).norm());
    heading_errors.push_back(std::abs(std::remainder(seen.robot->pose.heading - truth.heading, 2.0 * std::numbers::pi)));
    std::vector<std::string> ids;
    for (const auto& object : seen.objects) ids.push_back(object.id);
    if (frames == 0) {
      first_ids = ids;
      EXPECT_EQ(ids.size(), ring.objects.size());
    } else {
      EXPECT_EQ(ids, first_ids) << "frame " << frames;
    }
    ++frames;
  }
  EXPECT_EQ(frames, kFrames);
  // MPEG-4 part 2 blurs the marker's edges a little; the bounds for clean
  // frames (tests/cpp/test_vision_detector.cpp) are 3 mm and 1 degree.
  EXPECT_LT(median(position_errors), 0.003);
  EXPECT_LT(median(heading_errors), 1.0 * std::numbers::pi / 180.0);
  RecordProperty("median_position_error_mm", std::to_string(1000.0 * median(position_errors)));
  std::filesystem::remove_all(folder);
}

TEST(VisionVideo, AMissingSourceIsACameraError) {
  EXPECT_THROW(CaptureSource("/nonexistent/terraclean/video.mp4"), CameraError);
}

}  // namespace
}  // namespace terraclean::vision
