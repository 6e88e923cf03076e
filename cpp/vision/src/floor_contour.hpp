#pragma once
// Pixel contours mapped onto the floor, and the plane geometry the detector
// measures them with: area centroid, convex hull, circle fits (internal to
// cpp/vision).

#include <opencv2/core.hpp>
#include <vector>

#include "terraclean/geometry/types.hpp"
#include "terraclean/vision/calibration.hpp"

namespace terraclean::vision::contour {

using geometry::Vec2;

/// How far the edge of a thresholded region lies outside the centres of its
/// boundary pixels, on average over edge directions [px]. A pixel belongs to
/// the region when its centre does; the boundary pixel centres then sit
/// between 0 and 1 px (axis-aligned edges) or 0 and 0.71 px (diagonal edges)
/// inside the edge, 0.45 px on average around a disc.
inline constexpr double kEdgeOffset = 0.45;

/// The floor points [m] of a closed pixel contour (as cv::findContours gives
/// it, in a region of interest starting at `offset` [px]), each first moved
/// `outward` [px] along the contour's outward normal in the image.
std::vector<Vec2> to_floor(const Calibration& calibration, const std::vector<cv::Point>& pixels, cv::Point offset,
                           double outward);

/// Signed area of a polygon [m^2], positive counter-clockwise.
double area(const std::vector<Vec2>& polygon);
/// Area centroid of a simple polygon [m].
Vec2 centroid(const std::vector<Vec2>& polygon);

/// Convex hull, counter-clockwise, without collinear points.
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

/// Distance from `p` to the boundary of the convex polygon `hull` [m].
double distance_to_boundary(const std::vector<Vec2>& hull, const Vec2& p);

/// A least-squares circle (algebraic fit refined geometrically).
struct CircleFit {
  Vec2 center{0.0, 0.0};     ///< [m].
  double radius = 0.0;       ///< [m].
  double max_residual = 0.0; ///< Largest | |p - center| - radius | over the points [m].
};
CircleFit fit_circle(const std::vector<Vec2>& points);

/// The smallest circle containing every point: its radius [m].
double enclosing_radius(const std::vector<Vec2>& points);

}  // namespace terraclean::vision::contour
