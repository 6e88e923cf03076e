// Top-down scenario pictures: layout, colours at known places, the boundary
// band at its real width, small sizes, and PNG output.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "terraclean/render/top_down.hpp"

namespace terraclean::render {
namespace {

using geometry::ConvexRegion;
using scenario::Object;
using scenario::ObjectShape;
using scenario::Scenario;

constexpr double kLineWidth = 0.05;

Scenario kegelring() {
  Scenario s;
  s.name = "test-ring";
  s.territory = ConvexRegion::circle({0.0, 0.0}, 0.5);
  s.line_width = kLineWidth;
  s.robot.pose = {{0.0, 0.0}, 0.0};
  s.robot.maneuver_radius = 0.11;
  s.objects.push_back({.id = "can1", .position = {0.25, 0.1}, .radius = 0.035});
  s.objects.push_back({.id = "can2", .position = {-0.1, -0.3}, .radius = 0.04});
  s.objects.push_back({.id = "can3", .position = {0.05, 0.33}, .radius = 0.03});
  s.objects.push_back({.id = "box1",
                       .position = {-0.25, 0.15},
                       .radius = 0.05,
                       .shape = ObjectShape::box,
                       .size = {0.07, 0.07},
                       .angle = 0.4});
  return s;
}

cv::Vec3b pixel_at(const Canvas& canvas, const Vec2& p) {
  const cv::Point2d px = canvas.to_pixel(p);
  const int u = static_cast<int>(std::floor(px.x));
  const int v = static_cast<int>(std::floor(px.y));
  EXPECT_TRUE(u >= 0 && v >= 0 && u < canvas.image().cols && v < canvas.image().rows) << "(" << u << ", " << v << ")";
  return canvas.image().at<cv::Vec3b>(std::clamp(v, 0, canvas.image().rows - 1),
                                      std::clamp(u, 0, canvas.image().cols - 1));
}

int brightness(const cv::Vec3b& c) { return (c[0] + c[1] + c[2]) / 3; }

bool is_black(const cv::Vec3b& c) { return c[0] < 60 && c[1] < 60 && c[2] < 60; }
bool is_floor(const cv::Vec3b& c) { return c[0] > 215 && c[1] > 215 && c[2] > 215; }
bool is_background(const cv::Vec3b& c) {
  return std::abs(c[0] - 128) < 20 && std::abs(c[1] - 128) < 20 && std::abs(c[2] - 128) < 20;
}
bool is_red(const cv::Vec3b& c) { return c[2] > 150 && c[2] > c[1] + 80 && c[2] > c[0] + 80; }

std::string describe(const cv::Vec3b& c) {
  return "BGR(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) + ")";
}

Vec2 polar(double radius, double angle) { return radius * Vec2(std::cos(angle), std::sin(angle)); }

/// Bounding box of the pixels that differ between two pictures.
cv::Rect changed_box(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  std::vector<cv::Mat> channels;
  cv::split(difference, channels);
  return cv::boundingRect(channels[0] | channels[1] | channels[2]);
}

TEST(RenderTopDown, ImageSizeAndTypeFollowWidth) {
  for (const int width : {800, 96}) {
    TopDownOptions options;
    options.width_px = width;
    const cv::Mat image = render_scenario(kegelring(), options);
    EXPECT_EQ(image.cols, width);
    EXPECT_EQ(image.rows, width) << "a circle territory gives a square picture";
    EXPECT_EQ(image.type(), CV_8UC3);
  }
}

TEST(RenderTopDown, NonSquareTerritoryGivesAspectHeight) {
  Scenario s = kegelring();
  s.objects.clear();
  s.territory = ConvexRegion::polygon({{-1.0, -0.25}, {1.0, -0.25}, {1.0, 0.25}, {-1.0, 0.25}});
  TopDownOptions options;
  options.width_px = 600;
  const Canvas canvas = draw_scenario(s, options);
  const double margin = kLineWidth + 0.08 * 2.0;
  const double expected = std::round(600.0 * (0.5 + 2 * margin) / (2.0 + 2 * margin));
  EXPECT_EQ(canvas.image().rows, static_cast<int>(expected));
  EXPECT_NEAR(canvas.scale(), 600.0 / (2.0 + 2 * margin), 1e-9);
}

TEST(RenderTopDown, ToPixelCentresTerritoryAndMatchesScale) {
  const Canvas canvas = draw_scenario(kegelring());
  const double margin = kLineWidth + 0.08 * 1.0;
  EXPECT_NEAR(canvas.scale(), 800.0 / (1.0 + 2.0 * margin), 1e-9);
  const cv::Point2d centre = canvas.to_pixel({0.0, 0.0});
  EXPECT_NEAR(centre.x, 400.0, 1e-9);
  EXPECT_NEAR(centre.y, 400.0, 1e-9);
  const cv::Point2d right = canvas.to_pixel({0.1, 0.0});
  const cv::Point2d up = canvas.to_pixel({0.0, 0.1});
  EXPECT_NEAR(right.x - centre.x, 0.1 * canvas.scale(), 1e-9);
  EXPECT_NEAR(right.y, centre.y, 1e-9);
  EXPECT_NEAR(centre.y - up.y, 0.1 * canvas.scale(), 1e-9) << "world y up is image v down";
  const cv::Point2d top_left = canvas.to_pixel({-0.5 - margin, 0.5 + margin});
  EXPECT_NEAR(top_left.x, 0.0, 1e-9);
  EXPECT_NEAR(top_left.y, 0.0, 1e-9);
}

TEST(RenderTopDown, ObjectsAndRobotHaveTheirColours) {
  const Scenario s = kegelring();
  for (const int width : {800, 96}) {
    TopDownOptions options;
    options.width_px = width;
    const Canvas canvas = draw_scenario(s, options);
    const cv::Vec3b can = pixel_at(canvas, s.objects[0].position);
    EXPECT_TRUE(is_red(can)) << width << " px: " << describe(can);
    for (std::size_t i = 1; i < 3; ++i) {
      EXPECT_EQ(pixel_at(canvas, s.objects[i].position), can) << width << " px, " << s.objects[i].id;
    }
    const cv::Vec3b box = pixel_at(canvas, s.objects[3].position);
    EXPECT_GT(cv::norm(cv::Vec3d(box) - cv::Vec3d(can)), 100.0) << describe(box) << " vs " << describe(can);
    EXPECT_FALSE(is_floor(box)) << describe(box);
    EXPECT_FALSE(is_black(box)) << describe(box);
    // A box corner region that the circumscribed circle covers but the
    // rotated box does not stays floor-coloured (box drawn, not its disc).
    const Vec2 off_box = s.objects[3].position + polar(0.044, 0.4 + std::numbers::pi / 4.0 + std::numbers::pi / 4.0);
    if (width == 800) {
      EXPECT_TRUE(is_floor(pixel_at(canvas, off_box))) << describe(pixel_at(canvas, off_box));
    }

    // The heading arrow runs along the robot's axis: sample beside it.
    const cv::Vec3b body = pixel_at(canvas, s.robot.pose.position + Vec2(-0.02, 0.035));
    EXPECT_LT(brightness(body), 110) << describe(body);
    EXPECT_GT(body[0], body[2] + 20) << "blue-grey: " << describe(body);
    const cv::Vec3b other_side = pixel_at(canvas, s.robot.pose.position + Vec2(-0.03, -0.035));
    EXPECT_LE(cv::norm(cv::Vec3d(other_side) - cv::Vec3d(body), cv::NORM_INF), 4.0) << describe(other_side);
    // The arrow reaches beyond the front of the body.
    const cv::Vec3b tip = pixel_at(canvas, s.robot.pose.position + Vec2(0.5 * s.robot.footprint.length + 0.02, 0.0));
    EXPECT_FALSE(is_floor(tip)) << describe(tip);
  }
}

TEST(RenderTopDown, CircleBoundaryLineIsOutsideAtItsWidth) {
  const Scenario s = kegelring();
  for (const int width : {800, 96}) {
    TopDownOptions options;
    options.width_px = width;
    const Canvas canvas = draw_scenario(s, options);
    for (const double angle : {0.0, 0.8, 1.5 * std::numbers::pi, 2.0, 3.5}) {
      const cv::Vec3b band = pixel_at(canvas, polar(0.5 + 0.5 * kLineWidth, angle));
      EXPECT_TRUE(is_black(band)) << width << " px, angle " << angle << ": " << describe(band);
      const cv::Vec3b floor = pixel_at(canvas, polar(0.45, angle));
      EXPECT_TRUE(is_floor(floor)) << width << " px, angle " << angle << ": " << describe(floor);
      const cv::Vec3b beyond = pixel_at(canvas, polar(0.6, angle));
      EXPECT_TRUE(is_background(beyond)) << width << " px, angle " << angle << ": " << describe(beyond);
    }
  }
  // The dark run along +x from the centre is the line width, to a pixel.
  const Canvas canvas = draw_scenario(s);
  const cv::Mat& image = canvas.image();
  const int row = static_cast<int>(canvas.to_pixel({0.0, 0.0}).y);
  double darkness = 0.0;  // sum of coverage, 0 (floor) .. 1 (line)
  for (int col = static_cast<int>(canvas.to_pixel({0.47, 0.0}).x); col < image.cols; ++col) {
    const double b = brightness(image.at<cv::Vec3b>(row, col));
    if (col < canvas.to_pixel({0.5 + 0.5 * kLineWidth, 0.0}).x) {
      darkness += (237.0 - b) / (237.0 - 20.0);
    } else {
      darkness += std::max(0.0, (128.0 - b) / (128.0 - 20.0));
    }
  }
  EXPECT_NEAR(darkness, kLineWidth * canvas.scale(), 1.0);
  // The line starts at the territory's edge.
  EXPECT_TRUE(is_floor(pixel_at(canvas, {0.5 - 1.5 / canvas.scale(), 0.0})));
  EXPECT_TRUE(is_black(pixel_at(canvas, {0.5 + 1.5 / canvas.scale(), 0.0})));
  EXPECT_TRUE(is_black(pixel_at(canvas, {0.5 + kLineWidth - 1.5 / canvas.scale(), 0.0})));
  EXPECT_TRUE(is_background(pixel_at(canvas, {0.5 + kLineWidth + 1.5 / canvas.scale(), 0.0})));
}

TEST(RenderTopDown, SquareTerritoryLineHasRoundedCorners) {
  Scenario s = kegelring();
  s.territory = ConvexRegion::square({0.0, 0.0}, 1.0);
  const Canvas canvas = draw_scenario(s);
  const double w = kLineWidth;
  for (const Vec2& side : {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)}) {
    EXPECT_TRUE(is_black(pixel_at(canvas, (0.5 + 0.5 * w) * side))) << side.transpose();
    EXPECT_TRUE(is_floor(pixel_at(canvas, 0.45 * side))) << side.transpose();
    EXPECT_TRUE(is_background(pixel_at(canvas, (0.5 + w + 0.02) * side))) << side.transpose();
  }
  const Vec2 corner(0.5, 0.5);
  const Vec2 diagonal = Vec2(1, 1).normalized();
  EXPECT_TRUE(is_floor(pixel_at(canvas, corner - 0.02 * diagonal)));
  EXPECT_TRUE(is_black(pixel_at(canvas, corner + 0.5 * w * diagonal))) << "inside the corner's arc";
  // Beyond the arc but inside a mitred (square) corner: not part of the band.
  EXPECT_TRUE(is_background(pixel_at(canvas, corner + 0.9 * w * Vec2(1, 1))))
      << describe(pixel_at(canvas, corner + 0.9 * w * Vec2(1, 1)));
}

TEST(RenderTopDown, RotatedTriangleLineFollowsEveryEdge) {
  Scenario s = kegelring();
  s.objects.clear();
  s.robot.pose = {{0.0, 0.0}, 1.0};
  s.robot.maneuver_radius = 0.1;
  // Given clockwise; the region stores it counter-clockwise.
  std::vector<Vec2> vertices;
  for (int k = 0; k < 3; ++k) vertices.push_back(polar(0.6, 0.3 - k * 2.0 * std::numbers::pi / 3.0));
  s.territory = ConvexRegion::polygon(vertices);
  for (const int width : {800, 200}) {
    TopDownOptions options;
    options.width_px = width;
    options.title = false;
    const Canvas canvas = draw_scenario(s, options);
    for (int k = 0; k < 3; ++k) {
      const Vec2& a = vertices[k];
      const Vec2& b = vertices[(k + 1) % 3];
      const Vec2 edge = b - a;
      Vec2 outward(-edge.y(), edge.x());  // clockwise input: outward is to the left
      outward.normalize();
      for (const double t : {0.3, 0.5, 0.7}) {
        const Vec2 on_edge = a + t * edge;
        EXPECT_TRUE(is_black(pixel_at(canvas, on_edge + 0.5 * kLineWidth * outward)))
            << width << " px, edge " << k << " t " << t;
        EXPECT_TRUE(is_floor(pixel_at(canvas, on_edge - 0.04 * outward))) << width << " px, edge " << k;
        EXPECT_TRUE(is_background(pixel_at(canvas, on_edge + 0.09 * outward))) << width << " px, edge " << k;
      }
      // Around the vertex the band is an arc of radius line_width.
      const Vec2 bisector = (a.normalized());
      EXPECT_TRUE(is_black(pixel_at(canvas, a + 0.5 * kLineWidth * bisector))) << width << " px, vertex " << k;
      EXPECT_TRUE(is_background(pixel_at(canvas, a + 1.6 * kLineWidth * bisector))) << width << " px, vertex " << k;
    }
  }
}

TEST(RenderTopDown, OptionsControlWhatIsDrawn) {
  const Scenario s = kegelring();
  TopDownOptions all;
  const cv::Mat full = render_scenario(s, all);
  for (const auto& off : {&TopDownOptions::labels, &TopDownOptions::maneuver_disc, &TopDownOptions::scale_bar,
                          &TopDownOptions::title}) {
    TopDownOptions fewer = all;
    fewer.*off = false;
    EXPECT_GT(cv::norm(full, render_scenario(s, fewer), cv::NORM_L1), 0.0);
  }
  // The title sits in the upper-left margin.
  TopDownOptions no_title = all;
  no_title.title = false;
  const cv::Rect title = changed_box(full, render_scenario(s, no_title));
  EXPECT_LT(title.y + title.height, full.rows / 8) << title;
  EXPECT_LT(title.x, full.cols / 10) << title;
  // The scale bar sits in the lower-left margin.
  TopDownOptions no_bar = all;
  no_bar.scale_bar = false;
  const cv::Rect bar = changed_box(full, render_scenario(s, no_bar));
  EXPECT_GT(bar.y, full.rows * 7 / 8) << bar;
  EXPECT_LT(bar.x + bar.width, full.cols / 2) << bar;
}

TEST(RenderTopDown, LabelsStayOnTheFloor) {
  Scenario s = kegelring();
  s.objects.push_back({.id = "edge1", .position = {0.43, 0.15}, .radius = 0.03});
  s.objects.push_back({.id = "edge2", .position = {0.1, 0.44}, .radius = 0.03});
  TopDownOptions with;
  TopDownOptions without = with;
  without.labels = false;
  const Canvas canvas = draw_scenario(s, with);
  const cv::Mat& labelled = canvas.image();
  const cv::Mat plain = render_scenario(s, without);
  int changed = 0;
  for (int v = 0; v < labelled.rows; ++v) {
    for (int u = 0; u < labelled.cols; ++u) {
      if (labelled.at<cv::Vec3b>(v, u) == plain.at<cv::Vec3b>(v, u)) continue;
      ++changed;
      const Vec2 world(-0.5 - (kLineWidth + 0.08) + (u + 0.5) / canvas.scale(),
                       0.5 + (kLineWidth + 0.08) - (v + 0.5) / canvas.scale());
      ASSERT_LT(world.norm(), 0.5) << "label pixel (" << u << ", " << v << ") off the floor";
    }
  }
  EXPECT_GT(changed, 6 * 40) << "six labels drawn";
}

TEST(RenderTopDown, SmallPictureSkipsTextButKeepsShapes) {
  const Scenario s = kegelring();
  TopDownOptions small;
  small.width_px = 96;
  TopDownOptions no_text = small;
  no_text.labels = false;
  no_text.title = false;
  const cv::Mat image = render_scenario(s, small);
  EXPECT_EQ(cv::norm(image, render_scenario(s, no_text), cv::NORM_INF), 0.0) << "text under 6 px is skipped";
  TopDownOptions no_disc = small;
  no_disc.maneuver_disc = false;
  EXPECT_GT(cv::norm(image, render_scenario(s, no_disc), cv::NORM_L1), 0.0) << "thin lines stay >= 1 px";
}

std::filesystem::path fresh_temp_dir() {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("terraclean-render-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RenderTopDown, SavePngRoundTripsPixels) {
  const auto dir = fresh_temp_dir();
  const cv::Mat image = render_scenario(kegelring());
  const std::string path = (dir / "scene.png").string();
  save_png(image, path);
  const cv::Mat read = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(read.empty());
  EXPECT_EQ(read.type(), CV_8UC3);
  ASSERT_EQ(read.size(), image.size());
  EXPECT_EQ(cv::norm(read, image, cv::NORM_INF), 0.0);
  // Only the file itself is left in the folder.
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

TEST(RenderTopDown, SavePngIntoMissingFolderThrowsAndLeavesNothing) {
  const auto dir = fresh_temp_dir();
  const auto missing = dir / "no-such-folder";
  const std::string path = (missing / "scene.png").string();
  try {
    save_png(render_scenario(kegelring()), path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(missing));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  EXPECT_THROW(save_png(cv::Mat(), (dir / "empty.png").string()), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(RenderTopDown, InvalidWidthThrows) {
  for (const int width : {15, 0, -800, 16385}) {
    TopDownOptions options;
    options.width_px = width;
    try {
      (void)render_scenario(kegelring(), options);
      FAIL() << "width " << width << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(std::to_string(width)), std::string::npos) << error.what();
    }
  }
  TopDownOptions smallest;
  smallest.width_px = 16;
  EXPECT_EQ(render_scenario(kegelring(), smallest).cols, 16);
}

}  // namespace
}  // namespace terraclean::render
