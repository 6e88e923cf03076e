#pragma once
/// The camera calibration file `terraclean-camera` version 1 (docs/formats.md,
/// "Camera calibration"): the homography from pixels to the floor, with
/// optional intrinsics and distortion applied first to undistort.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "terraclean/vision/camera.hpp"

namespace terraclean::vision {

/// A camera's lens: intrinsics and distortion.
struct Lens {
  Intrinsics intrinsics;
  Distortion distortion;
};

/// What the detector needs to turn pixels into floor coordinates.
class Calibration {
 public:
  /// `image_to_floor` maps undistorted pixels (u, v, 1) to floor (x, y, 1)
  /// [m]. Where `lens` is given, pixels are undistorted through its
  /// intrinsics and distortion first.
  Calibration(ImageSize image, const Eigen::Matrix3d& image_to_floor,
              std::optional<Intrinsics> intrinsics = std::nullopt, std::optional<Distortion> distortion = std::nullopt);

  /// The exact calibration of a known camera.
  static Calibration of(const PinholeCamera& camera);

  ImageSize image() const { return image_; }
  const Eigen::Matrix3d& image_to_floor() const { return image_to_floor_; }
  const Eigen::Matrix3d& floor_to_image() const { return floor_to_image_; }
  const std::optional<Intrinsics>& intrinsics() const { return intrinsics_; }
  const std::optional<Distortion>& distortion() const { return distortion_; }

  /// The undistorted pixel of a raw pixel [px] (itself when there is no lens model).
  Vec2 undistort(const Vec2& pixel) const;
  /// The raw pixel of an undistorted pixel [px].
  Vec2 distort(const Vec2& undistorted) const;

  /// The floor point [m] seen at raw pixel `pixel` [px].
  Vec2 to_floor(const Vec2& pixel) const;
  /// The raw pixel [px] where floor point `floor` [m] appears.
  Vec2 to_image(const Vec2& floor) const;
  /// The side of one pixel on the floor near floor point `floor` [m/px]
  /// (the square root of the local area scale).
  double metres_per_pixel(const Vec2& floor) const;

  /// Where the camera's optical centre is, in the world [m]: recovered from
  /// the homography and the camera matrix; nullopt without a camera matrix.
  std::optional<Eigen::Vector3d> camera_position() const;
  /// The floor position (x, y) [m] of the point `height` [m] above the floor
  /// that raw pixel `pixel` [px] sees: a marker on top of the robot, say.
  /// Needs the camera matrix (throws CalibrationError without it).
  Vec2 to_floor_at_height(const Vec2& pixel, double height) const;

 private:
  ImageSize image_;
  Eigen::Matrix3d image_to_floor_;
  Eigen::Matrix3d floor_to_image_;
  std::optional<Intrinsics> intrinsics_;
  std::optional<Distortion> distortion_;
};

/// A calibration file that cannot be read or breaks a rule; the message names
/// the source, the JSON path and the value: `cam.json: /image_size/0: must be
/// a positive integer, got -3`.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

nlohmann::ordered_json calibration_to_json(const Calibration& calibration);
/// Throws CalibrationError naming `source`, the field and the value.
Calibration calibration_from_json(const nlohmann::ordered_json& document, const std::string& source = "<json>");
Calibration parse_calibration(std::string_view text, const std::string& source = "<string>");
/// Throws scenario::FileError if unreadable, CalibrationError if invalid.
Calibration load_calibration(const std::string& path);
/// Writes atomically: the file is either the old one or the whole new one.
void save_calibration(const Calibration& calibration, const std::string& path);

/// A lens-only calibration: the lens of a camera at one image size, before
/// the floor is known. Its file is a `terraclean-camera` file whose
/// `image_to_floor` is null; the floor calibration (calibrate_from_markers,
/// calibrate_from_territory) reads it and writes the whole calibration.
struct LensFile {
  ImageSize image;
  Lens lens;
};

nlohmann::ordered_json lens_file_to_json(const LensFile& lens);
/// The lens of a calibration document, lens-only or whole: its image size,
/// camera matrix and distortion (none if null). Throws CalibrationError
/// naming `source`, the field and the value, or that it has no camera_matrix.
LensFile lens_file_from_json(const nlohmann::ordered_json& document, const std::string& source = "<json>");
/// Throws scenario::FileError if unreadable, CalibrationError if invalid.
LensFile load_lens_file(const std::string& path);
/// Writes atomically, as save_calibration does.
void save_lens_file(const LensFile& lens, const std::string& path);

}  // namespace terraclean::vision
