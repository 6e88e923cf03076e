// The pinhole camera: projection and back-projection agree, the floor
// homography matches the projection of an undistorted camera, distortion
// inverts, and the overhead framing shows the floor it says it shows.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "terraclean/vision/camera.hpp"

namespace terraclean::vision {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

Vec2 apply(const Eigen::Matrix3d& h, const Vec2& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return {q.x() / q.z(), q.y() / q.z()};
}

TEST(VisionCamera, StraightDownShowsTheViewHeightAcrossTheImage) {
  const PinholeCamera camera = PinholeCamera::overhead(OverheadView{});
  const Vec2 centre = *camera.project({0.0, 0.0});
  EXPECT_NEAR(centre.x(), 639.5, 1e-9);
  EXPECT_NEAR(centre.y(), 359.5, 1e-9);
  // 1.2 m across 720 px: +0.6 m in y is at the top edge (v grows downwards).
  EXPECT_NEAR(camera.project({0.0, 0.6})->y(), 359.5 - 360.0, 1e-9);
  EXPECT_NEAR(camera.project({0.6, 0.0})->x(), 639.5 + 360.0, 1e-9);
}

TEST(VisionCamera, FloorPointInvertsProjectionTiltedAndDistorted) {
  OverheadView view;
  view.tilt = 20.0 * kDegree;
  view.tilt_azimuth = 0.7;
  view.distortion = {-0.08, 0.02, 0.001, -0.0005, 0.0};
  const PinholeCamera camera = PinholeCamera::overhead(view);
  for (double x = -0.6; x <= 0.6; x += 0.15) {
    for (double y = -0.5; y <= 0.5; y += 0.125) {
      const auto pixel = camera.project({x, y});
      ASSERT_TRUE(pixel);
      const auto back = camera.floor_point(*pixel);
      ASSERT_TRUE(back);
      EXPECT_NEAR(back->x(), x, 1e-9);
      EXPECT_NEAR(back->y(), y, 1e-9);
    }
  }
}

TEST(VisionCamera, TiltedCameraLooksAtTheCentreFromTheSide) {
  OverheadView view;
  view.tilt = 20.0 * kDegree;
  const PinholeCamera camera = PinholeCamera::overhead(view);
  EXPECT_NEAR(camera.pose().position.z(), 2.0 * std::cos(view.tilt), 1e-12);
  EXPECT_NEAR(camera.pose().position.y(), -2.0 * std::sin(view.tilt), 1e-12);
  const Vec2 centre = *camera.project({0.0, 0.0});
  EXPECT_NEAR(centre.x(), 639.5, 1e-9);
  EXPECT_NEAR(centre.y(), 359.5, 1e-9);
  // Nearer floor (towards the camera's foot) looks bigger.
  const double near_side = (*camera.project({0.1, -0.4}) - *camera.project({-0.1, -0.4})).norm();
  const double far_side = (*camera.project({0.1, 0.4}) - *camera.project({-0.1, 0.4})).norm();
  EXPECT_GT(near_side, far_side * 1.1);
}

TEST(VisionCamera, FloorHomographyMatchesProjectionWithoutDistortion) {
  OverheadView view;
  view.tilt = 15.0 * kDegree;
  view.tilt_azimuth = 2.0;
  const PinholeCamera camera = PinholeCamera::overhead(view);
  const Eigen::Matrix3d h = camera.floor_to_image();
  for (const Vec2& p : {Vec2{0.0, 0.0}, Vec2{0.3, -0.2}, Vec2{-0.5, 0.45}}) {
    const Vec2 projected = *camera.project(p);
    const Vec2 mapped = apply(h, p);
    EXPECT_NEAR(mapped.x(), projected.x(), 1e-9);
    EXPECT_NEAR(mapped.y(), projected.y(), 1e-9);
  }
}

TEST(VisionCamera, DistortionRemoveUndoesApply) {
  const Distortion lens{-0.1, 0.03, 0.002, -0.001, 0.001};
  for (double x = -0.4; x <= 0.4; x += 0.1) {
    for (double y = -0.25; y <= 0.25; y += 0.05) {
      const Vec2 back = lens.remove(lens.apply({x, y}));
      EXPECT_NEAR(back.x(), x, 1e-10);
      EXPECT_NEAR(back.y(), y, 1e-10);
    }
  }
  EXPECT_TRUE(Distortion{}.none());
  EXPECT_FALSE(lens.none());
}

TEST(VisionCamera, PointsBehindTheCameraHaveNoPixel) {
  OverheadView view;
  view.tilt = 60.0 * kDegree;
  const PinholeCamera camera = PinholeCamera::overhead(view);
  // Far behind the camera's foot, on the floor: behind the image plane.
  EXPECT_FALSE(camera.project({0.0, -50.0}));
  // A pixel above the horizon sees no floor.
  EXPECT_FALSE(camera.floor_point({639.5, -5000.0}));
}

TEST(VisionCamera, RejectsImpossibleSettings) {
  OverheadView view;
  view.view_height = 0.0;
  EXPECT_THROW(PinholeCamera::overhead(view), std::invalid_argument);
  EXPECT_THROW(PinholeCamera({0, 720}, {}, {}, {}), std::invalid_argument);
  EXPECT_THROW(PinholeCamera({1280, 720}, {-1.0, 1.0, 0.0, 0.0}, {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace terraclean::vision
