// Calibration from the scene: floor markers seen by a tilted camera with a
// distorting lens, and the territory's outline of known size, give a
// homography good enough for the detector's bounds.

#include <gtest/gtest.h>

#include <string>

#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/detector.hpp"
#include "terraclean/vision/scene_calibration.hpp"
#include "vision_scenes.hpp"

namespace terraclean::vision {
namespace {

using testing::degrees;
using testing::heading_error;
using testing::largest;
using testing::median;

using testing::config_for;
using testing::kegelring;

/// Four markers outside the ring, left and right of it.
std::vector<FloorMarker> floor_markers() {
  return {{1, {-0.8, 0.42}, 0.08, 0.0}, {2, {0.8, 0.42}, 0.08, 0.3}, {3, {0.8, -0.42}, 0.08, 0.0},
          {4, {-0.8, -0.42}, 0.08, -0.2}};
}

std::vector<MarkerPlacement> placements() {
  std::vector<MarkerPlacement> out;
  for (const FloorMarker& marker : floor_markers()) out.push_back({marker.id, marker.center});
  return out;
}

Lens lens_of(const PinholeCamera& camera) { return {camera.intrinsics(), camera.distortion()}; }

/// Largest floor error of `calibration` over a grid of the territory [m].
double largest_floor_error(const Calibration& calibration, const PinholeCamera& camera, double half_width) {
  double worst = 0.0;
  for (double x = -half_width; x <= half_width + 1e-9; x += half_width / 5.0) {
    for (double y = -half_width; y <= half_width + 1e-9; y += half_width / 5.0) {
      const Vec2 floor{x, y};
      worst = std::max(worst, (calibration.to_floor(*camera.project(floor)) - floor).norm());
    }
  }
  return worst;
}

TEST(VisionSceneCalibration, FloorMarkersCalibrateATiltedDistortedCamera) {
  const scenario::Scenario ring = kegelring();
  const PinholeCamera camera = testing::tilted_camera();
  const CameraRenderer renderer(ring, camera, CameraNoise::moderate(3), floor_markers());
  const cv::Mat frame = renderer.render(initial_scene(ring), 0);
  const Calibration calibration = calibrate_from_markers(frame, placements(), lens_of(camera));
  const double error = largest_floor_error(calibration, camera, 0.55);
  RecordProperty("largest_floor_error_mm", std::to_string(1000.0 * error));
  EXPECT_LT(error, 0.002);

  // The detector's bounds hold through this calibration, over three noise seeds.
  const DetectorConfig config = config_for(ring);
  std::vector<double> centres;
  std::vector<double> radii;
  std::vector<double> positions;
  std::vector<double> headings;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const CameraRenderer noisy(ring, camera, CameraNoise::moderate(seed), floor_markers());
    Detector detector(calibration, config);
    const FrameDetections found = detector.detect(noisy.render(initial_scene(ring), seed));
    const testing::ObjectErrors errors = testing::object_errors(ring.objects, found.objects);
    EXPECT_EQ(errors.missed, 0);
    EXPECT_EQ(errors.extra, 0);
    centres.insert(centres.end(), errors.center.begin(), errors.center.end());
    radii.insert(radii.end(), errors.radius.begin(), errors.radius.end());
    ASSERT_TRUE(found.robot);
    positions.push_back((found.robot->position - ring.robot.pose.position).norm());
    headings.push_back(heading_error(found.robot->heading, ring.robot.pose.heading));
    ASSERT_TRUE(found.territory);
    ASSERT_TRUE(found.territory->is_circle());
    EXPECT_LT((found.territory->center() - ring.territory.center()).norm() +
                  std::abs(found.territory->radius() - ring.territory.radius()),
              0.005);
  }
  EXPECT_LT(median(centres), 0.003);
  EXPECT_LT(largest(centres), 0.010);
  EXPECT_LT(largest(radii), 0.003);
  EXPECT_LT(median(positions), 0.003);
  EXPECT_LT(median(headings), degrees(1.0));
}

TEST(VisionSceneCalibration, ACircleOfKnownRadiusCalibratesAStraightCamera) {
  const scenario::Scenario ring = kegelring();
  const PinholeCamera camera = testing::straight_camera();
  const CameraRenderer renderer(ring, camera, CameraNoise::moderate(5));
  const Calibration calibration = calibrate_from_territory(renderer.render(initial_scene(ring), 0), ring.territory);
  EXPECT_LT(largest_floor_error(calibration, camera, 0.5), 0.002);
}

TEST(VisionSceneCalibration, ASquareOfKnownSideCalibratesATiltedCamera) {
  scenario::Scenario square = kegelring();
  square.territory = geometry::ConvexRegion::square({0.0, 0.0}, 0.8);
  square.objects.resize(2);
  const PinholeCamera camera = testing::tilted_camera();
  const CameraRenderer renderer(square, camera, CameraNoise::moderate(5));
  const Calibration calibration =
      calibrate_from_territory(renderer.render(initial_scene(square), 0), square.territory, lens_of(camera));
  EXPECT_LT(largest_floor_error(calibration, camera, 0.4), 0.003);
}

TEST(VisionSceneCalibration, MissingMarkersAreNamed) {
  const scenario::Scenario ring = kegelring();
  const PinholeCamera camera = testing::straight_camera();
  std::vector<FloorMarker> three = floor_markers();
  three.pop_back();
  const CameraRenderer renderer(ring, camera, CameraNoise{}, three);
  const cv::Mat frame = renderer.render(initial_scene(ring), 0);
  try {
    calibrate_from_markers(frame, placements());
    FAIL() << "no error";
  } catch (const CalibrationError& error) {
    EXPECT_NE(std::string(error.what()).find("floor marker 4 is not seen"), std::string::npos) << error.what();
  }
  std::vector<MarkerPlacement> too_few = placements();
  too_few.pop_back();
  EXPECT_THROW(calibrate_from_markers(frame, too_few), CalibrationError);
  std::vector<MarkerPlacement> twice = placements();
  twice[3].id = 1;
  EXPECT_THROW(calibrate_from_markers(frame, twice), CalibrationError);
}

}  // namespace
}  // namespace terraclean::vision
