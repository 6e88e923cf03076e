#pragma once
/// Basic planar types of terraclean. All lengths are in metres, all angles in
/// radians counter-clockwise from +x (see docs/architecture.md, "Units and
/// frames").

#include <Eigen/Core>

namespace terraclean::geometry {

/// A point or a vector in the floor plane [m].
using Vec2 = Eigen::Vector2d;

/// A closed disc: a circumscribed circle of an object, or a manoeuvre area.
struct Disc {
  Vec2 center{0.0, 0.0};  ///< Centre [m].
  double radius = 0.0;    ///< Radius [m], >= 0.
};

/// 2-D cross product (z component of a x b).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Unit vector at `angle` [rad] from +x.
Vec2 unit_vector(double angle);

}  // namespace terraclean::geometry
