// Lens calibration from synthetic chessboard views: the renderer puts the
// corners where the camera model does, calibration recovers a known
// camera's intrinsics and distortion, and `terraclean calibrate
// --chessboard` writes a lens-only file that the floor calibration completes
// for `terraclean detect`.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "terraclean/scenario/file_io.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/chessboard.hpp"
#include "terraclean/vision/chessboard_renderer.hpp"
#include "terraclean/vision/lens_calibration.hpp"
#include "vision_scenes.hpp"

namespace terraclean::vision {
namespace {

using testing::degrees;
using testing::largest;
using testing::median;

/// The board of these tests: 9 x 6 inner corners of 25 mm.
Chessboard board() { return {9, 6, 0.025}; }

/// The tilted Kegelring camera's lens (k1 -0.08, k2 0.02).
PinholeCamera distorted_camera() { return testing::tilted_camera(); }

/// `count` views of the board through `camera`.
std::vector<cv::Mat> board_images(const PinholeCamera& camera, int count, std::uint64_t seed,
                                  const CameraNoise& noise = {}) {
  std::vector<cv::Mat> images;
  std::uint64_t frame = 0;
  for (const BoardPose& pose : board_poses(camera, board(), count, seed)) {
    images.push_back(render_chessboard(camera, board(), pose, noise, frame++));
  }
  return images;
}

/// Relative error of each of fx, fy, cx, cy, the largest.
double largest_intrinsics_error(const Intrinsics& found, const Intrinsics& truth) {
  return std::max({std::abs(found.fx / truth.fx - 1.0), std::abs(found.fy / truth.fy - 1.0),
                   std::abs(found.cx / truth.cx - 1.0), std::abs(found.cy / truth.cy - 1.0)});
}

/// How far the fitted lens bends straight lines the true lens keeps
/// straight [px]: over a grid of the image, the largest distance between
/// the true undistorted pixel and the fitted one, after the homography that
/// best maps one onto the other (the floor calibration absorbs any such
/// homography, e.g. a principal point shift traded for a slight turn).
double largest_lens_residual(const Lens& found, const PinholeCamera& truth) {
  const Intrinsics& k = truth.intrinsics();
  const Intrinsics& f = found.intrinsics;
  std::vector<cv::Point2d> fitted;
  std::vector<cv::Point2d> exact;
  for (int v = 0; v < truth.image().height; v += 40) {
    for (int u = 0; u < truth.image().width; u += 40) {
      const Vec2 t = truth.distortion().remove({(u - k.cx) / k.fx, (v - k.cy) / k.fy});
      const Vec2 g = found.distortion.remove({(u - f.cx) / f.fx, (v - f.cy) / f.fy});
      exact.emplace_back(k.fx * t.x() + k.cx, k.fy * t.y() + k.cy);
      fitted.emplace_back(k.fx * g.x() + k.cx, k.fy * g.y() + k.cy);
    }
  }
  const cv::Mat h = cv::findHomography(fitted, exact, 0);
  std::vector<cv::Point2d> mapped;
  cv::perspectiveTransform(fitted, mapped, h);
  double worst = 0.0;
  for (std::size_t i = 0; i < mapped.size(); ++i) worst = std::max(worst, cv::norm(mapped[i] - exact[i]));
  return worst;
}

TEST(VisionLensCalibration, RenderedCornersAreWhereTheCameraModelPutsThem) {
  const PinholeCamera camera = distorted_camera();
  std::vector<double> errors;
  for (const BoardPose& pose : board_poses(camera, board(), 5, 7)) {
    const cv::Mat image = render_chessboard(camera, board(), pose);
    ASSERT_EQ(image.type(), CV_8UC3);
    ASSERT_EQ(image.cols, 1280);
    const auto found = find_chessboard(image, board());
    ASSERT_TRUE(found);
    const std::vector<Vec2> truth = *chessboard_corner_pixels(camera, board(), pose);
    // The finder may start from either end of the board.
    const bool reversed = ((*found)[0] - truth[0]).norm() > ((*found)[0] - truth.back()).norm();
    for (std::size_t i = 0; i < truth.size(); ++i) {
      errors.push_back(((*found)[reversed ? truth.size() - 1 - i : i] - truth[i]).norm());
    }
  }
  RecordProperty("median_corner_error_px", std::to_string(median(errors)));
  RecordProperty("largest_corner_error_px", std::to_string(largest(errors)));
  // OpenCV's sub-pixel refinement is itself off by about 0.05 px on edges
  // this sharp; a little blur, as any lens has, halves that.
  EXPECT_LT(median(errors), 0.08);
  EXPECT_LT(largest(errors), 0.2);
}

TEST(VisionLensCalibration, EdgePixelsAreCoveredExactly) {
  // Face on, undistorted, the first inner corner at (402.62, 217.18) px,
  // squares of 60 px. Pixel u spans [u - 1/2, u + 1/2]: below the corner,
  // pixel 403 is 12 % white (225, the square down-left) and 88 % black (30,
  // down-right); right of it, row 217 is 68 % white above the edge.
  const PinholeCamera camera = testing::straight_camera();
  BoardPose pose;
  pose.translation = {(402.62 - 639.5) / 1200.0 * 0.5, (217.18 - 359.5) / 1200.0 * 0.5, 0.5};
  const cv::Mat image = render_chessboard(camera, board(), pose);
  const auto grey = [&](int u, int v) { return static_cast<int>(image.at<cv::Vec3b>(v, u)[0]); };
  EXPECT_EQ(grey(402, 237), 225);
  EXPECT_EQ(grey(403, 237), static_cast<int>(std::lround(0.12 * 225 + 0.88 * 30)));
  EXPECT_EQ(grey(404, 237), 30);
  EXPECT_EQ(grey(420, 217), static_cast<int>(std::lround(0.32 * 30 + 0.68 * 225)));
  // Where the edges cross, the four squares share the pixel: black up-left
  // (0.12 x 0.68 of it) and down-right (0.88 x 0.32).
  const double black = 0.12 * 0.68 + 0.88 * 0.32;
  EXPECT_EQ(grey(403, 217), static_cast<int>(std::lround(black * 30 + (1.0 - black) * 225)));
}

TEST(VisionLensCalibration, RendersAreReproducibleAndNoiseIsSeeded) {
  const PinholeCamera camera = distorted_camera();
  const BoardPose pose = board_poses(camera, board(), 1, 3).front();
  EXPECT_EQ(cv::norm(render_chessboard(camera, board(), pose), render_chessboard(camera, board(), pose),
                     cv::NORM_INF),
            0.0);
  const cv::Mat a = render_chessboard(camera, board(), pose, CameraNoise::moderate(1), 0);
  const cv::Mat b = render_chessboard(camera, board(), pose, CameraNoise::moderate(1), 0);
  const cv::Mat c = render_chessboard(camera, board(), pose, CameraNoise::moderate(1), 1);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
}

TEST(VisionLensCalibration, BoardPosesAreSeededTiltedAndInView) {
  const PinholeCamera camera = distorted_camera();
  const std::vector<BoardPose> poses = board_poses(camera, board(), 20, 11);
  const std::vector<BoardPose> again = board_poses(camera, board(), 20, 11);
  ASSERT_EQ(poses.size(), 20U);
  for (std::size_t n = 0; n < poses.size(); ++n) {
    EXPECT_TRUE(poses[n].rotation.isApprox(again[n].rotation, 0.0));
    EXPECT_TRUE(poses[n].translation.isApprox(again[n].translation, 0.0));
    const double tilt = std::acos(std::clamp(poses[n].rotation(2, 2), -1.0, 1.0));
    EXPECT_GE(tilt, degrees(10.0) - 1e-9);
    EXPECT_LE(tilt, degrees(40.0) + 1e-9);
    const auto pixels = chessboard_corner_pixels(camera, board(), poses[n]);
    ASSERT_TRUE(pixels);
    for (const Vec2& pixel : *pixels) {
      EXPECT_GT(pixel.x(), 0.0);
      EXPECT_LT(pixel.x(), 1279.0);
      EXPECT_GT(pixel.y(), 0.0);
      EXPECT_LT(pixel.y(), 719.0);
    }
  }
  EXPECT_FALSE(poses[0].rotation.isApprox(board_poses(camera, board(), 1, 12)[0].rotation));
  EXPECT_THROW(board_poses(camera, Chessboard{2, 6, 0.025}, 1, 0), std::invalid_argument);
}

TEST(VisionLensCalibration, FifteenViewsRecoverTheIntrinsics) {
  const PinholeCamera camera = distorted_camera();
  const LensCalibration found = calibrate_lens(board_images(camera, 15, 1), board());
  EXPECT_EQ(found.views_used(), 15U);
  EXPECT_TRUE(found.boardless.empty());
  const double error = largest_intrinsics_error(found.lens.intrinsics, camera.intrinsics());
  const double residual = largest_lens_residual(found.lens, camera);
  RecordProperty("largest_intrinsics_error_percent", std::to_string(100.0 * error));
  RecordProperty("rms_px", std::to_string(found.rms));
  RecordProperty("largest_lens_residual_px", std::to_string(residual));
  EXPECT_LT(error, 0.01);
  EXPECT_LT(found.rms, 0.5);
  EXPECT_NEAR(found.lens.distortion.k1, -0.08, 0.01);
  EXPECT_NEAR(found.lens.distortion.k2, 0.02, 0.02);
  EXPECT_LT(residual, 0.2);
  for (const auto& view_error : found.view_errors) {
    ASSERT_TRUE(view_error);
    EXPECT_LT(*view_error, 0.5);
  }
}

TEST(VisionLensCalibration, FifteenNoisyViewsRecoverTheIntrinsics) {
  const PinholeCamera camera = distorted_camera();
  const LensCalibration found = calibrate_lens(board_images(camera, 15, 2, CameraNoise::moderate(4)), board());
  EXPECT_EQ(found.views_used(), 15U);
  const double error = largest_intrinsics_error(found.lens.intrinsics, camera.intrinsics());
  const double residual = largest_lens_residual(found.lens, camera);
  RecordProperty("largest_intrinsics_error_percent", std::to_string(100.0 * error));
  RecordProperty("rms_px", std::to_string(found.rms));
  RecordProperty("largest_lens_residual_px", std::to_string(residual));
  EXPECT_LT(error, 0.01);
  EXPECT_LT(found.rms, 0.5);
  EXPECT_LT(residual, 0.5);
}

TEST(VisionLensCalibration, ViewsWithoutABoardAreListed) {
  const PinholeCamera camera = distorted_camera();
  std::vector<cv::Mat> images = board_images(camera, 4, 5);
  const cv::Mat empty(720, 1280, CV_8UC3, cv::Scalar(110, 110, 110));
  images.insert(images.begin() + 1, empty);
  const LensCalibration found = calibrate_lens(images, board());
  EXPECT_EQ(found.boardless, std::vector<std::size_t>{1});
  EXPECT_EQ(found.views_used(), 4U);
  ASSERT_EQ(found.view_errors.size(), 5U);
  EXPECT_FALSE(found.view_errors[1]);
  EXPECT_TRUE(found.view_errors[0]);

  const std::vector<cv::Mat> too_few{images[0], empty, images[2], empty};
  try {
    calibrate_lens(too_few, board());
    FAIL() << "no error";
  } catch (const TooFewBoardViews& error) {
    EXPECT_EQ(error.found(), 2U);
    EXPECT_EQ(error.boardless(), (std::vector<std::size_t>{1, 3}));
    EXPECT_NE(std::string(error.what()).find("at least 3 views, found it in 2"), std::string::npos) << error.what();
  }
  const std::vector<cv::Mat> mixed{images[0], cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0))};
  EXPECT_THROW(calibrate_lens(mixed, board()), CalibrationError);
  // The same view three times fixes no lens.
  EXPECT_THROW(calibrate_lens(std::vector<cv::Mat>{images[0], images[0], images[0]}, board()), CalibrationError);
}

TEST(VisionLensCalibration, BoardSizesAreChecked) {
  for (const Chessboard& bad : {Chessboard{2, 6, 0.025}, Chessboard{9, 0, 0.025}, Chessboard{9, 101, 0.025},
                                Chessboard{9, 6, 0.0}, Chessboard{9, 6, -1.0}}) {
    EXPECT_THROW(bad.validate(), std::invalid_argument);
  }
  try {
    Chessboard{9, 1, 0.025}.validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "chessboard rows must be 3 to 100 inner corners, got 1");
  }
}

TEST(VisionLensCalibration, ALensFileIsACalibrationWithoutTheFloor) {
  const auto folder = std::filesystem::temp_directory_path() / ("tc-lens-file-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "lens.json").string();
  const PinholeCamera camera = distorted_camera();
  save_lens_file({camera.image(), {camera.intrinsics(), camera.distortion()}}, path);
  const auto document = nlohmann::json::parse(scenario::read_file(path));
  EXPECT_EQ(document["format"], "terraclean-camera");
  EXPECT_TRUE(document["image_to_floor"].is_null());
  const LensFile lens = load_lens_file(path);
  EXPECT_EQ(lens.image.width, 1280);
  EXPECT_EQ(lens.image.height, 720);
  EXPECT_DOUBLE_EQ(lens.lens.intrinsics.fx, camera.intrinsics().fx);
  EXPECT_DOUBLE_EQ(lens.lens.distortion.k2, 0.02);
  try {
    load_calibration(path);
    FAIL() << "a lens-only file read as a whole calibration";
  } catch (const CalibrationError& error) {
    EXPECT_NE(std::string(error.what()).find(path + ": /image_to_floor: must be a 3x3 homography; null is a lens-only"),
              std::string::npos)
        << error.what();
  }
  // A whole calibration serves as a lens too; one without a camera matrix does not.
  save_calibration(Calibration::of(camera), path);
  EXPECT_DOUBLE_EQ(load_lens_file(path).lens.intrinsics.cy, camera.intrinsics().cy);
  save_calibration(Calibration(camera.image(), Eigen::Matrix3d::Identity()), path);
  try {
    load_lens_file(path);
    FAIL() << "a lens without a camera matrix";
  } catch (const CalibrationError& error) {
    EXPECT_NE(std::string(error.what()).find("/camera_matrix: must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] for a lens, got null"),
              std::string::npos)
        << error.what();
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace terraclean::vision
