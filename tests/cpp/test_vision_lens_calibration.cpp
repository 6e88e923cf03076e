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
#include <opencv2/videoio.hpp>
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

/// A command's exit status and what it printed (stdout and stderr).
struct CommandRun {
  int status = -1;
  std::string output;
};

CommandRun run(const std::string& arguments) {
  const std::string command = std::string(TERRACLEAN_CLI) + " " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  CommandRun result;
  if (pipe == nullptr) return result;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// A temporary folder, removed with everything in it at the end of the test.
class Folder {
 public:
  explicit Folder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~Folder() { std::filesystem::remove_all(path_); }
  Folder(const Folder&) = delete;
  Folder& operator=(const Folder&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// Writes the board views as board-00.png, ... and returns their names, space-separated.
std::string write_board_images(const Folder& folder, const std::vector<cv::Mat>& images) {
  std::string names;
  for (std::size_t n = 0; n < images.size(); ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "board-%02zu.png", n);
    EXPECT_TRUE(cv::imwrite(folder.file(name), images[n]));
    names += " " + folder.file(name);
  }
  return names;
}

TEST(VisionLensCalibration, CalibrateCommandWritesALensFile) {
  const Folder folder("tc-lens-cli");
  const PinholeCamera camera = distorted_camera();
  const std::string images = write_board_images(folder, board_images(camera, 15, 1, CameraNoise::moderate(2)));
  const std::string lens = folder.file("lens.json");
  const CommandRun done = run("calibrate --chessboard 9x6 --square 0.025" + images + " -o " + lens);
  ASSERT_EQ(done.status, 0) << done.output;
  EXPECT_NE(done.output.find("lens of a 1280x720 camera from 15 of 15 views of a 9x6 chessboard"), std::string::npos)
      << done.output;
  EXPECT_NE(done.output.find("RMS reprojection error"), std::string::npos);
  EXPECT_NE(done.output.find("board-14.png: "), std::string::npos);
  const LensFile file = load_lens_file(lens);
  EXPECT_LT(largest_intrinsics_error(file.lens.intrinsics, camera.intrinsics()), 0.01);
  EXPECT_EQ(file.image.width, 1280);
}

TEST(VisionLensCalibration, CalibrateCommandErrorsNameTheProblemAndLeaveNoFile) {
  const Folder folder("tc-lens-cli-errors");
  const PinholeCamera camera = distorted_camera();
  const std::vector<cv::Mat> views = board_images(camera, 4, 5);
  const std::string images = write_board_images(folder, views);
  const std::string blank_a = folder.file("blank-a.png");
  const std::string blank_b = folder.file("blank-b.png");
  ASSERT_TRUE(cv::imwrite(blank_a, cv::Mat(720, 1280, CV_8UC3, cv::Scalar(110, 110, 110))));
  ASSERT_TRUE(cv::imwrite(blank_b, cv::Mat(720, 1280, CV_8UC3, cv::Scalar(200, 200, 200))));
  const std::string never = folder.file("never.json");

  const CommandRun no_size = run("calibrate --chessboard 7 --square 0.025" + images + " -o " + never);
  EXPECT_EQ(no_size.status, 2) << no_size.output;
  EXPECT_NE(no_size.output.find("--chessboard must be COLSxROWS"), std::string::npos) << no_size.output;
  EXPECT_NE(no_size.output.find("got '7'"), std::string::npos) << no_size.output;
  const CommandRun zero = run("calibrate --chessboard 0x5 --square 0.025" + images + " -o " + never);
  EXPECT_EQ(zero.status, 2) << zero.output;
  EXPECT_NE(zero.output.find("--chessboard '0x5': chessboard columns must be 3 to 100 inner corners, got 0"),
            std::string::npos)
      << zero.output;
  const CommandRun square = run("calibrate --chessboard 9x6 --square -1" + images + " -o " + never);
  EXPECT_EQ(square.status, 2) << square.output;
  EXPECT_NE(square.output.find("--square must be the side of a square in metres, > 0, got -1"), std::string::npos)
      << square.output;

  // Two of four images show no board: too few views, naming those two.
  const std::string first = folder.file("board-00.png");
  const std::string second = folder.file("board-01.png");
  const CommandRun boardless =
      run("calibrate --chessboard 9x6 --square 0.025 " + first + " " + blank_a + " " + second + " " + blank_b + " -o " + never);
  EXPECT_EQ(boardless.status, 1) << boardless.output;
  EXPECT_NE(boardless.output.find("found it in 2; no 9x6 chessboard found in " + blank_a + ", " + blank_b),
            std::string::npos)
      << boardless.output;

  const std::string missing = folder.file("missing.png");
  const CommandRun unreadable = run("calibrate --chessboard 9x6 --square 0.025" + images + " " + missing + " -o " + never);
  EXPECT_EQ(unreadable.status, 2) << unreadable.output;
  EXPECT_NE(unreadable.output.find("cannot read image " + missing), std::string::npos) << unreadable.output;
  EXPECT_FALSE(std::filesystem::exists(never));

  // A failure leaves an existing file as it was.
  scenario::write_file_atomically(never, "old\n");
  EXPECT_EQ(run("calibrate --chessboard 9x6 --square 0.025 " + first + " " + blank_a + " -o " + never).status, 1);
  EXPECT_EQ(scenario::read_file(never), "old\n");

  // Only a whole calibration detects.
  const std::string lens = folder.file("lens.json");
  ASSERT_EQ(run("calibrate -q --chessboard 9x6 --square 0.025" + images + " -o " + lens).status, 0);
  const CommandRun detect = run("detect " + first + " --calib " + lens);
  EXPECT_EQ(detect.status, 2) << detect.output;
  EXPECT_NE(detect.output.find("null is a lens-only calibration"), std::string::npos) << detect.output;
  const CommandRun mixed = run("calibrate --chessboard 9x6 --square 0.025 --territory circle:0.5" + images + " -o " + never);
  EXPECT_EQ(mixed.status, 2) << mixed.output;
}

TEST(VisionLensCalibration, CalibrateCommandCollectsDistinctViewsFromAVideo) {
  const Folder folder("tc-lens-video");
  const PinholeCamera camera = distorted_camera();
  const std::string video = folder.file("boards.mp4");
  {
    // Each of 8 views held for 3 frames, with a frame without the board between.
    cv::VideoWriter writer(video, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 25.0, cv::Size(1280, 720));
    ASSERT_TRUE(writer.isOpened());
    const cv::Mat empty(720, 1280, CV_8UC3, cv::Scalar(110, 110, 110));
    for (const cv::Mat& view : board_images(camera, 8, 9, CameraNoise::moderate(1))) {
      for (int i = 0; i < 3; ++i) writer.write(view);
      writer.write(empty);
    }
  }
  const std::string lens = folder.file("lens.json");
  const CommandRun five = run("calibrate --chessboard 9x6 --square 0.025 --camera " + video + " --frames 5 -o " + lens);
  ASSERT_EQ(five.status, 0) << five.output;
  EXPECT_NE(five.output.find("from 5 of 5 views"), std::string::npos) << five.output;
  EXPECT_NE(five.output.find("view 5 of 5: frame 16"), std::string::npos) << five.output;
  // The stream ends first: the 8 distinct views it has.
  const CommandRun all = run("calibrate --chessboard 9x6 --square 0.025 --camera " + video + " --frames 20 -o " + lens);
  ASSERT_EQ(all.status, 0) << all.output;
  EXPECT_NE(all.output.find("from 8 of 8 views"), std::string::npos) << all.output;
  EXPECT_LT(largest_intrinsics_error(load_lens_file(lens).lens.intrinsics, camera.intrinsics()), 0.01);
  const CommandRun both = run("calibrate --chessboard 9x6 --square 0.025 --camera " + video + " " +
                              folder.file("x.png") + " -o " + lens);
  EXPECT_EQ(both.status, 2) << both.output;
  const CommandRun none = run("calibrate --chessboard 9x6 --square 0.025 --camera " + folder.file("none.mp4") +
                              " -o " + lens);
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("cannot open camera source"), std::string::npos) << none.output;
}

/// Largest floor error of `calibration` over a grid of the territory [m].
double largest_floor_error(const Calibration& calibration, const PinholeCamera& camera, double half_width) {
  double worst = 0.0;
  for (double x = -half_width; x <= half_width + 1e-9; x += half_width / 5.0) {
    for (double y = -half_width; y <= half_width + 1e-9; y += half_width / 5.0) {
      const Vec2 floor{x, y};
      worst = std::max(worst, (calibration.to_floor(*camera.project(floor)) - floor).norm());
    }
  }
  return worst;
}

TEST(VisionLensCalibration, LensThenFloorThenDetectOnATiltedDistortedCamera) {
  const Folder folder("tc-lens-chain");
  const scenario::Scenario ring = testing::kegelring();
  const PinholeCamera camera = distorted_camera();
  const std::string images = write_board_images(folder, board_images(camera, 15, 3, CameraNoise::moderate(6)));
  const std::string lens = folder.file("lens.json");
  ASSERT_EQ(run("calibrate -q --chessboard 9x6 --square 0.025" + images + " -o " + lens).status, 0);

  // The scene, with four floor markers outside the ring.
  const std::vector<FloorMarker> markers{{1, {-0.8, 0.42}, 0.08, 0.0}, {2, {0.8, 0.42}, 0.08, 0.3},
                                         {3, {0.8, -0.42}, 0.08, 0.0}, {4, {-0.8, -0.42}, 0.08, -0.2}};
  const CameraRenderer renderer(ring, camera, CameraNoise::moderate(3), markers);
  const std::string frame = folder.file("frame.png");
  ASSERT_TRUE(cv::imwrite(frame, renderer.render(initial_scene(ring), 0)));
  const std::string placed = " --marker 1:-0.8,0.42 --marker 2:0.8,0.42 --marker 3:0.8,-0.42 --marker 4:-0.8,-0.42";
  const std::string calib = folder.file("cam.json");
  const CommandRun floor = run("calibrate " + frame + placed + " --lens " + lens + " -o " + calib);
  ASSERT_EQ(floor.status, 0) << floor.output;
  const std::string bare = folder.file("no-lens.json");
  ASSERT_EQ(run("calibrate -q " + frame + placed + " -o " + bare).status, 0);

  const double with_lens = largest_floor_error(load_calibration(calib), camera, 0.55);
  const double without = largest_floor_error(load_calibration(bare), camera, 0.55);
  RecordProperty("largest_floor_error_mm", std::to_string(1000.0 * with_lens));
  RecordProperty("largest_floor_error_without_lens_mm", std::to_string(1000.0 * without));
  EXPECT_LT(with_lens, 0.002);
  EXPECT_LT(with_lens, 0.5 * without);

  const CommandRun detect = run("detect " + frame + " --calib " + calib + " --json --scenario " +
                         std::string(TERRACLEAN_EXAMPLES_DIR) + "/kegelring.json");
  ASSERT_EQ(detect.status, 0) << detect.output;
  const auto seen = nlohmann::json::parse(detect.output);
  ASSERT_EQ(seen["objects"].size(), ring.objects.size()) << seen["objects"].dump();
  std::vector<double> centres;
  for (const scenario::Object& object : ring.objects) {
    double nearest = 1e9;
    for (const auto& found : seen["objects"]) {
      nearest = std::min(nearest, (Vec2(found["position"][0].get<double>(), found["position"][1].get<double>()) -
                                   object.position).norm());
    }
    centres.push_back(nearest);
  }
  RecordProperty("median_object_error_mm", std::to_string(1000.0 * median(centres)));
  RecordProperty("largest_object_error_mm", std::to_string(1000.0 * largest(centres)));
  EXPECT_LT(median(centres), 0.003);
  EXPECT_LT(largest(centres), 0.010);
  ASSERT_FALSE(seen["robot"].is_null());
  const Vec2 robot(seen["robot"]["pose"][0].get<double>(), seen["robot"]["pose"][1].get<double>());
  RecordProperty("robot_error_mm", std::to_string(1000.0 * (robot - ring.robot.pose.position).norm()));
  EXPECT_LT((robot - ring.robot.pose.position).norm(), 0.003);
  ASSERT_TRUE(seen["territory"].contains("circle")) << seen["territory"].dump();
  EXPECT_NEAR(seen["territory"]["circle"]["radius"].get<double>(), ring.territory.radius(), 0.005);
}

}  // namespace
}  // namespace terraclean::vision
