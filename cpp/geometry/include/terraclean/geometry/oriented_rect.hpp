#pragma once
/// An oriented rectangle: a corridor (docs/model.md, Definition 3), a box
/// object, or the robot's footprint.

#include <array>

#include "terraclean/geometry/types.hpp"

namespace terraclean::geometry {

class OrientedRect {
 public:
  /// A rectangle centred on `center` [m], `length` [m] along the heading
  /// `angle` [rad] and `width` [m] across it.
  OrientedRect(const Vec2& center, double length, double width, double angle);

  /// The rectangle of `width` [m] whose axis runs from `start` to `end` [m]:
  /// the corridor from an object's centre towards a boundary point.
  static OrientedRect from_axis(const Vec2& start, const Vec2& end, double width);

  const Vec2& center() const { return center_; }
  double length() const { return length_; }
  double width() const { return width_; }
  double angle() const { return angle_; }
  /// Unit vector along the length.
  const Vec2& axis() const { return axis_; }

  /// Corners, counter-clockwise [m].
  std::array<Vec2, 4> corners() const;
  /// Half of the diagonal: the circumscribed radius [m].
  double circumradius() const;

  /// True if `p` lies in the closed rectangle.
  bool contains(const Vec2& p) const;
  /// Distance from `p` to the rectangle [m]; 0 inside.
  double distance_to(const Vec2& p) const;

  /// True if the disc and the rectangle share an interior point (touching
  /// does not count).
  bool intersects(const Disc& disc) const;
  /// True if the two rectangles share an interior point (separating-axis
  /// test; touching does not count).
  bool intersects(const OrientedRect& other) const;

 private:
  Vec2 center_;
  double length_;
  double width_;
  double angle_;
  Vec2 axis_;
};

}  // namespace terraclean::geometry
