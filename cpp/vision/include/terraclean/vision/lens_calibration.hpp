#pragma once
/// Lens (intrinsics) calibration from several views of a planar chessboard,
/// as for any real camera: OpenCV's corner finder with sub-pixel
/// refinement, then calibrateCamera (Zhang's method and Levenberg-Marquardt)
/// for the camera matrix and the distortion (k1, k2, p1, p2, and k3 if
/// asked for). The result is a lens-only calibration: the floor
/// calibration from the scene (scene_calibration.hpp) completes it.

#include <cstddef>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/chessboard.hpp"

namespace terraclean::vision {

/// One view of a calibration board: points on the board and where the image shows them.
struct BoardView {
  std::vector<Eigen::Vector3d> board_points;  ///< In the board frame [m].
  std::vector<Vec2> pixels;                   ///< The same points in the image [px].
};

/// The inner corners of `board` in `image` (8-bit, grey or BGR), refined to
/// a fraction of a pixel, in Chessboard::corners() order up to the board's
/// symmetry; nullopt unless every corner is found.
std::optional<std::vector<Vec2>> find_chessboard(const cv::Mat& image, const Chessboard& board);

/// The view `find_chessboard` finds in `image`, or nullopt.
std::optional<BoardView> chessboard_view(const cv::Mat& image, const Chessboard& board);

struct LensCalibrationOptions {
  /// Fit the sixth-order radial term k3 too. Off by default: for an
  /// ordinary lens, k3 trades off against k1 and k2 and extrapolates badly
  /// into the image corners the board did not reach.
  bool k3 = false;
};

/// A lens calibration and how well it fits its views.
struct LensCalibration {
  ImageSize image;
  Lens lens;
  /// Standard deviations of fx, fy, cx, cy as the fit estimates them [px].
  Intrinsics spread{0.0, 0.0, 0.0, 0.0};
  /// RMS reprojection error over every point of every view used [px].
  double rms = 0.0;
  /// Per input view, its RMS reprojection error [px]; nullopt where no board was found.
  std::vector<std::optional<double>> view_errors;
  /// Indices of the input views where no board was found.
  std::vector<std::size_t> boardless;

  std::size_t views_used() const { return view_errors.size() - boardless.size(); }
};

/// The fewest views with a board that a calibration takes.
inline constexpr std::size_t kMinLensViews = 3;

/// Fewer than kMinLensViews views show the board; `boardless()` lists the
/// inputs (by index) where none was found.
class TooFewBoardViews : public CalibrationError {
 public:
  TooFewBoardViews(std::size_t found, std::vector<std::size_t> boardless);
  std::size_t found() const { return found_; }
  const std::vector<std::size_t>& boardless() const { return boardless_; }

 private:
  std::size_t found_;
  std::vector<std::size_t> boardless_;
};

/// The lens that best explains `views` (nullopt: no board in that input)
/// of one camera at image size `image`. Throws TooFewBoardViews, or
/// CalibrationError if a view has fewer than 4 points or the fit fails
/// (the board at nearly one orientation in every view, say).
LensCalibration calibrate_lens(const std::vector<std::optional<BoardView>>& views, ImageSize image,
                               const LensCalibrationOptions& options = {});

/// The same from images of `board`, all of one size (CalibrationError
/// naming the index of one that differs or is empty).
LensCalibration calibrate_lens(const std::vector<cv::Mat>& images, const Chessboard& board,
                               const LensCalibrationOptions& options = {});

}  // namespace terraclean::vision
