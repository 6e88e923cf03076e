// Canvas: argument checks, exact-coverage fills, outlines, text and the
// scale bar, on blank pictures of a known scale.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "terraclean/render/canvas.hpp"

namespace terraclean::render {
namespace {

using geometry::Bounds;
using geometry::ConvexRegion;
using geometry::Disc;
using geometry::OrientedRect;

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);

/// A black canvas of the unit square, `width_px` pixels per metre.
Canvas unit_canvas(int width_px = 200) { return Canvas({{0.0, 0.0}, {1.0, 1.0}}, 0.0, width_px, kBlack); }

/// Painted area [px^2]: the sum of the first channel's coverage.
double painted_area(const Canvas& canvas) { return cv::sum(canvas.image())[0] / 255.0; }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no std::invalid_argument)";
}

TEST(RenderCanvas, RejectsBadArguments) {
  const Bounds unit{{0.0, 0.0}, {1.0, 1.0}};
  for (const int width : {15, 0, -3, 16385}) {
    EXPECT_NE(message_of([&] { Canvas(unit, 0.1, width, kBlack); }).find("width_px"), std::string::npos);
    EXPECT_NE(message_of([&] { Canvas(unit, 0.1, width, kBlack); }).find(std::to_string(width)), std::string::npos);
  }
  EXPECT_NO_THROW(Canvas(unit, 0.1, 16, kBlack));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(message_of([&] { Canvas({{nan, 0.0}, {1.0, 1.0}}, 0.1, 100, kBlack); }).find("finite"), std::string::npos);
  EXPECT_NE(message_of([&] { Canvas({{0.0, 0.0}, {inf, 1.0}}, 0.1, 100, kBlack); }).find("finite"), std::string::npos);
  EXPECT_NE(message_of([&] { Canvas({{0.0, 0.0}, {0.0, 1.0}}, 0.1, 100, kBlack); }).find("positive"),
            std::string::npos);
  EXPECT_NE(message_of([&] { Canvas({{0.0, 2.0}, {1.0, 1.0}}, 0.1, 100, kBlack); }).find("positive"),
            std::string::npos);
  EXPECT_NE(message_of([&] { Canvas(unit, -0.1, 100, kBlack); }).find("-0.1"), std::string::npos);
  EXPECT_NE(message_of([&] { Canvas(unit, nan, 100, kBlack); }).find("margin"), std::string::npos);
  EXPECT_NE(message_of([&] { Canvas({{0.0, 0.0}, {1.0, 1000.0}}, 0.0, 100, kBlack); }).find("height"),
            std::string::npos);
}

TEST(RenderCanvas, SizeBackgroundAndMapping) {
  const Canvas canvas({{-1.0, 2.0}, {3.0, 4.0}}, 0.5, 500, cv::Scalar(10, 20, 30));
  EXPECT_EQ(canvas.image().cols, 500);
  EXPECT_EQ(canvas.image().rows, 300);  // 5 m x 3 m
  EXPECT_EQ(canvas.image().type(), CV_8UC3);
  EXPECT_DOUBLE_EQ(canvas.scale(), 100.0);
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(150, 250), cv::Vec3b(10, 20, 30));
  const cv::Point2d top_left = canvas.to_pixel({-1.5, 4.5});
  EXPECT_NEAR(top_left.x, 0.0, 1e-9);
  EXPECT_NEAR(top_left.y, 0.0, 1e-9);
  const cv::Point2d p = canvas.to_pixel({1.0, 3.0});
  EXPECT_NEAR(p.x, 250.0, 1e-9);
  EXPECT_NEAR(p.y, 150.0, 1e-9);
  // A very flat world still gets at least one row.
  EXPECT_EQ(Canvas({{0.0, 0.0}, {1.0, 1e-6}}, 0.0, 100, kBlack).image().rows, 1);
}

TEST(RenderCanvas, FilledShapesCoverTheirTrueArea) {
  for (const auto& [centre, radius] : {std::pair{Vec2(0.5, 0.5), 0.1}, std::pair{Vec2(0.5013, 0.4987), 0.0065}}) {
    Canvas canvas = unit_canvas();
    canvas.fill_disc({centre, radius}, kWhite);
    const double expected = std::numbers::pi * std::pow(radius * canvas.scale(), 2);
    EXPECT_NEAR(painted_area(canvas), expected, 0.01 * expected + 0.3) << "radius " << radius;
  }
  Canvas square = unit_canvas();
  square.fill_region(ConvexRegion::square({0.5, 0.5}, 0.5), kWhite);
  EXPECT_NEAR(painted_area(square), 100.0 * 100.0, 60.0);
  EXPECT_EQ(square.image().at<cv::Vec3b>(100, 100), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(square.image().at<cv::Vec3b>(40, 40), cv::Vec3b(0, 0, 0));

  Canvas rect = unit_canvas();
  rect.fill_rect(OrientedRect({0.5, 0.5}, 0.4, 0.1, 0.7), kWhite);
  EXPECT_NEAR(painted_area(rect), 80.0 * 20.0, 20.0);

  // A shape mostly outside the picture is clipped, not distorted.
  Canvas clipped = unit_canvas();
  clipped.fill_region(ConvexRegion::square({0.0, 0.0}, 1.0), kWhite);
  EXPECT_NEAR(painted_area(clipped), 100.0 * 100.0, 60.0);
}

TEST(RenderCanvas, BandOutsideRegionHasItsArea) {
  Canvas ring = unit_canvas(400);
  const auto circle = ConvexRegion::circle({0.5, 0.5}, 0.3);
  ring.stroke_region_outside(circle, 0.05, kWhite);
  const double s = ring.scale();
  EXPECT_NEAR(painted_area(ring), std::numbers::pi * (std::pow(0.35 * s, 2) - std::pow(0.3 * s, 2)), 150.0);
  EXPECT_EQ(ring.image().at<cv::Vec3b>(200, 200), cv::Vec3b(0, 0, 0)) << "the inside is untouched";

  // Square: four sides plus four quarter discs (the Minkowski sum).
  Canvas band = unit_canvas(400);
  band.stroke_region_outside(ConvexRegion::square({0.5, 0.5}, 0.6), 0.05, kWhite);
  const double side = 0.6 * s, w = 0.05 * s;
  EXPECT_NEAR(painted_area(band), 4.0 * side * w + std::numbers::pi * w * w, 150.0);
  // Nothing for a zero width.
  Canvas none = unit_canvas();
  none.stroke_region_outside(circle, 0.0, kWhite);
  EXPECT_EQ(painted_area(none), 0.0);
}

TEST(RenderCanvas, DashedCircleIsBrokenSolidIsNot) {
  for (const bool dashed : {false, true}) {
    Canvas canvas = unit_canvas(400);
    const Disc disc{{0.5, 0.5}, 0.3};
    canvas.stroke_disc(disc, kWhite, 1, dashed);
    int lit = 0;
    const int samples = 1440;
    for (int k = 0; k < samples; ++k) {
      const double a = 2.0 * std::numbers::pi * k / samples;
      const cv::Point2d p = canvas.to_pixel(disc.center + disc.radius * Vec2(std::cos(a), std::sin(a)));
      if (canvas.image().at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x))[0] > 60) ++lit;
    }
    const double fraction = static_cast<double>(lit) / samples;
    if (dashed) {
      EXPECT_GT(fraction, 0.3);
      EXPECT_LT(fraction, 0.7);
    } else {
      EXPECT_GT(fraction, 0.97);
    }
    EXPECT_EQ(canvas.image().at<cv::Vec3b>(200, 200), cv::Vec3b(0, 0, 0));
  }
  // Thickness 0 is drawn 1 px wide.
  Canvas thin = unit_canvas();
  thin.stroke_disc({{0.5, 0.5}, 0.3}, kWhite, 0);
  EXPECT_GT(painted_area(thin), 2.0 * std::numbers::pi * 60.0 * 0.7);
}

TEST(RenderCanvas, LinesArrowsAndOutlines) {
  Canvas canvas = unit_canvas();
  canvas.line({0.1, 0.5}, {0.9, 0.5}, kWhite, 1);
  EXPECT_GT(canvas.image().at<cv::Vec3b>(100, 100)[0], 100);
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(50, 100)[0], 0);

  Canvas arrow = unit_canvas();
  arrow.arrow({0.2, 0.5}, {0.8, 0.5}, kWhite, 2);
  // The head is wider than the shaft near the tip.
  const auto column_width = [&arrow](int col) {
    int lit = 0;
    for (int row = 0; row < arrow.image().rows; ++row) lit += arrow.image().at<cv::Vec3b>(row, col)[0] > 100;
    return lit;
  };
  EXPECT_GT(column_width(151), column_width(80) + 4);
  EXPECT_EQ(column_width(170), 0) << "nothing beyond the tip";

  Canvas outline = unit_canvas();
  outline.stroke_rect(OrientedRect({0.5, 0.5}, 0.5, 0.5, 0.0), kWhite, 1);
  EXPECT_EQ(outline.image().at<cv::Vec3b>(100, 100)[0], 0) << "an outline, not a fill";
  EXPECT_GT(outline.image().at<cv::Vec3b>(100, 50)[0], 60);
}

TEST(RenderCanvas, TextHasItsHeightAndTinyTextIsSkipped) {
  Canvas big = unit_canvas();
  big.text_px({20, 100}, "10", kWhite, 20.0);
  std::vector<cv::Mat> channels;
  cv::split(big.image(), channels);
  const cv::Rect box = cv::boundingRect(channels[0] > 100);
  EXPECT_NEAR(box.height, 20, 3) << box;
  EXPECT_NEAR(box.y + box.height, 100, 2) << "baseline at the origin";
  EXPECT_GE(box.x, 20) << box;
  EXPECT_LE(box.x, 26) << box;

  Canvas tiny = unit_canvas();
  tiny.text({0.5, 0.5}, "can1", kWhite, 4.0);
  EXPECT_EQ(painted_area(tiny), 0.0);

  // Text near the right edge is moved inside.
  Canvas edge = unit_canvas();
  edge.text({0.99, 0.5}, "label", kWhite, 12.0);
  cv::split(edge.image(), channels);
  const cv::Rect moved = cv::boundingRect(channels[0] > 100);
  EXPECT_GT(moved.width, 20);
  EXPECT_LE(moved.x + moved.width, edge.image().cols);
}

/// Length [px] of the scale bar: the distance between its two end ticks,
/// found in the first row above the bar that holds only two short runs.
double scale_bar_length(const Canvas& canvas) {
  const cv::Mat& image = canvas.image();
  const auto runs_in = [&image](int row) {
    std::vector<std::pair<int, int>> runs;  // [first, last]
    for (int col = 0; col < image.cols; ++col) {
      if (image.at<cv::Vec3b>(row, col)[0] <= 127) continue;
      if (!runs.empty() && runs.back().second == col - 1) {
        runs.back().second = col;
      } else {
        runs.emplace_back(col, col);
      }
    }
    return runs;
  };
  int bar_row = 0;
  int longest = 0;
  for (int row = 0; row < image.rows; ++row) {
    for (const auto& [first, last] : runs_in(row)) {
      if (last - first + 1 > longest) {
        longest = last - first + 1;
        bar_row = row;
      }
    }
  }
  for (int row = bar_row - 1; row >= 0 && row > bar_row - 20; --row) {
    const auto runs = runs_in(row);
    if (runs.size() == 2 && runs[0].second - runs[0].first < 10 && runs[1].second - runs[1].first < 10) {
      return 0.5 * (runs[1].first + runs[1].second) - 0.5 * (runs[0].first + runs[0].second);
    }
  }
  return -1.0;
}

TEST(RenderCanvas, ScaleBarHasRoundLengthNearAFifth) {
  // World width [m] -> expected bar [m]: a fifth is 0.2, 0.6, 0.12, 2.0 and 0.007 m.
  for (const auto& [world, bar] : {std::pair{1.0, 0.2}, std::pair{3.0, 0.5}, std::pair{0.6, 0.1},
                                   std::pair{10.0, 2.0}, std::pair{0.035, 0.005}}) {
    Canvas canvas({{0.0, 0.0}, {world, world}}, 0.0, 800, kBlack);
    canvas.scale_bar(kWhite);
    const double expected = bar * canvas.scale();
    EXPECT_NEAR(scale_bar_length(canvas), expected, 1.5) << "world " << world;
    std::vector<cv::Mat> channels;
    cv::split(canvas.image(), channels);
    const cv::Rect box = cv::boundingRect(channels[0] > 60);
    EXPECT_GT(box.y, canvas.image().rows * 3 / 4) << "lower part, world " << world;
    EXPECT_LT(box.x, canvas.image().cols / 10) << "left edge, world " << world;
  }
}

TEST(Canvas, ToWorldInvertsToPixel) {
  const Canvas canvas({{-1.0, -0.5}, {1.0, 0.5}}, 0.1, 300, cv::Scalar(0, 0, 0));
  for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(-1.1, 0.6), Vec2(0.37, -0.21)}) {
    const Vec2 back = canvas.to_world(canvas.to_pixel(p));
    EXPECT_NEAR(back.x(), p.x(), 1e-12);
    EXPECT_NEAR(back.y(), p.y(), 1e-12);
  }
}

TEST(Canvas, ExtendKeepsWorldPositionsAndScale) {
  Canvas canvas({{0.0, 0.0}, {1.0, 1.0}}, 0.0, 100, cv::Scalar(0, 0, 0));
  canvas.fill_disc({{0.5, 0.5}, 0.1}, cv::Scalar(255, 255, 255));
  const cv::Point2d before = canvas.to_pixel({0.5, 0.5});
  canvas.extend_to_include({{-0.2, 0.0}, {1.0, 1.3}}, cv::Scalar(9, 9, 9));
  EXPECT_EQ(canvas.image().cols, 120);
  EXPECT_EQ(canvas.image().rows, 130);
  EXPECT_DOUBLE_EQ(canvas.scale(), 100.0);
  const cv::Point2d after = canvas.to_pixel({0.5, 0.5});
  EXPECT_NEAR(after.x - before.x, 20.0, 1e-9);
  EXPECT_NEAR(after.y - before.y, 30.0, 1e-9);
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(static_cast<int>(after.y), static_cast<int>(after.x)),
            cv::Vec3b(255, 255, 255));
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(0, 0), cv::Vec3b(9, 9, 9));
  canvas.extend_to_include({{0.2, 0.2}, {0.8, 0.8}}, cv::Scalar(9, 9, 9));  // already shown
  EXPECT_EQ(canvas.image().size(), cv::Size(120, 130));
}

TEST(Canvas, TranslucentFillBlends) {
  Canvas canvas({{0.0, 0.0}, {1.0, 1.0}}, 0.0, 100, cv::Scalar(0, 0, 200));
  const geometry::OrientedRect rect({0.5, 0.5}, 0.4, 0.4, 0.3);
  canvas.fill_rect_translucent(rect, cv::Scalar(200, 0, 0), 0.25);
  const cv::Vec3b centre = canvas.image().at<cv::Vec3b>(50, 50);
  EXPECT_NEAR(centre[0], 50, 1);
  EXPECT_NEAR(centre[2], 150, 1);
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(2, 2), cv::Vec3b(0, 0, 200));
  canvas.fill_rect_translucent(rect, cv::Scalar(200, 0, 0), 0.0);  // no-op
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(50, 50), centre);
}

TEST(Canvas, PolylineAndTextSize) {
  Canvas canvas({{0.0, 0.0}, {1.0, 1.0}}, 0.0, 100, cv::Scalar(0, 0, 0));
  canvas.polyline({{0.1, 0.5}, {0.5, 0.5}, {0.5, 0.1}}, cv::Scalar(255, 255, 255), 3);
  EXPECT_GT(canvas.image().at<cv::Vec3b>(50, 30)[0], 200);
  EXPECT_GT(canvas.image().at<cv::Vec3b>(70, 50)[0], 200);
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(30, 30)[0], 0);
  canvas.polyline({{0.9, 0.9}}, cv::Scalar(255, 255, 255), 3);  // one point: nothing
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(10, 90)[0], 0);

  int baseline = -1;
  const cv::Size size = canvas.text_size("12", 20.0, &baseline);
  EXPECT_NEAR(size.height, 20, 1);
  EXPECT_GT(size.width, 20);
  EXPECT_GE(baseline, 0);
  EXPECT_EQ(canvas.text_size("", 20.0).width, 0);
}

}  // namespace
}  // namespace terraclean::render
