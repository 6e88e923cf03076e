#pragma once
/// Synthetic calibration views: what a PinholeCamera, lens distortion
/// included, sees of a chessboard held in front of it.
///
/// How: every pixel is traced back through the camera model (its rays
/// undistorted exactly at the pixel corners, bilinear across the pixel),
/// each ray meets the board plane, and the board's pattern is read there;
/// 4 x 4 samples a pixel anti-alias the edges. Only the camera's intrinsics
/// and distortion matter: the board's pose is relative to the camera.
///
/// Colours (grey levels, BGR alike, before the brightness falloff): black
/// squares 30, white squares and the white margin of half a square around
/// the board 225, beyond it a background of 110.

#include <cstdint>
#include <opencv2/core.hpp>

#include "terraclean/vision/camera.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/chessboard.hpp"

namespace terraclean::vision {

/// The view of `board` at `pose` through `camera`: CV_8UC3, BGR, the
/// camera's image size. `noise` degrades it as it does CameraRenderer's
/// frames (falloff and blur on the scene, then the sensor noise), seeded by
/// (noise.seed, `frame_index`); the same inputs give the same bytes.
/// Throws std::invalid_argument for an invalid board or noise.
cv::Mat render_chessboard(const PinholeCamera& camera, const Chessboard& board, const BoardPose& pose,
                          const CameraNoise& noise = {}, std::uint64_t frame_index = 0);

}  // namespace terraclean::vision
