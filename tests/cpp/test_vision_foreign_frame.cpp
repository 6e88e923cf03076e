// `terraclean detect frame.png --calib cam.json --json` on a picture that
// terraclean did not render: drawn here with plain OpenCV primitives and a
// printed ArUco marker pasted onto it, as a phone photo of a test sheet
// might look.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include <unistd.h>

#include "terraclean/vision/calibration.hpp"

namespace terraclean::vision {
namespace {

constexpr double kMetresPerPixel = 1.2 / 720.0;
constexpr int kShift = 4;  // sub-pixel bits for OpenCV's drawing functions

/// Straight-down sheet: u right = x, v down = -y, origin at the image centre.
Eigen::Matrix3d image_to_floor() {
  Eigen::Matrix3d h;
  h << kMetresPerPixel, 0.0, -639.5 * kMetresPerPixel, 0.0, -kMetresPerPixel, 359.5 * kMetresPerPixel, 0.0, 0.0, 1.0;
  return h;
}

cv::Point fixed(const Vec2& floor) {
  const double u = floor.x() / kMetresPerPixel + 639.5;
  const double v = -floor.y() / kMetresPerPixel + 359.5;
  return {static_cast<int>(std::lround(u * (1 << kShift))), static_cast<int>(std::lround(v * (1 << kShift)))};
}

int fixed_length(double metres) { return static_cast<int>(std::lround(metres / kMetresPerPixel * (1 << kShift))); }

struct Can {
  Vec2 center;
  double radius;
  cv::Scalar colour;
};

/// Draws the sheet: grey floor, a 5 cm black ring outside a 0.5 m circle,
/// the cans, and the robot: a grey square with a white card carrying the
/// printed marker, rotated to `heading`.
cv::Mat draw_sheet(const std::vector<Can>& cans, const Vec2& robot, double heading) {
  cv::Mat frame(720, 1280, CV_8UC3, cv::Scalar(196, 200, 204));
  cv::circle(frame, fixed({0.0, 0.0}), fixed_length(0.525), cv::Scalar(28, 28, 28), fixed_length(0.05) >> kShift,
             cv::LINE_AA, kShift);
  for (const Can& can : cans) {
    cv::circle(frame, fixed(can.center), fixed_length(can.radius), can.colour, cv::FILLED, cv::LINE_AA, kShift);
  }
  // The robot's body, 15 x 13 cm, and its marker on a white card.
  const Vec2 along = geometry::unit_vector(heading);
  const Vec2 across{-along.y(), along.x()};
  const auto quad = [&](double length, double width) {
    std::vector<cv::Point> corners;
    for (const auto& [a, b] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      corners.push_back(fixed(robot + 0.5 * length * a * along + 0.5 * width * b * across));
    }
    return corners;
  };
  cv::fillConvexPoly(frame, quad(0.15, 0.13), cv::Scalar(140, 140, 140), cv::LINE_AA, kShift);
  cv::fillConvexPoly(frame, quad(0.09, 0.09), cv::Scalar(250, 250, 250), cv::LINE_AA, kShift);
  cv::Mat printed;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), 0, 240, printed, 1);
  cv::cvtColor(printed, printed, cv::COLOR_GRAY2BGR);
  // Marker image corners 0..3 (top-left, top-right, bottom-right, bottom-left)
  // go to the floor so that corner 0 -> 1 runs along the heading.
  const double half = 0.03;
  std::vector<cv::Point2f> source{{0.f, 0.f}, {240.f, 0.f}, {240.f, 240.f}, {0.f, 240.f}};
  std::vector<cv::Point2f> target;
  const std::array<Vec2, 4> corners{Vec2(robot - half * along + half * across), Vec2(robot + half * along + half * across),
                                     Vec2(robot + half * along - half * across), Vec2(robot - half * along - half * across)};
  for (const Vec2& corner : corners) {
    target.emplace_back(static_cast<float>(corner.x() / kMetresPerPixel + 639.5 + 0.5),
                        static_cast<float>(-corner.y() / kMetresPerPixel + 359.5 + 0.5));
  }
  cv::Mat warped;
  cv::Mat mask(printed.size(), CV_8U, cv::Scalar(255));
  cv::Mat warped_mask;
  const cv::Mat transform = cv::getPerspectiveTransform(source, target);
  cv::warpPerspective(printed, warped, transform, frame.size(), cv::INTER_AREA);
  cv::warpPerspective(mask, warped_mask, transform, frame.size(), cv::INTER_AREA);
  warped.copyTo(frame, warped_mask > 128);
  return frame;
}

TEST(VisionForeignFrame, DetectCommandReadsAPlainOpenCvDrawing) {
  const std::vector<Can> cans{{{0.25, 0.1}, 0.035, cv::Scalar(40, 40, 210)},
                              {{-0.2, 0.3}, 0.035, cv::Scalar(30, 160, 240)},
                              {{0.1, -0.35}, 0.03, cv::Scalar(200, 90, 20)},
                              {{-0.35, -0.2}, 0.04, cv::Scalar(60, 170, 40)}};
  const Vec2 robot{-0.05, 0.02};
  const double heading = 0.6;
  const auto folder = std::filesystem::temp_directory_path() / ("tc-foreign-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string png = (folder / "frame.png").string();
  const std::string calib = (folder / "cam.json").string();
  ASSERT_TRUE(cv::imwrite(png, draw_sheet(cans, robot, heading)));
  save_calibration(Calibration({1280, 720}, image_to_floor()), calib);

  const std::string command = std::string(TERRACLEAN_CLI) + " detect " + png + " --calib " + calib + " --json";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0) << output;
  const auto seen = nlohmann::json::parse(output);

  EXPECT_EQ(seen["format"], "terraclean-detections");
  ASSERT_TRUE(seen["territory"].contains("circle")) << seen["territory"].dump();
  EXPECT_NEAR(seen["territory"]["circle"]["radius"].get<double>(), 0.5, 0.005);
  ASSERT_FALSE(seen["robot"].is_null());
  const auto pose = seen["robot"]["pose"];
  EXPECT_NEAR(pose[0].get<double>(), robot.x(), 0.003);
  EXPECT_NEAR(pose[1].get<double>(), robot.y(), 0.003);
  EXPECT_NEAR(std::remainder(pose[2].get<double>() - heading, 2.0 * std::numbers::pi), 0.0, 1.0 * std::numbers::pi / 180.0);
  ASSERT_EQ(seen["objects"].size(), cans.size()) << seen["objects"].dump();
  for (const Can& can : cans) {
    double nearest = 1e9;
    double radius = 0.0;
    for (const auto& object : seen["objects"]) {
      const Vec2 position{object["position"][0].get<double>(), object["position"][1].get<double>()};
      if ((position - can.center).norm() < nearest) {
        nearest = (position - can.center).norm();
        radius = object["radius"].get<double>();
      }
    }
    EXPECT_LT(nearest, 0.003) << "can at " << can.center.transpose();
    EXPECT_NEAR(radius, can.radius, 0.003);
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace terraclean::vision
