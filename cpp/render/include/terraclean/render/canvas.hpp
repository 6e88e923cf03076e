#pragma once
/// A picture of a region of the floor: maps world coordinates [m] (x right,
/// y up) to pixels (u right, v down) and draws anti-aliased shapes in metres.

#include <opencv2/core.hpp>
#include <string_view>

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

  void fill_region(const geometry::ConvexRegion& region, const cv::Scalar& colour);
  /// The band of `width` [m] just outside `region`'s boundary.
  void stroke_region_outside(const geometry::ConvexRegion& region, double width, const cv::Scalar& colour);
  void fill_disc(const geometry::Disc& disc, const cv::Scalar& colour);
  /// Outline of a disc, `thickness_px` pixels wide; dashed if `dashed`.
  void stroke_disc(const geometry::Disc& disc, const cv::Scalar& colour, int thickness_px, bool dashed = false);
  void fill_rect(const geometry::OrientedRect& rect, const cv::Scalar& colour);
  void stroke_rect(const geometry::OrientedRect& rect, const cv::Scalar& colour, int thickness_px);
  void line(const Vec2& a, const Vec2& b, const cv::Scalar& colour, int thickness_px);
  void arrow(const Vec2& from, const Vec2& to, const cv::Scalar& colour, int thickness_px);
  /// Text with its lower-left corner near `anchor`, `height_px` tall.
  void text(const Vec2& anchor, std::string_view label, const cv::Scalar& colour, double height_px);
  /// Text at a pixel position, for legends and captions.
  void text_px(const cv::Point& origin, std::string_view label, const cv::Scalar& colour, double height_px);
  /// A scale bar in the lower-left corner, with a round length (1, 2 or 5
  /// times a power of ten metres) about a fifth of the image wide.
  void scale_bar(const cv::Scalar& colour);

 private:
  cv::Mat image_;
  Vec2 origin_;   // world point at pixel (0, 0)
  double scale_;  // pixels per metre
};

}  // namespace terraclean::render
