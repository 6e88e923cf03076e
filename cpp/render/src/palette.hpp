#pragma once
// The colours of top-down pictures, OpenCV BGR, shared by render_scenario()
// and ObservationImage so that both look alike.

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

namespace terraclean::render::palette {

inline const cv::Scalar kBackground(128, 128, 128);  // beyond the line: neutral mid grey
inline const cv::Scalar kFloor(235, 238, 240);       // the territory
inline const cv::Scalar kLine(20, 20, 20);           // the boundary line
inline const cv::Scalar kCan(40, 60, 215);           // circle-shaped objects: red
inline const cv::Scalar kCanEdge(20, 30, 130);
inline const cv::Scalar kBox(110, 160, 40);          // box-shaped objects: teal green
inline const cv::Scalar kBoxEdge(60, 95, 20);
inline const cv::Scalar kRobot(100, 78, 58);         // robot body: dark blue-grey
inline const cv::Scalar kRobotEdge(55, 40, 30);
inline const cv::Scalar kHeading(0, 190, 255);       // heading arrow: amber
inline const cv::Scalar kManeuver(170, 110, 60);     // manoeuvre disc: blue
inline const cv::Scalar kText(35, 35, 35);

/// Fraction of the territory extent added as margin around it, beyond the line.
inline constexpr double kMarginFraction = 0.08;
/// A box's circumscribed circle is drawn only from this radius [px] up.
inline constexpr double kMinDashedRadiusPx = 8.0;

/// The width [px] of thin outlines in a picture of `cols` x `rows` pixels:
/// sizes follow the picture, so that a 96 px observation and an 800 px
/// figure look alike; 2 px at 800 px, never under 1 px.
inline int thin_px(int cols, int rows) {
  const double unit = std::sqrt(static_cast<double>(cols) * rows);
  return std::max(1, static_cast<int>(std::lround(unit / 400.0)));
}

/// The dashes of a dashed circle of `radius_px` drawn `thickness_px` wide:
/// dash and gap of about max(4, 3 t + 2) px each, at most 720; fewer than 3
/// means the circle is drawn solid. Dash d covers the angles [d, d + 1/2)
/// times 2 pi / dashes, counter-clockwise from the +x axis in the world.
inline int dash_count(double radius_px, int thickness_px) {
  const double dash_px = std::max(4.0, 3.0 * thickness_px + 2.0);
  return static_cast<int>(std::min(720.0, std::floor(2.0 * 3.14159265358979323846 * radius_px / (2.0 * dash_px))));
}

/// The length [px] of an arrow's head, for a shaft `thickness_px` wide and
/// `length_px` long; the head is a triangle 1.2 times as wide as it is long.
inline double arrow_head_px(int thickness_px, double length_px) {
  return std::min(std::max(5.0, 3.0 * thickness_px + 4.0), 0.5 * length_px);
}

}  // namespace terraclean::render::palette
