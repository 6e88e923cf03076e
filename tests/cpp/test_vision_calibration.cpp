// The camera calibration: pixels to floor and back through a lens model, the
// file format's round trip, and errors that name the field and the value
// and leave no file behind.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <numbers>
#include <string>

#include <unistd.h>

#include "terraclean/scenario/file_io.hpp"
#include "terraclean/vision/calibration.hpp"

namespace terraclean::vision {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

PinholeCamera tilted_camera() {
  OverheadView view;
  view.tilt = 20.0 * kDegree;
  view.distortion = {-0.08, 0.02, 0.0, 0.0, 0.0};
  return PinholeCamera::overhead(view);
}

std::string error_of(std::string_view text) {
  try {
    parse_calibration(text, "cam.json");
  } catch (const CalibrationError& error) {
    return error.what();
  }
  return "no error";
}

constexpr const char* kValid =
    R"({"format": "terraclean-camera", "version": 1, "image_size": [1280, 720],
        "image_to_floor": [[0.001, 0, -0.64], [0, -0.001, 0.36], [0, 0, 1]],
        "camera_matrix": null, "distortion": null})";

TEST(VisionCalibration, ExactCalibrationOfACameraMapsPixelsToTheFloor) {
  const PinholeCamera camera = tilted_camera();
  const Calibration calibration = Calibration::of(camera);
  ASSERT_TRUE(calibration.distortion());
  for (const Vec2& p : {Vec2{0.0, 0.0}, Vec2{0.45, 0.3}, Vec2{-0.55, -0.4}}) {
    const Vec2 pixel = *camera.project(p);
    const Vec2 floor = calibration.to_floor(pixel);
    EXPECT_NEAR((floor - p).norm(), 0.0, 1e-9);
    EXPECT_NEAR((calibration.to_image(p) - pixel).norm(), 0.0, 1e-7);
  }
  // About 1.2 m / 720 px at the centre.
  EXPECT_NEAR(calibration.metres_per_pixel({0.0, 0.0}), 1.2 / 720.0, 1.2 / 720.0 * 0.05);
}

TEST(VisionCalibration, RecoversTheCameraPositionAndSeesPointsAboveTheFloor) {
  for (const PinholeCamera& camera : {tilted_camera(), PinholeCamera::overhead(OverheadView{})}) {
    const Calibration calibration = Calibration::of(camera);
    const auto position = calibration.camera_position();
    ASSERT_TRUE(position);
    EXPECT_LT((*position - camera.pose().position).norm(), 1e-9);
    // A marker 10 cm up, seen where it is, not where its ray meets the floor.
    for (const Vec2& p : {Vec2{0.0, 0.0}, Vec2{0.45, 0.3}, Vec2{-0.5, -0.35}}) {
      const Vec2 pixel = *camera.project_point(Eigen::Vector3d(p.x(), p.y(), 0.1));
      EXPECT_LT((calibration.to_floor_at_height(pixel, 0.1) - p).norm(), 1e-9);
      // On the floor plane it would seem pushed away from below the camera.
      EXPECT_GE((calibration.to_floor(pixel) - p).norm(), 0.01 * p.norm());
    }
  }
  const Calibration homography_only = parse_calibration(kValid);
  EXPECT_FALSE(homography_only.camera_position());
  EXPECT_THROW(homography_only.to_floor_at_height({640.0, 360.0}, 0.1), CalibrationError);
}

TEST(VisionCalibration, FileRoundTripGivesTheSameNumbers) {
  const Calibration calibration = Calibration::of(tilted_camera());
  const Calibration back = calibration_from_json(calibration_to_json(calibration));
  EXPECT_EQ(back.image().width, 1280);
  EXPECT_EQ(back.image().height, 720);
  EXPECT_TRUE((back.image_to_floor().array() == calibration.image_to_floor().array()).all());
  ASSERT_TRUE(back.intrinsics());
  EXPECT_EQ(back.intrinsics()->fx, calibration.intrinsics()->fx);
  ASSERT_TRUE(back.distortion());
  EXPECT_EQ(back.distortion()->k2, calibration.distortion()->k2);
  const auto document = calibration_to_json(calibration);
  EXPECT_EQ(document["format"], "terraclean-camera");
  EXPECT_EQ(document["version"], 1);
}

TEST(VisionCalibration, ReadsTheDocumentedExample) {
  const Calibration calibration = parse_calibration(kValid);
  EXPECT_FALSE(calibration.intrinsics());
  const Vec2 floor = calibration.to_floor({640.0, 360.0});
  EXPECT_NEAR(floor.x(), 0.0, 1e-12);
  EXPECT_NEAR(floor.y(), 0.0, 1e-12);
}

TEST(VisionCalibration, ErrorsNameTheFieldAndTheValue) {
  EXPECT_EQ(error_of(R"({"format": "terraclean-camera", "version": 1, "image_size": [-3, 720],
      "image_to_floor": [[1,0,0],[0,1,0],[0,0,1]], "camera_matrix": null, "distortion": null})"),
            "cam.json: /image_size/0: must be a positive integer (pixels), got -3");
  EXPECT_NE(error_of(R"({"format": "terraclean-camera", "version": 1, "image_size": [1280, 720],
      "image_to_floor": [[1,0,0],[0,1,0],[0,0,1]], "camera_matrix": null, "distortion": null, "fov": 3})")
                .find("/fov: unknown key, got 3"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "terraclean-camera", "version": 2, "image_size": [1280, 720],
      "image_to_floor": [[1,0,0],[0,1,0],[0,0,1]], "camera_matrix": null, "distortion": null})")
                .find("/version: must be 1, got 2"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "terraclean-camera", "version": 1, "image_size": [1280, 720],
      "image_to_floor": [[1,0,0],[0,1,0],[0,0,0]], "camera_matrix": null, "distortion": null})")
                .find("/image_to_floor: must be an invertible homography"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "terraclean-camera", "version": 1, "image_size": [1280, 720],
      "image_to_floor": [[1,0,0],[0,1,0],[0,0,1]], "camera_matrix": null, "distortion": [0.1, 0, 0, 0]})")
                .find("/distortion: needs a camera_matrix"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "terraclean-camera", "version": 1, "image_size": [1280, 720]})")
                .find("/image_to_floor: is required"),
            std::string::npos);
  EXPECT_NE(error_of("{\"format\": ").find("cam.json"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("must be a JSON object"), std::string::npos);
}

TEST(VisionCalibration, FailedSaveLeavesNothingBehind) {
  const auto folder = std::filesystem::temp_directory_path() / ("tc-calib-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const Calibration calibration = parse_calibration(kValid);
  const auto path = folder / "cam.json";
  save_calibration(calibration, path.string());
  const std::string before = scenario::read_file(path.string());
  EXPECT_THROW(save_calibration(calibration, (folder / "missing" / "cam.json").string()), scenario::FileError);
  EXPECT_EQ(scenario::read_file(path.string()), before);
  EXPECT_EQ(load_calibration(path.string()).image_to_floor(), calibration.image_to_floor());
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), {}), 1);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace terraclean::vision
