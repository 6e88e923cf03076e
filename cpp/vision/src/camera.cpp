#include "terraclean/vision/camera.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace terraclean::vision {

Eigen::Matrix3d Intrinsics::matrix() const {
  Eigen::Matrix3d k;
  k << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return k;
}

Vec2 Distortion::apply(const Vec2& normalised) const {
  const double x = normalised.x();
  const double y = normalised.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Vec2 Distortion::remove(const Vec2& distorted) const {
  if (none()) {
    return distorted;
  }
  // Fixed-point iteration x = (x_d - tangential(x)) / radial(x), the scheme
  // cv::undistortPoints uses; it converges for the mild distortion of real
  // lenses within the image.
  Vec2 point = distorted;
  for (int i = 0; i < 20; ++i) {
    const double x = point.x();
    const double y = point.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    const Vec2 next{(distorted.x() - dx) / radial, (distorted.y() - dy) / radial};
    if ((next - point).squaredNorm() < 1e-24) {
      return next;
    }
    point = next;
  }
  return point;
}

PinholeCamera::PinholeCamera(ImageSize image, Intrinsics intrinsics, Distortion distortion, CameraPose pose)
    : image_(image), intrinsics_(intrinsics), distortion_(distortion), pose_(pose) {
  if (image.width <= 0 || image.height <= 0) {
    throw std::invalid_argument("camera image size must be positive, got " + std::to_string(image.width) + "x" +
                                std::to_string(image.height));
  }
  if (!(intrinsics.fx > 0.0) || !(intrinsics.fy > 0.0)) {
    throw std::invalid_argument("camera focal lengths must be > 0");
  }
}

PinholeCamera PinholeCamera::overhead(const OverheadView& view) {
  if (!(view.view_height > 0.0) || !(view.distance > 0.0) || !(std::abs(view.tilt) < 1.4)) {
    throw std::invalid_argument("overhead camera: view_height and distance must be > 0 and |tilt| < 1.4 rad");
  }
  const Eigen::Vector3d target(view.center.x(), view.center.y(), 0.0);
  const Eigen::Vector3d foot_direction(std::cos(view.tilt_azimuth), std::sin(view.tilt_azimuth), 0.0);
  const Eigen::Vector3d position =
      target + view.distance * (std::sin(view.tilt) * foot_direction + std::cos(view.tilt) * Eigen::Vector3d::UnitZ());
  // Optical axis towards the target; image x (u) as close to floor +x as the
  // tilt allows; image y (v) completes the right-handed camera frame.
  const Eigen::Vector3d z_axis = (target - position).normalized();
  Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z_axis) * z_axis;
  if (x_axis.norm() < 1e-9) {
    x_axis = Eigen::Vector3d::UnitY().cross(z_axis);
  }
  x_axis.normalize();
  const Eigen::Vector3d y_axis = z_axis.cross(x_axis);
  CameraPose pose;
  pose.position = position;
  pose.world_to_camera.row(0) = x_axis.transpose();
  pose.world_to_camera.row(1) = y_axis.transpose();
  pose.world_to_camera.row(2) = z_axis.transpose();

  Intrinsics intrinsics;
  intrinsics.fy = view.image.height * view.distance / view.view_height;
  intrinsics.fx = intrinsics.fy;
  intrinsics.cx = 0.5 * (view.image.width - 1);
  intrinsics.cy = 0.5 * (view.image.height - 1);
  return PinholeCamera(view.image, intrinsics, view.distortion, pose);
}

std::optional<Vec2> PinholeCamera::project(const Vec2& floor) const {
  return project_point(Eigen::Vector3d(floor.x(), floor.y(), 0.0));
}

std::optional<Vec2> PinholeCamera::project_point(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d camera = pose_.world_to_camera * (point - pose_.position);
  if (camera.z() <= 1e-9) {
    return std::nullopt;
  }
  const Vec2 distorted = distortion_.apply({camera.x() / camera.z(), camera.y() / camera.z()});
  return Vec2{intrinsics_.fx * distorted.x() + intrinsics_.cx, intrinsics_.fy * distorted.y() + intrinsics_.cy};
}

std::optional<Vec2> PinholeCamera::floor_point(const Vec2& pixel) const {
  const Vec2 normalised = distortion_.remove(
      {(pixel.x() - intrinsics_.cx) / intrinsics_.fx, (pixel.y() - intrinsics_.cy) / intrinsics_.fy});
  const Eigen::Vector3d ray = pose_.world_to_camera.transpose() * Eigen::Vector3d(normalised.x(), normalised.y(), 1.0);
  if (ray.z() >= -1e-12) {
    return std::nullopt;  // Parallel to the floor or pointing up.
  }
  const double t = -pose_.position.z() / ray.z();
  const Eigen::Vector3d hit = pose_.position + t * ray;
  return Vec2{hit.x(), hit.y()};
}

Eigen::Matrix3d PinholeCamera::floor_to_image() const {
  // A floor point (x, y, 0) maps to K [r1 r2 t] (x, y, 1), t = -R C.
  const Eigen::Matrix3d& rotation = pose_.world_to_camera;
  Eigen::Matrix3d extrinsic;
  extrinsic.col(0) = rotation.col(0);
  extrinsic.col(1) = rotation.col(1);
  extrinsic.col(2) = -rotation * pose_.position;
  return intrinsics_.matrix() * extrinsic;
}

}  // namespace terraclean::vision
