#pragma once
/// A picture of a region of the floor: maps world coordinates [m] (x right,
/// y up) to pixels (u right, v down) and draws anti-aliased shapes in metres.

#include <opencv2/core.hpp>
#include <string_view>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/geometry/types.hpp"

namespace terraclean::render {

using geometry::Vec2;

/// Colours are OpenCV BGR.
class Canvas {
 public:
  /// An image `width_px` wide showing `world` plus `margin` [m] on every side,
  /// with square pixels; the height follows from the aspect ratio.
  Canvas(const geometry::Bounds& world, double margin, int width_px, const cv::Scalar& background);

  /// The BGR, 8-bit, 3-channel image drawn so far.
  const cv::Mat& image() const { return image_; }
  /// Pixels per metre.
  double scale() const { return scale_; }
  /// Pixel position of a world point (sub-pixel). Pixel (i, j) covers
  /// [i, i+1) x [j, j+1), so `p` shows in pixel (floor(u), floor(v)).
  cv::Point2d to_pixel(const Vec2& p) const;
  /// World point [m] of a sub-pixel position: the inverse of to_pixel().
  Vec2 to_world(const cv::Point2d& px) const;

  /// Grows the image, at the same scale, with `background` on the sides
  /// where `world` [m] would not show, so that all of `world` is in the
  /// picture; never beyond 16384 px a side (then `world` is cut there).
  /// Drawings made so far keep their world positions.
  void extend_to_include(const geometry::Bounds& world, const cv::Scalar& background);

  void fill_region(const geometry::ConvexRegion& region, const cv::Scalar& colour);
  /// The band of `width` [m] just outside `region`'s boundary.
  void stroke_region_outside(const geometry::ConvexRegion& region, double width, const cv::Scalar& colour);
  void fill_disc(const geometry::Disc& disc, const cv::Scalar& colour);
  /// Outline of a disc, `thickness_px` pixels wide; dashed if `dashed`.
  void stroke_disc(const geometry::Disc& disc, const cv::Scalar& colour, int thickness_px, bool dashed = false);
  void fill_rect(const geometry::OrientedRect& rect, const cv::Scalar& colour);
  /// `rect` tinted with `colour` at `opacity` in [0, 1]: 1 paints over what
  /// is beneath, 0.25 lets three quarters of it show through.
  void fill_rect_translucent(const geometry::OrientedRect& rect, const cv::Scalar& colour, double opacity);
  void stroke_rect(const geometry::OrientedRect& rect, const cv::Scalar& colour, int thickness_px);
  void line(const Vec2& a, const Vec2& b, const cv::Scalar& colour, int thickness_px);
  /// Open polyline through `points` [m], with round joints.
  void polyline(const std::vector<Vec2>& points, const cv::Scalar& colour, int thickness_px);
  void arrow(const Vec2& from, const Vec2& to, const cv::Scalar& colour, int thickness_px);
  /// Text with its lower-left corner near `anchor`, `height_px` tall.
  void text(const Vec2& anchor, std::string_view label, const cv::Scalar& colour, double height_px);
  /// Text at a pixel position, for legends and captions.
  void text_px(const cv::Point& origin, std::string_view label, const cv::Scalar& colour, double height_px);
  /// Size [px] that text() gives `label` at `height_px`: width, and height
  /// above the baseline; `baseline` [px], if given, gets the depth below it.
  /// Text too small for text() to draw is measured all the same.
  cv::Size text_size(std::string_view label, double height_px, int* baseline = nullptr) const;
  /// A scale bar in the lower-left corner, with a round length (1, 2 or 5
  /// times a power of ten metres) about a fifth of the image wide.
  void scale_bar(const cv::Scalar& colour);

 private:
  cv::Mat image_;
  Vec2 origin_;   // world point at pixel (0, 0)
  double scale_;  // pixels per metre
};

}  // namespace terraclean::render
