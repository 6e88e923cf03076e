#include "terraclean/vision/lens_calibration.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>

namespace terraclean::vision {

namespace {

cv::Mat grey_of(const cv::Mat& image) {
  if (image.empty() || (image.type() != CV_8UC3 && image.type() != CV_8UC1)) {
    throw CalibrationError("a chessboard image must be an 8-bit colour or grey image");
  }
  if (image.channels() == 1) {
    return image;
  }
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

/// The shortest distance between neighbouring corners of a found board [px].
/// The board planes of some two views must be at least this far apart [rad].
constexpr double kMinOrientationSpread = 5.0 * std::numbers::pi / 180.0;

double corner_spacing(const std::vector<cv::Point2f>& corners, const Chessboard& board) {
  double spacing = std::numeric_limits<double>::infinity();
  for (int j = 0; j < board.rows; ++j) {
    for (int i = 0; i < board.columns; ++i) {
      const cv::Point2f& here = corners[static_cast<std::size_t>(j * board.columns + i)];
      if (i + 1 < board.columns) {
        spacing = std::min(spacing, cv::norm(corners[static_cast<std::size_t>(j * board.columns + i + 1)] - here));
      }
      if (j + 1 < board.rows) {
        spacing = std::min(spacing, cv::norm(corners[static_cast<std::size_t>((j + 1) * board.columns + i)] - here));
      }
    }
  }
  return spacing;
}

std::string text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace

TooFewBoardViews::TooFewBoardViews(std::size_t found, std::vector<std::size_t> boardless)
    : CalibrationError("lens calibration needs the board in at least " + std::to_string(kMinLensViews) +
                       " views, found it in " + std::to_string(found)),
      found_(found),
      boardless_(std::move(boardless)) {}

std::optional<std::vector<Vec2>> find_chessboard(const cv::Mat& image, const Chessboard& board) {
  board.validate();
  const cv::Mat grey = grey_of(image);
  const cv::Size pattern(board.columns, board.rows);
  std::vector<cv::Point2f> corners;
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
  if (!cv::findChessboardCorners(grey, pattern, corners, flags) ||
      corners.size() != static_cast<std::size_t>(board.corner_count())) {
    return std::nullopt;
  }
  // The refinement window reaches well into the four squares around a
  // corner but not to the next corner.
  const int half_window = std::clamp(static_cast<int>(0.4 * corner_spacing(corners, board)), 2, 11);
  cv::cornerSubPix(grey, corners, cv::Size(half_window, half_window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 50, 1e-4));
  std::vector<Vec2> pixels;
  pixels.reserve(corners.size());
  for (const cv::Point2f& corner : corners) {
    pixels.emplace_back(corner.x, corner.y);
  }
  return pixels;
}

std::optional<BoardView> chessboard_view(const cv::Mat& image, const Chessboard& board) {
  std::optional<std::vector<Vec2>> pixels = find_chessboard(image, board);
  if (!pixels) {
    return std::nullopt;
  }
  return BoardView{board.corners(), std::move(*pixels)};
}

LensCalibration calibrate_lens(const std::vector<std::optional<BoardView>>& views, ImageSize image,
                               const LensCalibrationOptions& options) {
  if (image.width <= 0 || image.height <= 0) {
    throw CalibrationError("lens calibration: image size must be positive, got " + std::to_string(image.width) +
                           "x" + std::to_string(image.height));
  }
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  std::vector<std::size_t> used;
  std::vector<std::size_t> boardless;
  for (std::size_t n = 0; n < views.size(); ++n) {
    if (!views[n]) {
      boardless.push_back(n);
      continue;
    }
    const BoardView& view = *views[n];
    if (view.board_points.size() != view.pixels.size() || view.pixels.size() < 4) {
      throw CalibrationError("lens calibration: view " + std::to_string(n) + " needs 4 or more points, each with " +
                             "its pixel; got " + std::to_string(view.board_points.size()) + " points and " +
                             std::to_string(view.pixels.size()) + " pixels");
    }
    std::vector<cv::Point3f> board;
    std::vector<cv::Point2f> pixels;
    for (std::size_t i = 0; i < view.pixels.size(); ++i) {
      const Eigen::Vector3d& p = view.board_points[i];
      board.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
      pixels.emplace_back(static_cast<float>(view.pixels[i].x()), static_cast<float>(view.pixels[i].y()));
    }
    object_points.push_back(std::move(board));
    image_points.push_back(std::move(pixels));
    used.push_back(n);
  }
  if (used.size() < kMinLensViews) {
    throw TooFewBoardViews(used.size(), std::move(boardless));
  }

  cv::Mat camera_matrix;
  cv::Mat coefficients;
  std::vector<cv::Mat> rotations;
  std::vector<cv::Mat> translations;
  cv::Mat spread_intrinsics;
  cv::Mat spread_extrinsics;
  cv::Mat per_view;
  const int flags = options.k3 ? 0 : cv::CALIB_FIX_K3;
  double rms = 0.0;
  try {
    rms = cv::calibrateCamera(object_points, image_points, cv::Size(image.width, image.height), camera_matrix,
                              coefficients, rotations, translations, spread_intrinsics, spread_extrinsics, per_view,
                              flags, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  } catch (const cv::Exception& error) {
    throw CalibrationError(std::string("lens calibration failed: ") + error.err +
                           " (are the views too alike, or all face on?)");
  }
  LensCalibration result;
  result.image = image;
  result.lens.intrinsics = {camera_matrix.at<double>(0, 0), camera_matrix.at<double>(1, 1),
                            camera_matrix.at<double>(0, 2), camera_matrix.at<double>(1, 2)};
  const auto coefficient = [&](int i) { return i < static_cast<int>(coefficients.total()) ? coefficients.at<double>(i) : 0.0; };
  result.lens.distortion = {coefficient(0), coefficient(1), coefficient(2), coefficient(3), coefficient(4)};
  result.spread = {spread_intrinsics.at<double>(0), spread_intrinsics.at<double>(1), spread_intrinsics.at<double>(2),
                   spread_intrinsics.at<double>(3)};
  result.rms = rms;
  const Intrinsics& k = result.lens.intrinsics;
  const Distortion& d = result.lens.distortion;
  for (const double value : {k.fx, k.fy, k.cx, k.cy, d.k1, d.k2, d.p1, d.p2, d.k3, rms}) {
    if (!std::isfinite(value)) {
      throw CalibrationError("lens calibration failed: the fit gave " + text(value) +
                             " (are the views too alike, or all face on?)");
    }
  }
  if (!(k.fx > 0.0 && k.fy > 0.0)) {
    throw CalibrationError("lens calibration failed: focal lengths " + text(k.fx) + ", " + text(k.fy) +
                           " px (are the views too alike, or all face on?)");
  }
  // Zhang's method needs the board at different orientations: with every
  // plane parallel (the same view again and again, or all face on), the
  // focal length trades freely against the distance and the fit is
  // meaningless however small its error.
  double spread = 0.0;
  std::vector<cv::Vec3d> normals;
  for (const cv::Mat& rotation : rotations) {
    cv::Matx33d r;
    cv::Rodrigues(rotation, r);
    normals.emplace_back(r(0, 2), r(1, 2), r(2, 2));
  }
  for (std::size_t a = 0; a < normals.size(); ++a) {
    for (std::size_t b = a + 1; b < normals.size(); ++b) {
      spread = std::max(spread, std::acos(std::clamp(normals[a].dot(normals[b]), -1.0, 1.0)));
    }
  }
  if (spread < kMinOrientationSpread) {
    throw CalibrationError("lens calibration: the board's orientation differs by only " +
                           text(spread * 180.0 / std::numbers::pi) +
                           " degrees between views; tilt it differently in each, 10 to 40 degrees from face on");
  }
  result.view_errors.assign(views.size(), std::nullopt);
  for (std::size_t i = 0; i < used.size(); ++i) {
    result.view_errors[used[i]] = per_view.at<double>(static_cast<int>(i));
  }
  result.boardless = std::move(boardless);
  return result;
}

LensCalibration calibrate_lens(const std::vector<cv::Mat>& images, const Chessboard& board,
                               const LensCalibrationOptions& options) {
  board.validate();
  if (images.empty()) {
    throw TooFewBoardViews(0, {});
  }
  const ImageSize size{images.front().cols, images.front().rows};
  std::vector<std::optional<BoardView>> views;
  views.reserve(images.size());
  for (std::size_t n = 0; n < images.size(); ++n) {
    if (images[n].empty() || images[n].cols != size.width || images[n].rows != size.height) {
      throw CalibrationError("lens calibration: image " + std::to_string(n) + " is " +
                             std::to_string(images[n].cols) + "x" + std::to_string(images[n].rows) +
                             ", the first is " + std::to_string(size.width) + "x" + std::to_string(size.height));
    }
    views.push_back(chessboard_view(images[n], board));
  }
  return calibrate_lens(views, size, options);
}

}  // namespace terraclean::vision
