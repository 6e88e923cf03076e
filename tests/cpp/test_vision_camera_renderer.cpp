// CameraRenderer: frame format, reproducible noise, the robot's marker read
// back by OpenCV's ArUco detector along the robot's heading (straight down
// and through a tilted, distorted lens), object colours, the line, boxes
// drawn at their angle, and blur on patches giving exactly the pixels of a
// blurred whole frame. Frames are small (640x360) to keep the suite fast,
// but for the marker tests, which use the real 1280x720.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/camera_renderer.hpp"

namespace terraclean::vision {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

const scenario::Scenario& kegelring() {
  static const scenario::Scenario ring = scenario::load_scenario(TERRACLEAN_EXAMPLES_DIR "/kegelring.json");
  return ring;
}

PinholeCamera straight_down(int width = 640, int height = 360) {
  OverheadView view;
  view.view_height = 1.3;
  view.image = {width, height};
  return PinholeCamera::overhead(view);
}

PinholeCamera tilted_distorted(int width = 640, int height = 360) {
  OverheadView view;
  view.view_height = 1.3;
  view.image = {width, height};
  view.tilt = 20.0 * kDegree;
  view.distortion.k1 = -0.05;
  return PinholeCamera::overhead(view);
}

cv::Vec3b pixel_at(const cv::Mat& frame, const PinholeCamera& camera, const Vec2& floor) {
  const auto pixel = camera.project(floor);
  EXPECT_TRUE(pixel.has_value());
  return frame.at<cv::Vec3b>(static_cast<int>(std::lround(pixel->y())), static_cast<int>(std::lround(pixel->x())));
}

int chroma(const cv::Vec3b& bgr) {
  return std::max({bgr[0], bgr[1], bgr[2]}) - std::min({bgr[0], bgr[1], bgr[2]});
}

double angle_difference(double a, double b) { return std::remainder(a - b, 2.0 * std::numbers::pi); }

struct SeenMarker {
  int id;
  std::vector<cv::Point2f> corners;
};

std::vector<SeenMarker> detect_markers(const cv::Mat& frame) {
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const auto parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(frame, dictionary, corners, ids, parameters);
  std::vector<SeenMarker> seen;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    seen.push_back({ids[i], corners[i]});
  }
  return seen;
}

/// The robot pose read from marker id 0: centre and corner 0 -> 1 heading on the floor.
std::optional<scenario::Pose> marker_pose(const cv::Mat& frame, const PinholeCamera& camera, int id = 0) {
  for (const SeenMarker& marker : detect_markers(frame)) {
    if (marker.id != id) {
      continue;
    }
    std::vector<Vec2> floor;
    for (const cv::Point2f& corner : marker.corners) {
      const auto p = camera.floor_point({corner.x, corner.y});
      if (!p) {
        return std::nullopt;
      }
      floor.push_back(*p);
    }
    const Vec2 along = floor[1] - floor[0];
    return scenario::Pose{0.25 * (floor[0] + floor[1] + floor[2] + floor[3]), std::atan2(along.y(), along.x())};
  }
  return std::nullopt;
}

TEST(CameraRenderer, FrameHasTheCameraSizeAndIsBgr) {
  const CameraRenderer renderer(kegelring(), straight_down(320, 200), CameraNoise::moderate());
  const cv::Mat frame = renderer.render(initial_scene(kegelring()));
  EXPECT_EQ(frame.cols, 320);
  EXPECT_EQ(frame.rows, 200);
  EXPECT_EQ(frame.type(), CV_8UC3);
  EXPECT_EQ(renderer.background().size(), frame.size());

  cv::Mat reused(200, 320, CV_8UC3);
  const uchar* storage = reused.data;
  renderer.render(initial_scene(kegelring()), 0, reused);
  EXPECT_EQ(reused.data, storage) << "a frame of the right size is not reallocated";
  cv::Mat wrong(10, 10, CV_8UC1);
  renderer.render(initial_scene(kegelring()), 0, wrong);
  EXPECT_EQ(wrong.size(), frame.size());
  EXPECT_EQ(wrong.type(), CV_8UC3);
}

TEST(CameraRenderer, SameInputsGiveTheSameBytes) {
  const SceneState scene = initial_scene(kegelring());
  const CameraRenderer first(kegelring(), straight_down(), CameraNoise::moderate(11));
  const CameraRenderer second(kegelring(), straight_down(), CameraNoise::moderate(11));
  const cv::Mat a = first.render(scene, 5);
  EXPECT_EQ(cv::norm(a, first.render(scene, 5), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a, second.render(scene, 5), cv::NORM_INF), 0.0);

  cv::Mat staged;
  first.draw_scene(scene, staged);
  add_sensor_noise(staged, first.noise(), 5);
  EXPECT_EQ(cv::norm(a, staged, cv::NORM_INF), 0.0) << "render() is draw_scene() then add_sensor_noise()";
}

TEST(CameraRenderer, NoiseChangesWithTheFrameIndexAndTheSeed) {
  const SceneState scene = initial_scene(kegelring());
  const CameraRenderer noisy(kegelring(), straight_down(), CameraNoise::moderate(11));
  const cv::Mat a = noisy.render(scene, 1);
  const cv::Mat b = noisy.render(scene, 2);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1) / static_cast<double>(a.total() * 3), 1.0);
  const CameraRenderer other_seed(kegelring(), straight_down(), CameraNoise::moderate(12));
  EXPECT_GT(cv::norm(a, other_seed.render(scene, 1), cv::NORM_L1) / static_cast<double>(a.total() * 3), 1.0);

  const CameraRenderer clean(kegelring(), straight_down(), CameraNoise{});
  EXPECT_EQ(cv::norm(clean.render(scene, 1), clean.render(scene, 2), cv::NORM_INF), 0.0);
}

TEST(CameraRenderer, GaussianNoiseHasTheRequestedSpread) {
  cv::Mat flat(200, 300, CV_8UC3, cv::Scalar(120, 120, 120));
  CameraNoise noise;
  noise.gaussian = 6.0;
  add_sensor_noise(flat, noise, 3);
  cv::Scalar mean;
  cv::Scalar deviation;
  cv::meanStdDev(flat.reshape(1), mean, deviation);
  EXPECT_NEAR(mean[0], 120.0, 0.1);
  EXPECT_NEAR(deviation[0], std::sqrt(6.0 * 6.0 + 1.0 / 12.0), 0.1);  // rounding adds 1/12
}

TEST(CameraRenderer, SaltSetsTheRequestedFractionOfPixels) {
  cv::Mat flat(200, 300, CV_8UC3, cv::Scalar(120, 120, 120));
  CameraNoise noise;
  noise.salt = 0.01;
  add_sensor_noise(flat, noise, 3);
  cv::Mat grey;
  cv::cvtColor(flat, grey, cv::COLOR_BGR2GRAY);
  const int black = cv::countNonZero(grey == 0);
  const int white = cv::countNonZero(grey == 255);
  EXPECT_NEAR(black + white, 600, 60);  // distinct positions: a few may repeat
  EXPECT_GT(black, 200);
  EXPECT_GT(white, 200);
}

TEST(CameraRenderer, RejectsOutOfRangeNoise) {
  CameraNoise noise;
  noise.salt = 1.5;
  EXPECT_THROW(CameraRenderer(kegelring(), straight_down(64, 36), noise), std::invalid_argument);
  EXPECT_THROW(CameraNoise::scaled(-1.0), std::invalid_argument);
  const CameraNoise doubled = CameraNoise::scaled(2.0, 4);
  EXPECT_DOUBLE_EQ(doubled.gaussian, 2.0 * CameraNoise::moderate().gaussian);
  EXPECT_EQ(doubled.seed, 4U);
  const CameraNoise off = CameraNoise::scaled(0.0);
  EXPECT_EQ(off.gaussian + off.salt + off.blur + off.gradient + off.vignetting, 0.0);
}

class MarkerHeading : public ::testing::TestWithParam<bool> {};

TEST_P(MarkerHeading, DetectorReadsTheRobotPoseAlongItsHeading) {
  const bool tilted = GetParam();
  // Full size: the marker is 33 px wide, as the detector will see it.
  const PinholeCamera camera = tilted ? tilted_distorted(1280, 720) : straight_down(1280, 720);
  const CameraRenderer renderer(kegelring(), camera, CameraNoise::moderate(3));
  SceneState scene = initial_scene(kegelring());
  for (const double heading_deg : {0.0, 37.0, 90.0, 163.0, -120.0}) {
    scene.robot = scenario::Pose{{0.12, -0.08}, heading_deg * kDegree};
    const cv::Mat frame = renderer.render(scene, 1);
    const auto pose = marker_pose(frame, camera);
    ASSERT_TRUE(pose.has_value()) << "marker not found at heading " << heading_deg << " deg";
    EXPECT_LT(std::abs(angle_difference(pose->heading, scene.robot->heading)), 1.0 * kDegree)
        << "heading " << heading_deg << " deg read as " << pose->heading / kDegree;
    EXPECT_LT((pose->position - scene.robot->position).norm(), 0.003);
  }
}

INSTANTIATE_TEST_SUITE_P(StraightDownAndTilted, MarkerHeading, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return param_info.param ? "Tilted20DegDistorted" : "StraightDown";
                         });

TEST(CameraRenderer, FloorMarkersAreReadWithTheirIdAndAngle) {
  const PinholeCamera camera = tilted_distorted(1280, 720);
  const std::vector<FloorMarker> markers{{3, {0.4, 0.4}, 0.06, 0.5}, {7, {-0.45, -0.35}, 0.08, -2.0}};
  const CameraRenderer renderer(kegelring(), camera, CameraNoise::moderate(), markers);
  SceneState no_robot = initial_scene(kegelring());
  no_robot.robot.reset();
  const cv::Mat frame = renderer.render(no_robot);
  for (const FloorMarker& marker : markers) {
    const auto pose = marker_pose(frame, camera, marker.id);
    ASSERT_TRUE(pose.has_value()) << "floor marker " << marker.id;
    EXPECT_LT(std::abs(angle_difference(pose->heading, marker.angle)), 1.0 * kDegree);
    EXPECT_LT((pose->position - marker.center).norm(), 0.003);
  }
  EXPECT_FALSE(marker_pose(frame, camera, 0).has_value()) << "no robot, no robot marker";
}

TEST(CameraRenderer, ObjectsAreSaturatedAndTheRobotFloorAndLineAreNot) {
  const PinholeCamera camera = tilted_distorted();
  const CameraRenderer renderer(kegelring(), camera, CameraNoise::moderate(5));
  const SceneState scene = initial_scene(kegelring());
  const cv::Mat frame = renderer.render(scene, 2);
  std::vector<cv::Vec3b> colours;
  for (const scenario::Object& object : scene.objects) {
    const cv::Vec3b centre = pixel_at(frame, camera, object.position);
    EXPECT_GE(chroma(centre), 90) << object.id << " " << centre;
    colours.push_back(centre);
  }
  // Neighbouring palette entries differ clearly.
  for (std::size_t i = 1; i < colours.size(); ++i) {
    EXPECT_GT(cv::norm(cv::Vec3d(colours[i]) - cv::Vec3d(colours[i - 1])), 60.0) << "objects " << i - 1 << ", " << i;
  }
  // The robot body, away from the plate, and the floor: unsaturated.
  const scenario::Pose robot = *scene.robot;
  const Vec2 body_edge = robot.position + 0.065 * Vec2(std::cos(robot.heading), std::sin(robot.heading));
  const cv::Vec3b body = pixel_at(frame, camera, body_edge);
  EXPECT_LE(chroma(body), 30) << body;
  EXPECT_NEAR(body[1], 140 * 0.95, 25);
  const cv::Vec3b floor = pixel_at(frame, camera, {-0.1, 0.15});
  EXPECT_LE(chroma(floor), 30) << floor;
  EXPECT_GT(floor[1], 150);
  // Line pixels, mid-line all around the ring, are dark.
  const double mid_line = kegelring().territory.radius() + 0.5 * kegelring().line_width;
  for (int k = 0; k < 12; ++k) {
    const double angle = k * std::numbers::pi / 6.0;
    const cv::Vec3b line = pixel_at(frame, camera, mid_line * Vec2(std::cos(angle), std::sin(angle)));
    EXPECT_LT(std::max({line[0], line[1], line[2]}), 70) << "line at " << k * 30 << " deg: " << line;
  }
  // Just inside and outside the line: floor.
  EXPECT_GT(pixel_at(frame, camera, {0.5 - 0.012, 0.0})[1], 140);
  EXPECT_GT(pixel_at(frame, camera, {0.55 + 0.012, 0.0})[1], 140);
}

/// The pixels of a saturated object's blob, as floor points [m].
std::vector<Vec2> saturated_floor_points(const cv::Mat& frame, const PinholeCamera& camera) {
  std::vector<Vec2> points;
  for (int v = 0; v < frame.rows; ++v) {
    for (int u = 0; u < frame.cols; ++u) {
      if (chroma(frame.at<cv::Vec3b>(v, u)) > 80) {
        points.push_back(*camera.floor_point({static_cast<double>(u), static_cast<double>(v)}));
      }
    }
  }
  return points;
}

TEST(CameraRenderer, BoxIsDrawnAtItsAngleAndSize) {
  const PinholeCamera camera = tilted_distorted();
  const CameraRenderer renderer(kegelring(), camera);
  scenario::Object box;
  box.id = "box1";
  box.position = {0.1, 0.05};
  box.shape = scenario::ObjectShape::box;
  box.size = {0.12, 0.04};
  box.angle = 0.6;
  box.radius = 0.065;
  SceneState scene;
  scene.objects = {box};
  const auto points = saturated_floor_points(renderer.render(scene), camera);
  ASSERT_GT(points.size(), 100U);
  // Principal axis of the blob on the floor, and its extent along and across it.
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : points) {
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Vec2& p : points) {
    scatter += (p - mean) * (p - mean).transpose();
  }
  const double axis = 0.5 * std::atan2(2.0 * scatter(0, 1), scatter(0, 0) - scatter(1, 1));
  EXPECT_LT(std::abs(std::remainder(axis - box.angle, std::numbers::pi)), 1.0 * kDegree);
  EXPECT_LT((mean - box.position).norm(), 0.002);
  double along = 0.0;
  double across = 0.0;
  for (const Vec2& p : points) {
    along = std::max(along, std::abs((p - mean).dot(Vec2(std::cos(axis), std::sin(axis)))));
    across = std::max(across, std::abs((p - mean).dot(Vec2(-std::sin(axis), std::cos(axis)))));
  }
  EXPECT_NEAR(2.0 * along, box.size.x(), 0.006);
  EXPECT_NEAR(2.0 * across, box.size.y(), 0.006);
}

TEST(CameraRenderer, CansAreDrawnAtTheirRadiusWithADarkerRim) {
  const PinholeCamera camera = straight_down();
  const CameraRenderer renderer(kegelring(), camera);
  SceneState scene;
  scene.objects = {kegelring().objects[0]};
  const cv::Mat frame = renderer.render(scene);
  const auto points = saturated_floor_points(frame, camera);
  const scenario::Object& can = scene.objects[0];
  const double pixel_area = std::pow(1.3 / 360.0, 2);
  EXPECT_NEAR(static_cast<double>(points.size()) * pixel_area, std::numbers::pi * can.radius * can.radius,
              0.08 * std::numbers::pi * can.radius * can.radius);
  const cv::Vec3b centre = pixel_at(frame, camera, can.position);
  const cv::Vec3b rim = pixel_at(frame, camera, can.position + Vec2(0.8 * can.radius, 0.0));
  EXPECT_LT(std::max({rim[0], rim[1], rim[2]}), std::max({centre[0], centre[1], centre[2]}));
}

TEST(CameraRenderer, BlurredPatchesMatchBlurringTheWholeScene) {
  const PinholeCamera camera = straight_down(320, 180);
  CameraNoise blur_only;
  blur_only.blur = 1.2;
  blur_only.vignetting = 0.2;
  CameraNoise falloff_only;
  falloff_only.vignetting = 0.2;
  const CameraRenderer sharp(kegelring(), camera, falloff_only);
  const CameraRenderer blurred(kegelring(), camera, blur_only);
  SceneState scene = initial_scene(kegelring());
  scene.objects[1].position = {0.05, 0.62};  // partly beyond the image's top edge
  scene.objects[7].position = scene.robot->position + Vec2(0.075 + 0.036, 0.0);  // touching the robot's front
  cv::Mat expected;
  const int size = cvRound(blur_only.blur * 6.0 + 1.0) | 1;
  cv::GaussianBlur(sharp.render(scene), expected, cv::Size(size, size), blur_only.blur, blur_only.blur);
  EXPECT_EQ(cv::norm(blurred.render(scene), expected, cv::NORM_INF), 0.0);
}

TEST(CameraRenderer, BrightnessFallsTowardsTheRightAndTheCorners) {
  CameraNoise falloff;
  falloff.gradient = 0.15;
  const CameraRenderer graded(kegelring(), straight_down(), falloff);
  const cv::Mat frame = graded.background();
  // Beyond the line on both sides of the ring the floor is the same grey,
  // but for the texture.
  const double left = cv::mean(frame(cv::Rect(0, 100, 40, 160)))[1];
  const double right = cv::mean(frame(cv::Rect(600, 100, 40, 160)))[1];
  EXPECT_NEAR(right / left, 1.0 - 0.15 * (620.0 / 639.0 - 20.0 / 639.0), 0.03);

  CameraNoise vignetting;
  vignetting.vignetting = 0.2;
  const cv::Mat dim = CameraRenderer(kegelring(), straight_down(), vignetting).background();
  const double corner = cv::mean(dim(cv::Rect(0, 0, 8, 8)))[1];
  const double corner_flat = cv::mean(CameraRenderer(kegelring(), straight_down()).background()(cv::Rect(0, 0, 8, 8)))[1];
  EXPECT_NEAR(corner / corner_flat, 0.8, 0.02);
}

TEST(CameraRenderer, InitialSceneIsTheScenarioAsInItsFile) {
  const SceneState scene = initial_scene(kegelring());
  ASSERT_EQ(scene.objects.size(), kegelring().objects.size());
  EXPECT_EQ(scene.objects[3].id, kegelring().objects[3].id);
  ASSERT_TRUE(scene.robot.has_value());
  EXPECT_EQ(scene.robot->position, kegelring().robot.pose.position);
  EXPECT_EQ(scene.robot->heading, kegelring().robot.pose.heading);
}

}  // namespace
}  // namespace terraclean::vision
