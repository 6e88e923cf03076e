#include "terraclean/vision/chessboard.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "terraclean/scenario/rng.hpp"

namespace terraclean::vision {

namespace {

constexpr int kMinCorners = 3;    ///< OpenCV's corner finder needs more than 2 each way.
constexpr int kMaxCorners = 100;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

/// True if the board and `margin` [m] of white around it lie at least
/// `inset` px inside the image: checked along its outline, which the lens
/// bends, 16 points a side.
bool fits(const PinholeCamera& camera, const Chessboard& board, const BoardPose& pose, double margin, double inset) {
  const Vec2 low{-board.square - margin, -board.square - margin};
  const Vec2 high{board.columns * board.square + margin, board.rows * board.square + margin};
  const std::array<Vec2, 4> corners{low, Vec2{high.x(), low.y()}, high, Vec2{low.x(), high.y()}};
  const ImageSize image = camera.image();
  constexpr int kSamples = 16;
  for (std::size_t side = 0; side < 4; ++side) {
    const Vec2& from = corners[side];
    const Vec2& to = corners[(side + 1) % 4];
    for (int k = 0; k < kSamples; ++k) {
      const Vec2 p = from + (to - from) * (static_cast<double>(k) / kSamples);
      const Eigen::Vector3d in_camera = pose.rotation * Eigen::Vector3d(p.x(), p.y(), 0.0) + pose.translation;
      if (in_camera.z() < 1e-3) {
        return false;
      }
      const std::optional<Vec2> pixel = board_point_pixel(camera, pose, Eigen::Vector3d(p.x(), p.y(), 0.0));
      if (!pixel || pixel->x() < inset || pixel->y() < inset || pixel->x() > image.width - 1 - inset ||
          pixel->y() > image.height - 1 - inset) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

void Chessboard::validate() const {
  const auto count = [](const char* field, int value) {
    if (value < kMinCorners || value > kMaxCorners) {
      throw std::invalid_argument(std::string("chessboard ") + field + " must be " + std::to_string(kMinCorners) +
                                  " to " + std::to_string(kMaxCorners) + " inner corners, got " +
                                  std::to_string(value));
    }
  };
  count("columns", columns);
  count("rows", rows);
  if (!(std::isfinite(square) && square > 0.0)) {
    throw std::invalid_argument("chessboard square must be a finite side > 0 m, got " + std::to_string(square));
  }
}

std::vector<Eigen::Vector3d> Chessboard::corners() const {
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(corner_count()));
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      points.emplace_back(i * square, j * square, 0.0);
    }
  }
  return points;
}

std::optional<Vec2> board_point_pixel(const PinholeCamera& camera, const BoardPose& pose,
                                      const Eigen::Vector3d& point) {
  const Eigen::Vector3d p = pose.rotation * point + pose.translation;
  if (p.z() <= 1e-9) {
    return std::nullopt;
  }
  const Vec2 distorted = camera.distortion().apply({p.x() / p.z(), p.y() / p.z()});
  const Intrinsics& k = camera.intrinsics();
  return Vec2{k.fx * distorted.x() + k.cx, k.fy * distorted.y() + k.cy};
}

std::optional<std::vector<Vec2>> chessboard_corner_pixels(const PinholeCamera& camera, const Chessboard& board,
                                                          const BoardPose& pose) {
  std::vector<Vec2> pixels;
  for (const Eigen::Vector3d& corner : board.corners()) {
    const std::optional<Vec2> pixel = board_point_pixel(camera, pose, corner);
    if (!pixel) {
      return std::nullopt;
    }
    pixels.push_back(*pixel);
  }
  return pixels;
}

std::vector<BoardPose> board_poses(const PinholeCamera& camera, const Chessboard& board, int count,
                                   std::uint64_t seed) {
  board.validate();
  if (count < 0) {
    throw std::invalid_argument("board_poses: count must be >= 0, got " + std::to_string(count));
  }
  constexpr int kAttempts = 2000;  ///< Per pose, before giving up.
  constexpr double kInset = 4.0;   ///< [px]
  const double margin = 0.5 * board.square;
  const Vec2 extent = board.extent() + Vec2(2.0 * margin, 2.0 * margin);
  const Eigen::Vector3d centre(0.5 * (board.columns - 1) * board.square, 0.5 * (board.rows - 1) * board.square, 0.0);
  const ImageSize image = camera.image();
  const Intrinsics& k = camera.intrinsics();
  scenario::Rng rng(seed);
  std::vector<BoardPose> poses;
  poses.reserve(static_cast<std::size_t>(count));
  for (int n = 0; n < count; ++n) {
    bool placed = false;
    for (int attempt = 0; attempt < kAttempts && !placed; ++attempt) {
      const double tilt = radians(rng.uniform(10.0, 40.0));
      const double axis_direction = rng.uniform(0.0, 2.0 * std::numbers::pi);
      const double turn = radians(rng.uniform(-15.0, 15.0));
      const double fill = rng.uniform(0.45, 0.80);
      const Vec2 centre_pixel{rng.uniform(0.0, image.width - 1.0), rng.uniform(0.0, image.height - 1.0)};
      // Near enough that the board's larger relative side spans `fill` of the
      // image when seen face on.
      const double distance =
          std::max(k.fx * extent.x() / (fill * image.width), k.fy * extent.y() / (fill * image.height));
      const Vec2 ray = camera.distortion().remove(
          {(centre_pixel.x() - k.cx) / k.fx, (centre_pixel.y() - k.cy) / k.fy});
      BoardPose pose;
      const Eigen::Vector3d axis(std::cos(axis_direction), std::sin(axis_direction), 0.0);
      pose.rotation = (Eigen::AngleAxisd(tilt, axis) * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ())).matrix();
      pose.translation = distance * Eigen::Vector3d(ray.x(), ray.y(), 1.0) - pose.rotation * centre;
      if (fits(camera, board, pose, margin, kInset)) {
        poses.push_back(pose);
        placed = true;
      }
    }
    if (!placed) {
      throw std::invalid_argument("board_poses: a " + std::to_string(board.columns) + "x" +
                                  std::to_string(board.rows) + " chessboard does not fit the " +
                                  std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
    }
  }
  return poses;
}

}  // namespace terraclean::vision
