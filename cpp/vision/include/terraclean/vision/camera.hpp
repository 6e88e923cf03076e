#pragma once
/// A pinhole camera above the floor: intrinsics, OpenCV's five-coefficient
/// radial/tangential distortion, and a pose, with the floor-plane homography
/// derived from them (docs/vision.md, "The camera").
///
/// Frames: the floor is the world plane z = 0 with x right and y up (z up,
/// right-handed). The camera frame is OpenCV's: x along the image's u axis,
/// y along v (down), z forward along the optical axis. Pixels are (u, v) with
/// (0, 0) the centre of the top-left pixel.

#include <Eigen/Core>
#include <optional>

#include "terraclean/geometry/types.hpp"

namespace terraclean::vision {

using geometry::Vec2;

/// Image size [px].
struct ImageSize {
  int width = 1280;
  int height = 720;
};

/// Focal lengths and principal point [px].
struct Intrinsics {
  double fx = 1000.0;
  double fy = 1000.0;
  double cx = 639.5;
  double cy = 359.5;

  /// The 3x3 camera matrix K.
  Eigen::Matrix3d matrix() const;
};

/// OpenCV's distortion model (k1, k2, p1, p2, k3); all zero is none.
struct Distortion {
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;

  bool none() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0; }
  /// Distorts normalised image coordinates (x/z, y/z).
  Vec2 apply(const Vec2& normalised) const;
  /// Undoes apply() by fixed-point iteration (as cv::undistortPoints does).
  Vec2 remove(const Vec2& distorted) const;
};

/// Where a camera is: its optical centre and orientation.
struct CameraPose {
  Eigen::Vector3d position{0.0, 0.0, 2.0};                       ///< Optical centre in the world [m].
  Eigen::Matrix3d world_to_camera = Eigen::Matrix3d::Identity();  ///< Rotation: p_cam = R (p_world - position).
};

/// Settings of PinholeCamera::overhead().
struct OverheadView {
  Vec2 center{0.0, 0.0};    ///< Floor point on the optical axis [m].
  double view_height = 1.2; ///< Floor seen across the image height, at the centre [m].
  double distance = 2.0;    ///< From the optical centre to `center` [m].
  double tilt = 0.0;        ///< Angle of the optical axis from vertical [rad].
  double tilt_azimuth = -1.5707963267948966;  ///< Floor direction from `center` towards the camera's foot [rad]; default -y, below the image.
  ImageSize image;
  Distortion distortion;
};

class PinholeCamera {
 public:
  PinholeCamera(ImageSize image, Intrinsics intrinsics, Distortion distortion, CameraPose pose);

  /// A camera at `view.distance` from `view.center`, tilted by `view.tilt`,
  /// whose image rows run along +x on the floor (u right = x right, v down
  /// = y down when the camera is straight above), with a focal length that
  /// shows `view.view_height` metres of floor across the image height.
  static PinholeCamera overhead(const OverheadView& view);

  ImageSize image() const { return image_; }
  const Intrinsics& intrinsics() const { return intrinsics_; }
  const Distortion& distortion() const { return distortion_; }
  const CameraPose& pose() const { return pose_; }

  /// The pixel [px] where the floor point `floor` [m] appears, distortion
  /// included; nullopt if it lies behind the camera.
  std::optional<Vec2> project(const Vec2& floor) const;
  /// The same for any world point `point` [m], e.g. one above the floor.
  std::optional<Vec2> project_point(const Eigen::Vector3d& point) const;
  /// The floor point [m] seen at pixel `pixel` [px]; nullopt if that ray
  /// does not meet the floor in front of the camera.
  std::optional<Vec2> floor_point(const Vec2& pixel) const;

  /// The homography from floor (x, y, 1) [m] to undistorted pixels (u, v, 1).
  Eigen::Matrix3d floor_to_image() const;

 private:
  ImageSize image_;
  Intrinsics intrinsics_;
  Distortion distortion_;
  CameraPose pose_;
};

}  // namespace terraclean::vision
