#include "terraclean/render/observation_image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "palette.hpp"

namespace terraclean::render {

namespace {

using geometry::Vec2;

constexpr int kMaxSide = 4096;

using Rgb = std::array<std::uint8_t, 3>;

/// A palette colour (BGR) in RGB order.
Rgb rgb(const cv::Scalar& bgr) {
  return {static_cast<std::uint8_t>(bgr[2]), static_cast<std::uint8_t>(bgr[1]), static_cast<std::uint8_t>(bgr[0])};
}

/// The fraction of a pixel inside a shape whose signed distance [px] at the
/// pixel's centre is `sd` (negative inside): exact for a straight edge
/// along the pixel grid, and within a few per cent of the pixel's area
/// for edges at other angles and for curves wider than a pixel.
double coverage(double sd) { return std::clamp(0.5 - sd, 0.0, 1.0); }

/// Blends `colour` into an RGB pixel at `cover` in [0, 1], in 1/255 steps,
/// as Canvas blends its coverage masks.
inline void blend(std::uint8_t* pixel, const Rgb& colour, double cover) {
  const int opacity = static_cast<int>(cover * 255.0 + 0.5);  // cover >= 0: rounds as lround
  if (opacity == 0) {
    return;
  }
  if (opacity == 255) {
    pixel[0] = colour[0];
    pixel[1] = colour[1];
    pixel[2] = colour[2];
    return;
  }
  for (int k = 0; k < 3; ++k) {
    pixel[k] = static_cast<std::uint8_t>((pixel[k] * (255 - opacity) + colour[k] * opacity + 127) / 255);
  }
}

/// Paints a pixel of a filled shape with an outline `half_thin` [px] either
/// side of its edge, where the shape's signed distance is `sd` [px]: well
/// inside it takes the fill colour, beyond the outline nothing.
inline void paint_outlined(std::uint8_t* pixel, double sd, const Rgb& fill, const Rgb& edge, double half_thin) {
  const double reach = half_thin + 0.5;
  if (sd >= reach) {
    return;
  }
  if (sd <= -reach) {
    pixel[0] = fill[0];
    pixel[1] = fill[1];
    pixel[2] = fill[2];
    return;
  }
  blend(pixel, fill, coverage(sd));
  blend(pixel, edge, coverage(std::abs(sd) - half_thin));
}

/// The pixels [x0, x1) x [y0, y1) of an image that a shape within `reach`
/// [px] of `centre` [px] can touch, cut to `clip`.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

PixelBox around(const Vec2& low, const Vec2& high, double reach, const PixelBox& clip) {
  const auto lo = [](double v, int limit) {
    return std::max(limit, static_cast<int>(std::floor(std::clamp(v, -1e6, 1e6))));
  };
  const auto hi = [](double v, int limit) {
    return std::min(limit, static_cast<int>(std::ceil(std::clamp(v, -1e6, 1e6))));
  };
  return {lo(low.x() - reach, clip.x0), lo(low.y() - reach, clip.y0), hi(high.x() + reach, clip.x1),
          hi(high.y() + reach, clip.y1)};
}

PixelBox around(const Vec2& centre, double reach, const PixelBox& clip) { return around(centre, centre, reach, clip); }

/// The pixels a rectangle centred on `centre` with half sides `half` along
/// `axis` and across it can touch, with `reach` [px] to spare.
PixelBox around_rect(const Vec2& centre, const Vec2& axis, const Vec2& half, double reach, const PixelBox& clip) {
  const Vec2 extent(std::abs(axis.x()) * half.x() + std::abs(axis.y()) * half.y(),
                    std::abs(axis.y()) * half.x() + std::abs(axis.x()) * half.y());
  return around(centre - extent, centre + extent, reach, clip);
}

/// Calls paint(pixel, centre) for each pixel of `box`, with its centre [px].
template <class Paint>
void for_each_pixel(std::span<std::uint8_t> rgb, int width, const PixelBox& box, const Paint& paint) {
  for (int y = box.y0; y < box.y1; ++y) {
    std::uint8_t* row = rgb.data() + static_cast<std::size_t>(y) * width * 3;
    for (int x = box.x0; x < box.x1; ++x) {
      paint(row + 3 * x, Vec2(x + 0.5, y + 0.5));
    }
  }
}

/// Signed distance [px] from `q` to a rectangle centred on `centre` with
/// half sides `half` along `axis` and across it (all in pixels).
inline double rect_distance(const Vec2& q, const Vec2& centre, const Vec2& axis, const Vec2& half) {
  const Vec2 d = q - centre;
  const double along = std::abs(d.dot(axis)) - half.x();
  const double across = std::abs(axis.x() * d.y() - axis.y() * d.x()) - half.y();
  if (along <= 0.0 && across <= 0.0) {
    return std::max(along, across);  // inside
  }
  const double out_along = std::max(along, 0.0);
  const double out_across = std::max(across, 0.0);
  return std::sqrt(out_along * out_along + out_across * out_across);
}

/// Distance [px] from `q` to the segment from `a` to `b`.
double segment_distance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (q - (a + t * ab)).norm();
}

/// A triangle's edges as lines: the signed distance [px] to it is taken as
/// the largest signed distance to its edges' lines, exact inside and along
/// the edges, which is what coverage needs.
class Triangle {
 public:
  explicit Triangle(const std::array<Vec2, 3>& corners) {
    const Vec2 u = corners[1] - corners[0];
    const Vec2 v = corners[2] - corners[0];
    const double sign = u.x() * v.y() - u.y() * v.x() > 0.0 ? 1.0 : -1.0;
    for (int i = 0; i < 3; ++i) {
      const Vec2 e = corners[(i + 1) % 3] - corners[i];
      // Outward normal of a counter-clockwise edge: (e.y, -e.x).
      normals_[i] = sign * Vec2(e.y(), -e.x()) / std::max(e.norm(), 1e-12);
      offsets_[i] = normals_[i].dot(corners[i]);
    }
  }

  double distance(const Vec2& q) const {
    return std::max({normals_[0].dot(q) - offsets_[0], normals_[1].dot(q) - offsets_[1],
                     normals_[2].dot(q) - offsets_[2]});
  }

 private:
  std::array<Vec2, 3> normals_;
  std::array<double, 3> offsets_{};
};

/// The angle of (x, y) in [0, 2 pi), counter-clockwise from +x, to within
/// 1e-5 rad (Abramowitz and Stegun 4.4.49): a tenth of std::atan2's cost,
/// and far finer than a pixel at any radius drawn here.
double turn_angle(double x, double y) {
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double big = std::max(ax, ay);
  if (big == 0.0) {
    return 0.0;
  }
  const double t = std::min(ax, ay) / big;
  const double t2 = t * t;
  double a = t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
  if (ay > ax) {
    a = 0.5 * std::numbers::pi - a;
  }
  if (x < 0.0) {
    a = std::numbers::pi - a;
  }
  return y < 0.0 ? 2.0 * std::numbers::pi - a : a;
}

/// Paints a filled disc of `radius` [px] around `centre` [px] with its
/// outline, row by row: only the pixels the outline can reach, and those
/// well inside it filled without a distance.
void outlined_disc(std::span<std::uint8_t> image, int width, const PixelBox& clip, const Vec2& centre, double radius,
                   const Rgb& fill, const Rgb& edge, double half_thin) {
  const double reach = half_thin + 0.5;
  const double outer = radius + reach;
  const double inner = std::max(0.0, radius - reach);
  const PixelBox box = around(centre, outer, clip);
  for (int y = box.y0; y < box.y1; ++y) {
    const double dy = y + 0.5 - centre.y();
    const double outer_dx = std::sqrt(std::max(0.0, outer * outer - dy * dy));
    const double inner_dx = dy * dy < inner * inner ? std::sqrt(inner * inner - dy * dy) : -1.0;
    const int x0 = std::max(box.x0, static_cast<int>(std::floor(centre.x() - outer_dx)));
    const int x1 = std::min(box.x1, static_cast<int>(std::ceil(centre.x() + outer_dx)));
    std::uint8_t* row = image.data() + static_cast<std::size_t>(y) * width * 3;
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* pixel = row + 3 * x;
      const double dx = x + 0.5 - centre.x();
      if (std::abs(dx) < inner_dx) {
        pixel[0] = fill[0];
        pixel[1] = fill[1];
        pixel[2] = fill[2];
        continue;
      }
      paint_outlined(pixel, std::sqrt(dx * dx + dy * dy) - radius, fill, edge, half_thin);
    }
  }
}

/// Paints a circle of `radius` [px] around `centre` [px], `thickness` [px]
/// wide, solid or in `dashes` dashes (palette::dash_count).
void ring(std::span<std::uint8_t> image, int width, const PixelBox& clip, const Vec2& centre, double radius,
          double thickness, int dashes, const Rgb& colour) {
  const double half = 0.5 * thickness;
  const double period = dashes >= 3 ? 2.0 * std::numbers::pi / dashes : 0.0;
  const double inner = std::max(0.0, radius - half - 0.5);
  const double outer = radius + half + 0.5;
  for_each_pixel(image, width, around(centre, outer, clip), [&](std::uint8_t* pixel, const Vec2& q) {
    const Vec2 d = q - centre;
    const double squared = d.squaredNorm();
    if (squared >= outer * outer || squared <= inner * inner) {
      return;  // off the ring
    }
    const double cover = coverage(std::abs(std::sqrt(squared) - radius) - half);
    if (cover <= 0.0) {
      return;
    }
    if (period > 0.0) {
      // World angles run counter-clockwise; pixel rows run downwards.
      const double dashes_turned = turn_angle(d.x(), -d.y()) / period;
      if (dashes_turned - std::floor(dashes_turned) >= 0.5) {
        return;
      }
    }
    blend(pixel, colour, cover);
  });
}

}  // namespace

ObservationImage::ObservationImage(const scenario::Scenario& scenario, int width, int height)
    : width_(width), height_(height) {
  for (const auto& [name, size] : {std::pair{"width", width}, {"height", height}}) {
    if (size < 16 || size > kMaxSide) {
      throw std::invalid_argument(std::string("ObservationImage: ") + name + " must be in [16, " +
                                  std::to_string(kMaxSide) + "] px, got " + std::to_string(size));
    }
  }
  // The layout render_scenario() gives a picture `width` wide, fitted into
  // the image as Env fits it: scaled down where it is too tall, centred.
  const geometry::Bounds bounds = scenario.territory.bounds();
  const double line_width =
      std::isfinite(scenario.line_width) && scenario.line_width > 0.0 ? scenario.line_width : 0.0;
  const double extent = std::max(bounds.max.x() - bounds.min.x(), bounds.max.y() - bounds.min.y());
  const double margin = line_width + palette::kMarginFraction * extent;
  const double world_w = bounds.max.x() - bounds.min.x() + 2.0 * margin;
  const double world_h = bounds.max.y() - bounds.min.y() + 2.0 * margin;
  const int picture_rows = std::max(1, static_cast<int>(std::round(width * world_h / world_w)));
  const double shrink = std::min(1.0, static_cast<double>(height) / picture_rows);
  const int cols = shrink < 1.0 ? static_cast<int>(std::lround(width * shrink)) : width;
  const int rows = shrink < 1.0 ? static_cast<int>(std::lround(picture_rows * shrink)) : picture_rows;
  scale_ = width / world_w * shrink;
  shrink_ = shrink;
  thin_whole_ = palette::thin_px(width, picture_rows);
  const Vec2 offset((width - cols) / 2, (height - rows) / 2);
  origin_ = Vec2(bounds.min.x() - margin - offset.x() / scale_, bounds.max.y() + margin + offset.y() / scale_);

  // The territory and its line, over the background.
  background_.resize(static_cast<std::size_t>(width) * height * 3);
  const Rgb grey = rgb(palette::kBackground);
  const Rgb floor = rgb(palette::kFloor);
  const Rgb line = rgb(palette::kLine);
  for (std::size_t k = 0; k < background_.size(); k += 3) {
    std::copy(grey.begin(), grey.end(), background_.begin() + static_cast<std::ptrdiff_t>(k));
  }
  const PixelBox picture{static_cast<int>(offset.x()), static_cast<int>(offset.y()),
                         static_cast<int>(offset.x()) + cols, static_cast<int>(offset.y()) + rows};
  for_each_pixel(background_, width, picture, [&](std::uint8_t* pixel, const Vec2& q) {
    const Vec2 world(origin_.x() + q.x() / scale_, origin_.y() - q.y() / scale_);
    const double sd = scenario.territory.signed_distance(world) * scale_;
    const double inside = coverage(sd);
    blend(pixel, floor, inside);
    if (line_width > 0.0) {
      blend(pixel, line, coverage(sd - line_width * scale_) - inside);
    }
  });

  shapes_.reserve(scenario.objects.size());
  for (const scenario::Object& object : scenario.objects) {
    const bool box = object.shape == scenario::ObjectShape::box && object.size.x() > 0.0 && object.size.y() > 0.0;
    shapes_.push_back({box, object.radius, object.size});
  }
  footprint_ = scenario.robot.footprint;
  maneuver_radius_ = scenario.robot.maneuver_radius;
}

Vec2 ObservationImage::to_pixel(const Vec2& p) const {
  return {(p.x() - origin_.x()) * scale_, (origin_.y() - p.y()) * scale_};
}

void ObservationImage::draw(std::span<const ObjectPlacement> objects, const scenario::Pose& robot,
                            std::span<std::uint8_t> image) const {
  if (objects.size() != shapes_.size()) {
    throw std::invalid_argument("ObservationImage::draw: objects must hold " + std::to_string(shapes_.size()) +
                                " placements, got " + std::to_string(objects.size()));
  }
  if (image.size() != background_.size()) {
    throw std::invalid_argument("ObservationImage::draw: the image must hold " + std::to_string(background_.size()) +
                                " bytes, got " + std::to_string(image.size()));
  }
  // The objects that stood still since the last image, from the first on,
  // belong in the layer; the layer stays as it is while it holds no more
  // than those (at the placements they have now), and is drawn again when
  // it holds a moved one or when more have come to rest.
  std::size_t resting = 0;
  if (last_objects_.size() == objects.size()) {
    while (resting < objects.size() && objects[resting] == last_objects_[resting]) {
      ++resting;
    }
  }
  const std::size_t layered = layer_objects_.size();
  const bool layer_holds_moved = !std::equal(layer_objects_.begin(), layer_objects_.end(), objects.begin());
  if (layer_.empty() || layer_holds_moved || resting > layered) {
    layer_ = background_;
    draw_objects(objects, 0, resting, layer_);
    layer_objects_.assign(objects.begin(), objects.begin() + static_cast<std::ptrdiff_t>(resting));
  }
  last_objects_.assign(objects.begin(), objects.end());

  std::copy(layer_.begin(), layer_.end(), image.begin());
  draw_objects(objects, layer_objects_.size(), objects.size(), image);
  draw_robot(robot, image);
}

void ObservationImage::draw_objects(std::span<const ObjectPlacement> objects, std::size_t first, std::size_t last,
                                    std::span<std::uint8_t> image) const {
  const PixelBox all{0, 0, width_, height_};
  // Canvas's thickness and dash rules count whole pixels of the picture
  // before it is scaled into the image.
  const double shrink = shrink_;
  const double half_thin = 0.5 * thin_whole_ * shrink;
  for (std::size_t i = first; i < last; ++i) {
    const Shape& shape = shapes_[i];
    const Vec2 centre = to_pixel(objects[i].position);
    const double radius = shape.radius * scale_;
    if (shape.box) {
      const Vec2 axis(std::cos(objects[i].angle), -std::sin(objects[i].angle));
      const Vec2 half = 0.5 * scale_ * shape.size;
      const Rgb fill = rgb(palette::kBox);
      const Rgb edge = rgb(palette::kBoxEdge);
      for_each_pixel(image, width_, around_rect(centre, axis, half, half_thin + 0.5, all),
                     [&](std::uint8_t* pixel, const Vec2& q) {
                       paint_outlined(pixel, rect_distance(q, centre, axis, half), fill, edge, half_thin);
                     });
      if (radius / shrink >= palette::kMinDashedRadiusPx) {
        ring(image, width_, all, centre, radius, 1.0 * shrink, palette::dash_count(radius / shrink, 1), edge);
      }
    } else {
      outlined_disc(image, width_, all, centre, radius, rgb(palette::kCan), rgb(palette::kCanEdge), half_thin);
    }
  }
}

void ObservationImage::draw_robot(const scenario::Pose& robot, std::span<std::uint8_t> image) const {
  const PixelBox all{0, 0, width_, height_};
  // Canvas's thickness and dash rules count whole pixels of the picture
  // before it is scaled into the image.
  const double shrink = shrink_;
  const int thin_whole = thin_whole_;
  const double thin = thin_whole * shrink;
  const double half_thin = 0.5 * thin;
  const Vec2 centre = to_pixel(robot.position);
  const double maneuver = maneuver_radius_ * scale_;
  ring(image, width_, all, centre, maneuver, thin, palette::dash_count(maneuver / shrink, thin_whole),
       rgb(palette::kManeuver));
  const Vec2 axis(std::cos(robot.heading), -std::sin(robot.heading));
  const Vec2 half = 0.5 * scale_ * Vec2(footprint_.length, footprint_.width);
  const Rgb body = rgb(palette::kRobot);
  const Rgb body_edge = rgb(palette::kRobotEdge);
  for_each_pixel(image, width_, around_rect(centre, axis, half, half_thin + 0.5, all),
                 [&](std::uint8_t* pixel, const Vec2& q) {
    paint_outlined(pixel, rect_distance(q, centre, axis, half), body, body_edge, half_thin);
  });

  // The heading arrow, as Canvas::arrow draws it: a shaft thin + 1 wide to
  // half the head's length short of the tip, and a triangular head.
  const double reach =
      scale_ * (0.5 * footprint_.length + 0.35 * std::max(footprint_.length, footprint_.width));
  const Vec2 tip = centre + reach * axis;
  const int shaft_whole = thin_whole + 1;
  const double head = palette::arrow_head_px(shaft_whole, reach / shrink) * shrink;
  const Vec2 base = tip - head * axis;
  const Vec2 across(-axis.y(), axis.x());
  const Triangle triangle({tip, base + 0.6 * head * across, base - 0.6 * head * across});
  const Vec2 shaft_end = tip - 0.5 * head * axis;
  const double shaft_half = 0.5 * shaft_whole * shrink;
  const Rgb heading = rgb(palette::kHeading);
  const Vec2 low = centre.cwiseMin(tip);
  const Vec2 high = centre.cwiseMax(tip);
  for_each_pixel(image, width_, around(low, high, std::max(shaft_half, 0.6 * head) + 0.5, all),
                 [&](std::uint8_t* pixel, const Vec2& q) {
    const double shaft = segment_distance(q, centre, shaft_end) - shaft_half;
    const double sd = std::min(shaft, triangle.distance(q));
    blend(pixel, heading, coverage(sd));
  });
}

}  // namespace terraclean::render
