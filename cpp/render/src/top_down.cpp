/// Top-down picture of a scenario (docs/formats.md, "Scenario"): the floor,
/// the boundary line at its real width outside the territory, the objects
/// with their ids, the robot with its heading and manoeuvre disc F_MR
/// (docs/model.md, Definition 2), a title and a scale bar.

#include "terraclean/render/top_down.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "palette.hpp"
#include "terraclean/scenario/file_io.hpp"

namespace terraclean::render {
namespace {

using namespace palette;

/// Lower-left corner [m] of an object's id label: just off the object's
/// upper-right side, or off another diagonal side when that keeps the label
/// on the floor (not over the line).
Vec2 label_anchor(const geometry::ConvexRegion& territory, const scenario::Object& object, double height_px,
                  double metre_px) {
  // The size Canvas::text gives the label: FONT_HERSHEY_SIMPLEX, cap height
  // height_px.
  const double reference = cv::getTextSize("0", cv::FONT_HERSHEY_SIMPLEX, 1.0, 1, nullptr).height;
  const int thickness = std::max(1, static_cast<int>(std::lround(height_px / 12.0)));
  int baseline = 0;
  const cv::Size size =
      cv::getTextSize(object.id, cv::FONT_HERSHEY_SIMPLEX, height_px / reference, thickness, &baseline);
  const double w = size.width / metre_px;
  const double up = size.height / metre_px;
  const double down = baseline / metre_px;
  const double offset = 0.72 * object.radius + 2.0 / metre_px;
  const Vec2& c = object.position;
  const Vec2 candidates[] = {{c.x() + offset, c.y() + offset + down},
                             {c.x() + offset, c.y() - offset - up},
                             {c.x() - offset - w, c.y() + offset + down},
                             {c.x() - offset - w, c.y() - offset - up}};
  for (const Vec2& anchor : candidates) {
    const Vec2 corners[] = {anchor + Vec2(0.0, -down), anchor + Vec2(w, -down), anchor + Vec2(0.0, up),
                            anchor + Vec2(w, up)};
    if (std::all_of(std::begin(corners), std::end(corners), [&](const Vec2& p) { return territory.contains(p); })) {
      return anchor;
    }
  }
  return candidates[0];
}

}  // namespace

Canvas draw_scenario(const scenario::Scenario& scenario, const TopDownOptions& options) {
  const geometry::Bounds bounds = scenario.territory.bounds();
  const double line_width =
      std::isfinite(scenario.line_width) && scenario.line_width > 0.0 ? scenario.line_width : 0.0;
  const double extent = std::max(bounds.max.x() - bounds.min.x(), bounds.max.y() - bounds.min.y());
  Canvas canvas(bounds, line_width + kMarginFraction * extent, options.width_px, kBackground);

  // Sizes follow the picture, so that a 96 px observation and an 800 px
  // figure look alike: thin lines are 2 px at 800 px and never under 1 px.
  const double unit = std::sqrt(static_cast<double>(canvas.image().cols) * canvas.image().rows);
  const int thin = thin_px(canvas.image().cols, canvas.image().rows);
  const double label_px = 0.018 * unit;
  const double metre_px = canvas.scale();

  canvas.fill_region(scenario.territory, kFloor);
  canvas.stroke_region_outside(scenario.territory, line_width, kLine);

  for (const scenario::Object& object : scenario.objects) {
    if (object.shape == scenario::ObjectShape::box && object.size.x() > 0.0 && object.size.y() > 0.0) {
      const geometry::OrientedRect box = object.box();
      canvas.fill_rect(box, kBox);
      canvas.stroke_rect(box, kBoxEdge, thin);
      // The circumscribed circle, dashed, where it is large enough to read
      // as dashed rather than as a round object.
      if (object.radius * metre_px >= kMinDashedRadiusPx) {
        canvas.stroke_disc(object.disc(), kBoxEdge, 1, /*dashed=*/true);
      }
    } else {
      canvas.fill_disc(object.disc(), kCan);
      canvas.stroke_disc(object.disc(), kCanEdge, thin);
    }
  }

  const scenario::Robot& robot = scenario.robot;
  if (options.maneuver_disc) {
    canvas.stroke_disc({robot.pose.position, robot.maneuver_radius}, kManeuver, thin, /*dashed=*/true);
  }
  const geometry::OrientedRect body = robot.body();
  canvas.fill_rect(body, kRobot);
  canvas.stroke_rect(body, kRobotEdge, thin);
  const Vec2 heading = geometry::unit_vector(robot.pose.heading);
  const double reach = 0.5 * robot.footprint.length + 0.35 * std::max(robot.footprint.length, robot.footprint.width);
  canvas.arrow(robot.pose.position, robot.pose.position + reach * heading, kHeading, thin + 1);

  if (options.labels) {
    for (const scenario::Object& object : scenario.objects) {
      canvas.text(label_anchor(scenario.territory, object, label_px, metre_px), object.id, kText, label_px);
    }
  }
  if (options.title) {
    const double title_px = 0.03 * unit;
    const int pad = static_cast<int>(std::lround(std::max(3.0, 0.02 * unit)));
    canvas.text_px({pad, pad + static_cast<int>(std::lround(title_px))}, scenario.name, kText, title_px);
  }
  if (options.scale_bar) canvas.scale_bar(kText);
  return canvas;
}

cv::Mat render_scenario(const scenario::Scenario& scenario, const TopDownOptions& options) {
  return draw_scenario(scenario, options).image();
}

void save_png(const cv::Mat& image, const std::string& path) {
  if (image.empty()) throw scenario::FileError(path + ": cannot save an empty image as PNG");
  std::vector<uchar> bytes;
  bool encoded = false;
  try {
    encoded = cv::imencode(".png", image, bytes);
  } catch (const cv::Exception& error) {
    throw scenario::FileError(path + ": PNG encoding failed: " + error.what());
  }
  if (!encoded) throw scenario::FileError(path + ": PNG encoding failed");
  scenario::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace terraclean::render
