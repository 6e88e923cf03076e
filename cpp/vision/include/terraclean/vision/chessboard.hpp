#pragma once
/// A planar chessboard for lens calibration, and where it is in front of a
/// camera: the board's corners in its own plane, their pixels through a
/// camera's lens, and varied poses for synthetic calibration views.
///
/// Board frame: the plane z = 0, x along a row of inner corners (the
/// columns), y down a column (the rows); inner corner (i, j), i < columns,
/// j < rows, is at (i, j) x square, so (0, 0) is the first inner corner. The
/// printed board has one more square than inner corners each way: squares
/// span x in [-square, columns x square] and y in [-square, rows x square],
/// the corner square at (-square, -square) black.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "terraclean/vision/camera.hpp"

namespace terraclean::vision {

/// A chessboard of `columns` x `rows` inner corners and squares of side `square` [m].
struct Chessboard {
  int columns = 9;
  int rows = 6;
  double square = 0.025;  ///< [m]

  /// Throws std::invalid_argument naming the field and the value unless
  /// columns and rows are in [3, 100] (what OpenCV's corner finder takes)
  /// and square is finite and > 0.
  void validate() const;
  int corner_count() const { return columns * rows; }
  /// Inner corners in the board frame [m], row by row (x fastest), as
  /// OpenCV's findChessboardCorners orders them.
  std::vector<Eigen::Vector3d> corners() const;
  /// Side of the printed board along x and y, outer squares included [m].
  Vec2 extent() const { return {(columns + 1) * square, (rows + 1) * square}; }
};

/// Where a board is relative to a camera: p_camera = rotation p_board +
/// translation, in OpenCV's camera frame (x along u, y along v, z forward).
/// The camera's own pose in the world plays no part.
struct BoardPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation{0.0, 0.0, 0.5};  ///< The board's first inner corner in the camera frame [m].
};

/// The pixel [px] where the board point `point` (board frame, [m]) appears
/// through `camera`'s intrinsics and distortion; nullopt behind the camera.
std::optional<Vec2> board_point_pixel(const PinholeCamera& camera, const BoardPose& pose,
                                      const Eigen::Vector3d& point);

/// Pixels of every inner corner, in Chessboard::corners() order; nullopt if
/// one lies behind the camera.
std::optional<std::vector<Vec2>> chessboard_corner_pixels(const PinholeCamera& camera, const Chessboard& board,
                                                          const BoardPose& pose);

/// `count` poses of `board` in front of `camera`, the same for the same
/// seed: each tilted 10-40 degrees from facing the camera about an axis of
/// random direction, turned up to 15 degrees in its plane, near enough to
/// span 45-80 % of the image, and placed at random where the whole board and
/// half a square of white around it stay at least 4 px inside the image.
/// Throws std::invalid_argument if the board cannot fit (its aspect far
/// from the image's) or `count` < 0.
std::vector<BoardPose> board_poses(const PinholeCamera& camera, const Chessboard& board, int count,
                                   std::uint64_t seed);

}  // namespace terraclean::vision
