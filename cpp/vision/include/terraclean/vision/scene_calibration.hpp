#pragma once
/// Calibration from the scene itself: the floor homography from ArUco
/// markers lying at known floor positions, or from the detected territory
/// outline and its known size. A lens model from a prior calibration of the
/// camera's intrinsics, where given, undistorts first.

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/vision/calibration.hpp"

namespace terraclean::vision {

/// An ArUco marker (DICT_4X4_50) on the floor, by id, and where its centre is [m].
struct MarkerPlacement {
  int id = 1;
  Vec2 center{0.0, 0.0};
};

/// The homography that maps each placed marker's centre, as seen in `frame`
/// (CV_8UC3 or CV_8UC1), to its floor position: exact for 4 markers, least
/// squares for more. Throws CalibrationError naming a marker that is not seen,
/// fewer than 4 placements, a repeated id, or markers on one line.
Calibration calibrate_from_markers(const cv::Mat& frame, const std::vector<MarkerPlacement>& markers,
                                   const std::optional<Lens>& lens = std::nullopt);

/// The homography that maps the inner edge of the boundary line seen in
/// `frame` onto `territory`, which gives its true shape, size and place.
/// A polygon's corners fix the full homography, in the order that keeps
/// floor +x along the image's +u. A circle fixes only scale and place, so
/// the camera is taken to look straight down with the image's u along +x
/// (v along -y). Throws CalibrationError if no line is found, or a polygon's
/// corner count differs from the one seen.
Calibration calibrate_from_territory(const cv::Mat& frame, const geometry::ConvexRegion& territory,
                                     const std::optional<Lens>& lens = std::nullopt);

}  // namespace terraclean::vision
