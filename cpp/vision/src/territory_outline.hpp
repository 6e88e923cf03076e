#pragma once
// The territory in a camera frame: the inner edge of the dark boundary line,
// mapped onto the floor, as a convex polygon or a circle (internal to
// cpp/vision).

#include <opencv2/core.hpp>
#include <optional>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/vision/calibration.hpp"

namespace terraclean::vision {

/// Per-pixel planes of one frame that the territory search reads, best
/// taken from a smoothed frame (pixel noise makes grey pixels chromatic).
struct FramePlanes {
  cv::Mat value;       ///< max(B, G, R), CV_8U.
  cv::Mat chroma;      ///< max(B, G, R) - min(B, G, R), CV_8U.
  cv::Mat brightness;  ///< Bare-floor brightness, CV_32F (pixels::floor_brightness).
};

/// Finds the territory: the floor pixels (light and unsaturated against the
/// local floor brightness) form regions separated by the line, the objects
/// and the robot's body; the largest region not touching the image border
/// is the territory's floor. Its outer contour, grown to the mid level
/// between floor and line, is mapped onto the floor and its convex hull
/// taken, which fills the dents where objects or the robot cover the line.
/// The hull is reported as a circle when every edge point lies within
/// `circle_tolerance` [m] of the fitted circle, otherwise as a polygon with
/// each side fitted to its edge points. nullopt when no such region exists.
std::optional<geometry::ConvexRegion> find_territory(const FramePlanes& planes, const Calibration& calibration,
                                                     double circle_tolerance);

}  // namespace terraclean::vision
