// The detector against ground truth: frames drawn with plain OpenCV
// primitives, and CameraRenderer frames at several noise levels, for a camera
// straight above and one tilted 20 degrees with lens distortion. The bounds
// are those of the Kegelring scale (600 px per metre): centres within 3 mm
// median and 10 mm worst, radii within 3 mm, the robot within 3 mm and 1
// degree, the territory within 5 mm.

#include <gtest/gtest.h>

#include <string>

#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/detector.hpp"
#include "vision_scenes.hpp"

namespace terraclean::vision {
namespace {

using testing::degrees;
using testing::heading_error;
using testing::largest;
using testing::median;

using testing::config_for;
using testing::kegelring;

/// A square territory of side 0.8 m with cans and boxes.
scenario::Scenario square_scene() {
  scenario::Scenario scene = kegelring();
  scene.territory = geometry::ConvexRegion::square({0.0, 0.0}, 0.8);
  scene.objects.resize(4);
  scene.objects[0].position = {0.25, 0.2};
  scene.objects[1].position = {-0.25, 0.22};
  scene.objects[2].position = {-0.2, -0.25};
  scene.objects[3].shape = scenario::ObjectShape::box;
  scene.objects[3].size = {0.07, 0.05};
  scene.objects[3].angle = 0.4;
  scene.objects[3].radius = 0.5 * std::hypot(0.07, 0.05);
  scene.objects[3].position = {0.22, -0.2};
  scene.robot.pose = {{0.0, 0.02}, 0.7};
  return scene;
}

/// Largest distance from a true vertex to the nearest detected one [m].
double vertex_error(const geometry::ConvexRegion& truth, const geometry::ConvexRegion& found) {
  double worst = 0.0;
  for (const Vec2& v : truth.vertices()) {
    double nearest = 1e9;
    for (const Vec2& w : found.vertices()) nearest = std::min(nearest, (v - w).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

FrameDetections detect_rendered(const scenario::Scenario& scene, const PinholeCamera& camera, double level,
                                std::uint64_t seed) {
  const CameraRenderer renderer(scene, camera, CameraNoise::scaled(level, seed));
  Detector detector(Calibration::of(camera), config_for(scene));
  return detector.detect(renderer.render(initial_scene(scene), seed));
}

/// Every error over a few noise seeds, asserted against the bounds.
void expect_within_bounds(const scenario::Scenario& scene, const PinholeCamera& camera, double level) {
  testing::ObjectErrors all;
  std::vector<double> robot_position;
  std::vector<double> robot_heading;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const FrameDetections found = detect_rendered(scene, camera, level, seed);
    const testing::ObjectErrors errors = testing::object_errors(scene.objects, found.objects);
    EXPECT_EQ(errors.missed, 0) << "seed " << seed;
    EXPECT_EQ(errors.extra, 0) << "seed " << seed;
    all.center.insert(all.center.end(), errors.center.begin(), errors.center.end());
    all.radius.insert(all.radius.end(), errors.radius.begin(), errors.radius.end());
    ASSERT_TRUE(found.robot.has_value()) << "seed " << seed;
    robot_position.push_back((found.robot->position - scene.robot.pose.position).norm());
    robot_heading.push_back(heading_error(found.robot->heading, scene.robot.pose.heading));
    ASSERT_TRUE(found.territory.has_value()) << "seed " << seed;
    ASSERT_EQ(found.territory->is_circle(), scene.territory.is_circle()) << "seed " << seed;
    if (scene.territory.is_circle()) {
      EXPECT_LT((found.territory->center() - scene.territory.center()).norm(), 0.005);
      EXPECT_NEAR(found.territory->radius(), scene.territory.radius(), 0.005);
    } else {
      EXPECT_EQ(found.territory->vertices().size(), scene.territory.vertices().size());
      EXPECT_LT(vertex_error(scene.territory, *found.territory), 0.005);
    }
  }
  EXPECT_LT(median(all.center), 0.003);
  EXPECT_LT(largest(all.center), 0.010);
  EXPECT_LT(largest(all.radius), 0.003);
  EXPECT_LT(median(robot_position), 0.003);
  EXPECT_LT(median(robot_heading), degrees(1.0));
}

TEST(VisionDetector, FindsEverythingInAFrameDrawnWithPrimitives) {
  const scenario::Scenario scene = kegelring();
  const PinholeCamera camera = testing::straight_camera();
  Detector detector(Calibration::of(camera), config_for(scene));
  const FrameDetections found = detector.detect(testing::draw_scene(scene, camera));

  ASSERT_TRUE(found.territory.has_value());
  ASSERT_TRUE(found.territory->is_circle());
  EXPECT_LT((found.territory->center() - scene.territory.center()).norm(), 0.003);
  EXPECT_NEAR(found.territory->radius(), scene.territory.radius(), 0.003);

  const testing::ObjectErrors errors = testing::object_errors(scene.objects, found.objects);
  EXPECT_EQ(errors.missed, 0);
  EXPECT_EQ(errors.extra, 0);
  EXPECT_LT(largest(errors.center), 0.003);
  EXPECT_LT(largest(errors.radius), 0.003);
  for (const ObjectBlob& blob : found.objects) EXPECT_TRUE(blob.inside);

  ASSERT_TRUE(found.robot.has_value());
  EXPECT_LT((found.robot->position - scene.robot.pose.position).norm(), 0.003);
  EXPECT_LT(heading_error(found.robot->heading, scene.robot.pose.heading), degrees(1.0));
}

TEST(VisionDetector, AMarkerAboveTheFloorIsPlacedByItsHeight) {
  scenario::Scenario scene = kegelring();
  scene.robot.pose = {{0.35, 0.25}, 0.8};  // off-centre, where the parallax is large
  scene.objects.clear();
  const PinholeCamera camera = testing::straight_camera();
  const cv::Mat frame = testing::draw_scene(scene, camera, 0.1);
  DetectorConfig config = config_for(scene);
  Detector flat(Calibration::of(camera), config);
  const auto seen_flat = flat.detect(frame).robot;
  config.marker_height = 0.1;
  Detector raised(Calibration::of(camera), config);
  const auto seen_raised = raised.detect(frame).robot;
  ASSERT_TRUE(seen_flat && seen_raised);
  // On the floor plane the 10 cm marker looks 0.43 * 0.1 / 1.9 = 2.3 cm further out.
  EXPECT_GT((seen_flat->position - scene.robot.pose.position).norm(), 0.015);
  EXPECT_LT((seen_raised->position - scene.robot.pose.position).norm(), 0.003);
  EXPECT_LT(heading_error(seen_raised->heading, scene.robot.pose.heading), degrees(1.0));
  // Without a camera matrix the height cannot be used.
  const Calibration homography_only(camera.image(), Calibration::of(camera).image_to_floor());
  EXPECT_THROW(Detector(homography_only, config), CalibrationError);
}

TEST(VisionDetector, MeetsTheBoundsAtModerateNoiseStraightDown) {
  expect_within_bounds(kegelring(), testing::straight_camera(), 1.0);
}

TEST(VisionDetector, MeetsTheBoundsAtModerateNoiseTiltedAndDistorted) {
  expect_within_bounds(kegelring(), testing::tilted_camera(), 1.0);
}

TEST(VisionDetector, FindsASquareTerritoryAndBoxesStraightDown) {
  expect_within_bounds(square_scene(), testing::straight_camera(), 1.0);
}

TEST(VisionDetector, FindsASquareTerritoryAndBoxesTiltedAndDistorted) {
  expect_within_bounds(square_scene(), testing::tilted_camera(), 1.0);
}

TEST(VisionDetector, FindsEveryObjectFromCleanToTwiceModerateNoise) {
  const scenario::Scenario scene = kegelring();
  for (const double level : {0.0, 0.5, 2.0}) {
    const FrameDetections found = detect_rendered(scene, testing::tilted_camera(), level, 7);
    const testing::ObjectErrors errors = testing::object_errors(scene.objects, found.objects);
    EXPECT_EQ(errors.missed, 0) << "level " << level;
    EXPECT_EQ(errors.extra, 0) << "level " << level;
    EXPECT_LT(largest(errors.center), 0.010) << "level " << level;
    EXPECT_TRUE(found.robot.has_value()) << "level " << level;
    EXPECT_TRUE(found.territory.has_value()) << "level " << level;
  }
}

TEST(VisionDetector, TerritoryHoldsWithTheRobotAndAnObjectOnTheLine) {
  scenario::Scenario scene = kegelring();
  scene.robot.pose = {{0.0, -0.5}, 0.3};       // Marker centred on the inner edge.
  scene.objects[0].position = {0.51, 0.0};    // Straddling the line: partly inside.
  scene.objects[1].position = {-0.62, 0.05};  // Beyond the line: fully outside.
  scene.objects.erase(scene.objects.begin() + 4);  // can5 would lie under the robot.
  const PinholeCamera camera = testing::tilted_camera();
  const FrameDetections found = detect_rendered(scene, camera, 1.0, 3);

  ASSERT_TRUE(found.territory.has_value());
  ASSERT_TRUE(found.territory->is_circle());
  EXPECT_LT((found.territory->center() - scene.territory.center()).norm(), 0.005);
  EXPECT_NEAR(found.territory->radius(), scene.territory.radius(), 0.005);
  const testing::ObjectErrors errors = testing::object_errors(scene.objects, found.objects);
  EXPECT_EQ(errors.missed, 0);
  EXPECT_EQ(errors.extra, 0);
  for (const ObjectBlob& blob : found.objects) {
    const double truth = scene.territory.signed_distance(blob.position);
    if ((blob.position - scene.objects[1].position).norm() < 0.01) {
      EXPECT_FALSE(blob.inside);
    } else {
      EXPECT_TRUE(blob.inside) << "at distance " << truth;
    }
  }
  ASSERT_TRUE(found.robot.has_value());
  EXPECT_LT((found.robot->position - scene.robot.pose.position).norm(), 0.003);
}

TEST(VisionDetector, FollowsTheMarkerNearByAndFindsItAfterAJump) {
  scenario::Scenario scene = kegelring();
  const PinholeCamera camera = testing::straight_camera();
  const CameraRenderer renderer(scene, camera, CameraNoise::moderate(5));
  Detector detector(Calibration::of(camera), config_for(scene));
  SceneState state = initial_scene(scene);
  const std::vector<scenario::Pose> path{{{-0.02, 0.0}, 0.0}, {{0.02, 0.01}, 0.2}, {{0.06, 0.02}, 0.4},
                                         {{0.1, -0.35}, -1.0}, {{0.12, -0.33}, -0.9}};
  for (std::size_t i = 0; i < path.size(); ++i) {
    state.robot = path[i];
    state.objects.clear();
    const FrameDetections found = detector.detect(renderer.render(state, i));
    ASSERT_TRUE(found.robot.has_value()) << "frame " << i;
    EXPECT_LT((found.robot->position - path[i].position).norm(), 0.003) << "frame " << i;
    EXPECT_LT(heading_error(found.robot->heading, path[i].heading), degrees(1.0)) << "frame " << i;
    EXPECT_GT(found.times.total, 0.0);
    if (i > 0) {
      EXPECT_LT(found.times.territory, 0.1) << "the territory is kept";
    }
  }
  state.robot.reset();
  EXPECT_FALSE(detector.detect(renderer.render(state, 9)).robot.has_value());
}

TEST(VisionDetector, RefindsTheTerritoryWhenAsked) {
  scenario::Scenario scene = kegelring();
  const PinholeCamera camera = testing::straight_camera();
  Detector detector(Calibration::of(camera), config_for(scene));
  ASSERT_TRUE(detector.detect(CameraRenderer(scene, camera).render(initial_scene(scene))).territory.has_value());
  scene.territory = geometry::ConvexRegion::circle({0.05, 0.0}, 0.4);
  const cv::Mat moved = CameraRenderer(scene, camera).render(initial_scene(scene));
  EXPECT_NEAR(detector.detect(moved).territory->radius(), 0.5, 0.005) << "kept";
  detector.refind_territory();
  EXPECT_NEAR(detector.detect(moved).territory->radius(), 0.4, 0.005);
}

}  // namespace
}  // namespace terraclean::vision
