#include "terraclean/vision/calibration.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace terraclean::vision {

namespace {

Vec2 apply_homography(const Eigen::Matrix3d& h, const Vec2& p) {
  const Eigen::Vector3d mapped = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return {mapped.x() / mapped.z(), mapped.y() / mapped.z()};
}

}  // namespace

Calibration::Calibration(ImageSize image, const Eigen::Matrix3d& image_to_floor, std::optional<Intrinsics> intrinsics,
                         std::optional<Distortion> distortion)
    : image_(image),
      image_to_floor_(image_to_floor / image_to_floor(2, 2)),
      floor_to_image_(image_to_floor.inverse()),
      intrinsics_(intrinsics),
      distortion_(distortion) {
  floor_to_image_ /= floor_to_image_(2, 2);
  if (distortion_ && !intrinsics_) {
    throw CalibrationError("a distortion model needs the camera matrix too");
  }
}

Calibration Calibration::of(const PinholeCamera& camera) {
  const Eigen::Matrix3d image_to_floor = camera.floor_to_image().inverse();
  if (camera.distortion().none()) {
    return Calibration(camera.image(), image_to_floor, camera.intrinsics());
  }
  return Calibration(camera.image(), image_to_floor, camera.intrinsics(), camera.distortion());
}

std::optional<Eigen::Vector3d> Calibration::camera_position() const {
  if (!intrinsics_) {
    return std::nullopt;
  }
  // floor_to_image = s K [r1 r2 t]: scale the columns so that r1 and r2 are
  // unit vectors on average, pick the sign that puts the floor in front of
  // the camera, and C = -R^T t with R = [r1 r2 r1 x r2].
  Eigen::Matrix3d m = intrinsics_->matrix().inverse() * floor_to_image_;
  double scale = 2.0 / (m.col(0).norm() + m.col(1).norm());
  if (m(2, 2) * scale < 0.0) {
    scale = -scale;  // t_z > 0: the floor's origin lies in front of the camera
  }
  m *= scale;
  Eigen::Matrix3d rotation;
  rotation.col(0) = m.col(0).normalized();
  rotation.col(1) = m.col(1).normalized();
  rotation.col(2) = rotation.col(0).cross(rotation.col(1));
  const Eigen::Vector3d centre = -rotation.transpose() * m.col(2);
  // The camera looks down at the floor from above.
  return Eigen::Vector3d(centre.x(), centre.y(), std::abs(centre.z()));
}

Vec2 Calibration::to_floor_at_height(const Vec2& pixel, double height) const {
  const Vec2 floor = to_floor(pixel);
  if (height == 0.0) {
    return floor;
  }
  const std::optional<Eigen::Vector3d> camera = camera_position();
  if (!camera) {
    throw CalibrationError("a point above the floor needs a calibration with a camera_matrix");
  }
  // Along the ray from the camera through the floor point, up to `height`.
  const Vec2 foot(camera->x(), camera->y());
  return foot + (floor - foot) * ((camera->z() - height) / camera->z());
}

Vec2 Calibration::undistort(const Vec2& pixel) const {
  if (!intrinsics_ || !distortion_ || distortion_->none()) {
    return pixel;
  }
  const Intrinsics& k = *intrinsics_;
  const Vec2 normalised = distortion_->remove({(pixel.x() - k.cx) / k.fx, (pixel.y() - k.cy) / k.fy});
  return {k.fx * normalised.x() + k.cx, k.fy * normalised.y() + k.cy};
}

Vec2 Calibration::distort(const Vec2& undistorted) const {
  if (!intrinsics_ || !distortion_ || distortion_->none()) {
    return undistorted;
  }
  const Intrinsics& k = *intrinsics_;
  const Vec2 distorted = distortion_->apply({(undistorted.x() - k.cx) / k.fx, (undistorted.y() - k.cy) / k.fy});
  return {k.fx * distorted.x() + k.cx, k.fy * distorted.y() + k.cy};
}

Vec2 Calibration::to_floor(const Vec2& pixel) const { return apply_homography(image_to_floor_, undistort(pixel)); }

Vec2 Calibration::to_image(const Vec2& floor) const { return distort(apply_homography(floor_to_image_, floor)); }

double Calibration::metres_per_pixel(const Vec2& floor) const {
  const Vec2 pixel = to_image(floor);
  const Vec2 right = to_floor(pixel + Vec2{1.0, 0.0}) - floor;
  const Vec2 down = to_floor(pixel + Vec2{0.0, 1.0}) - floor;
  return std::sqrt(std::abs(geometry::cross(right, down)));
}

}  // namespace terraclean::vision
