// The synthetic camera's realism, each option with real rendering and
// detection: the robot's marker drawn at the robot's top height (and the
// detector's correction for it), the frame latency, and JPEG compression;
// the closed loop from pixels with all of them on, reproducibly; and a
// layout where a can is pushed against another, cleared from pixels.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "terraclean/behavior/policy.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/sim_camera.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/perception/vision_perception.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/detector.hpp"

namespace terraclean::sim_loop {
namespace {

using namespace behavior;
using namespace perception;

/// The Kegelring with the robot moved off the camera's axis, where a raised
/// marker is seen farthest from where it is.
scenario::Scenario ring_with_robot_at(const Vec2& position, double marker_height) {
  scenario::Scenario ring = scenario::load_scenario("kegelring");
  ring.robot.pose = {position, 0.3};
  ring.robot.marker_height = marker_height;
  return ring;
}

/// The robot's pose the detector finds in one frame of `scene`.
scenario::Pose detected_robot(const scenario::Scenario& scene, double assumed_height, bool jpeg = false) {
  const vision::PinholeCamera camera = framing_camera(scene);
  const vision::CameraRenderer renderer(scene, camera, vision::CameraNoise::moderate(3));
  cv::Mat frame = renderer.render(vision::initial_scene(scene), 0);
  if (jpeg) jpeg_round_trip(frame, 80);
  vision::Detector detector(vision::Calibration::of(camera),
                            detector_config(scene.robot, scene.line_width, assumed_height));
  const vision::FrameDetections seen = detector.detect(frame);
  EXPECT_TRUE(seen.robot.has_value());
  return seen.robot.value_or(scenario::Pose{});
}

TEST(CameraRealism, ARaisedMarkerIsSeenDisplacedAwayFromTheCameraUnlessTheDetectorKnowsItsHeight) {
  const double height = 0.1;
  const Vec2 truth(0.3, -0.15);
  const scenario::Scenario raised = ring_with_robot_at(truth, height);
  const vision::PinholeCamera camera = framing_camera(raised);
  const Vec2 foot = camera.pose().position.head<2>();
  const double camera_height = camera.pose().position.z();
  // On the floor, found where it is.
  const scenario::Pose flat = detected_robot(ring_with_robot_at(truth, 0.0), 0.0);
  EXPECT_LT((flat.position - truth).norm(), 0.002);
  // Raised, read as if on the floor: pushed away from the camera's foot by
  // h / (H - h) of its distance from it.
  const scenario::Pose naive = detected_robot(raised, 0.0);
  const Vec2 displacement = naive.position - truth;
  const Vec2 outward = (truth - foot).normalized();
  const double expected = height / (camera_height - height) * (truth - foot).norm();
  EXPECT_GT(expected, 0.015);
  EXPECT_NEAR(displacement.dot(outward), expected, 0.002);
  EXPECT_LT(std::abs(geometry::cross(outward, displacement)), 0.002);
  // Read at its height, found where it is.
  const scenario::Pose corrected = detected_robot(raised, height);
  EXPECT_LT((corrected.position - truth).norm(), 0.003);
  EXPECT_LT(std::abs(std::remainder(corrected.heading - 0.3, 2.0 * std::numbers::pi)), 0.02);
}

TEST(CameraRealism, JpegChangesThePixelsButNotWhatIsFound) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  const vision::PinholeCamera camera = framing_camera(ring);
  const vision::CameraRenderer renderer(ring, camera, vision::CameraNoise::moderate(5));
  const cv::Mat raw = renderer.render(vision::initial_scene(ring), 0);
  cv::Mat coded = raw.clone();
  jpeg_round_trip(coded, 80);
  ASSERT_EQ(coded.size(), raw.size());
  ASSERT_EQ(coded.type(), raw.type());
  // Quality 80 smooths the sensor noise and rings at edges: a few grey
  // levels on average, never nothing.
  const double mean_change = cv::norm(raw, coded, cv::NORM_L1) / static_cast<double>(raw.total() * 3);
  EXPECT_GT(mean_change, 0.5);
  EXPECT_LT(mean_change, 6.0);
  cv::Mat worse = raw.clone();
  jpeg_round_trip(worse, 20);
  EXPECT_GT(cv::norm(raw, worse, cv::NORM_L1), cv::norm(raw, coded, cv::NORM_L1)) << "lower quality, more change";
  EXPECT_THROW(jpeg_round_trip(coded, 0), std::invalid_argument);
  EXPECT_THROW(jpeg_round_trip(coded, 101), std::invalid_argument);
  // The detector still finds every can within the moderate-noise bounds.
  vision::DetectorConfig config = detector_config(ring.robot, ring.line_width);
  config.can_radius = can_radius(ring);
  vision::Detector detector(vision::Calibration::of(camera), config);
  const vision::FrameDetections seen = detector.detect(coded);
  ASSERT_EQ(seen.objects.size(), ring.objects.size());
  for (const scenario::Object& object : ring.objects) {
    double nearest = 1.0;
    for (const vision::ObjectBlob& blob : seen.objects) nearest = std::min(nearest, (blob.position - object.position).norm());
    EXPECT_LT(nearest, 0.003) << object.id;
  }
  ASSERT_TRUE(seen.robot.has_value());
  EXPECT_LT((seen.robot->position - ring.robot.pose.position).norm(), 0.003);
}

TEST(CameraRealism, TheExecutiveSeesTheFrameTakenOneCameraPeriodEarlier) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  for (const int latency : {0, 1, 2}) {
    sim::Simulator simulator(ring);
    SimCameraOptions options;
    options.latency = latency;
    options.frame_rate = 30.0;
    const vision::PinholeCamera camera = framing_camera(ring, options);
    SimCamera frames(simulator, camera, vision::CameraNoise::moderate(1), options);
    VisionPerception perception(ring, frames, vision::Calibration::of(camera));
    std::vector<Vec2> truth{simulator.robot().pose.position};  // at every step, 60 a second
    double largest_error = 0.0;
    double largest_lag = 0.0;
    for (int step = 1; step <= 60; ++step) {
      simulator.step({0.25, 0.25});  // straight on at up to 0.25 m/s
      truth.push_back(simulator.robot().pose.position);
      const WorldView view = perception.observe();
      if (step < 2 * latency) {
        EXPECT_EQ(view.time, 0.0) << "a frame from before the start";
        continue;
      }
      const auto taken = static_cast<int>(std::lround(view.time * 60.0));  // the step the frame was taken at
      EXPECT_EQ(step - taken, 2 * latency + step % 2) << "latency " << latency << " at step " << step;
      ASSERT_GE(taken, 0);
      largest_error = std::max(largest_error, (view.robot.position - truth[static_cast<std::size_t>(taken)]).norm());
      largest_lag = std::max(largest_lag, (truth.back() - view.robot.position).norm());
    }
    EXPECT_LT(largest_error, 0.003) << "the pose when the frame was taken, latency " << latency;
    // At 0.25 m/s a step is 4.2 mm of travel, and the view is 2 latency + 1
    // steps old at most.
    const double lag = 0.25 * (2 * latency + 1) / 60.0;
    EXPECT_GT(largest_lag, 0.8 * lag) << "latency " << latency;
    EXPECT_LT(largest_lag, lag + 0.003) << "latency " << latency;
  }
}

TEST(CameraRealism, FramesComeAtTheCamerasRateAndTheViewHoldsBetweenThem) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  sim::Simulator simulator(ring);
  SimCameraOptions options;
  options.frame_rate = 20.0;
  options.latency = 0;
  options.jpeg_quality = 0;
  SimCamera frames(simulator, framing_camera(ring, options), vision::CameraNoise::moderate(), options);
  std::vector<std::uint64_t> indices;
  for (int step = 0; step < 60; ++step) {
    indices.push_back(frames.next()->index);
    simulator.step({0.1, 0.1});
  }
  // 60 steps of 1/60 s: a new frame every third step, 20 in all.
  EXPECT_EQ(indices.front(), 0u);
  EXPECT_EQ(indices.back(), 19u);
  for (std::size_t i = 0; i < indices.size(); ++i) EXPECT_EQ(indices[i], i / 3) << "step " << i;
}

TEST(CameraRealism, BadCameraOptionsAreRefusedByName) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  const auto message = [&](const SimCameraOptions& options) {
    try {
      options.validate();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  SimCameraOptions options;
  options.frame_rate = 0.0;
  EXPECT_NE(message(options).find("frame_rate"), std::string::npos) << message(options);
  options = {};
  options.latency = -1;
  EXPECT_NE(message(options).find("latency must be 0 to 30 frames, got -1"), std::string::npos) << message(options);
  options = {};
  options.jpeg_quality = 101;
  EXPECT_NE(message(options).find("jpeg_quality must be 1 to 100, or 0 for none, got 101"), std::string::npos);
  EXPECT_EQ(message(SimCameraOptions{}), "accepted");

  // A marker above the camera cannot be seen from it: refused by field and value.
  scenario::Scenario high = ring;
  high.robot.marker_height = 2.5;
  SimulateOptions run;
  run.perception = PerceptionKind::vision;
  try {
    simulate(high, run);
    ADD_FAILURE() << "a marker above the camera was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("/robot/marker_height"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("2.5"), std::string::npos) << error.what();
  }
  EXPECT_THROW(vision::CameraRenderer(high, framing_camera(high)), std::invalid_argument);
}

TEST(CameraRealism, KegelringIsClearedFromPixelsWithEveryOptionOnTheSameWayTwice) {
  // Latency of one frame at 30 frames a second, JPEG at 80, the marker on
  // a 10 cm robot, the camera tilted 20 degrees with twice moderate noise.
  scenario::Scenario ring = scenario::load_scenario("kegelring");
  ring.robot.marker_height = 0.1;
  SimulateOptions options;
  options.perception = PerceptionKind::vision;
  options.seed = 7;
  options.camera.tilt = 20.0 * std::numbers::pi / 180.0;
  options.camera.noise = vision::CameraNoise::scaled(2.0);
  ASSERT_EQ(options.camera.latency, 1);
  ASSERT_EQ(options.camera.jpeg_quality, 0) << "JPEG is off by default";
  ASSERT_EQ(options.camera.frame_rate, 30.0);
  options.camera.jpeg_quality = 80;
  const RunResult first = simulate(ring, options);
  ASSERT_EQ(first.outcome, RunOutcome::cleared) << first.reason << "\n" << summarize(first);
  RunResult second = simulate(ring, options);
  RunResult a = first;
  a.wall_time = second.wall_time = 0.0;
  EXPECT_EQ(dump_run(a), dump_run(second));
  options.seed = 8;
  RunResult other = simulate(ring, options);
  other.wall_time = 0.0;
  EXPECT_NE(dump_run(a), dump_run(other)) << "the seed is the camera's noise";
}

TEST(CameraRealism, ACanPushedAgainstAnotherIsClearedFromPixels) {
  // The Kegelring with a second can resting against the inner side of its
  // first: the extended policy pushes the inner can out against the outer
  // one (a group push), and the two leave as one blob the detector must
  // split.
  scenario::Scenario scene = scenario::load_scenario("kegelring");
  const scenario::Object& first = scene.objects[0];
  scenario::Object partner = first;
  partner.id = "can9";
  partner.position = first.position - first.position.normalized() * (2.0 * first.radius + 0.001);
  scene.objects.push_back(partner);
  scene.robot.marker_height = 0.1;
  SimulateOptions options;
  options.executive = policy_config("extended");
  options.policy = "extended";
  ASSERT_EQ(simulate(scene, options).outcome, RunOutcome::cleared) << "ground truth clears it";
  options.perception = PerceptionKind::vision;
  options.seed = 2;
  const RunResult run = simulate(scene, options);
  ASSERT_EQ(run.outcome, RunOutcome::cleared) << run.reason << "\n" << summarize(run);
  for (const ObjectResult& object : run.objects) EXPECT_TRUE(object.removed) << object.id;
}

}  // namespace
}  // namespace terraclean::sim_loop
