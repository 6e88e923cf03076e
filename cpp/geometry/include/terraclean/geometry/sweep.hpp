#pragma once
/// Clearance of a disc swept along a segment: the robot's circumscribed circle
/// moving along one straight piece of a path (docs/model.md, "Conditions for
/// pushing an object out", Condition 3).

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/types.hpp"

namespace terraclean::geometry {

/// Distance from `p` to the closed segment [a, b] [m]. a == b is allowed.
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

/// Smallest gap [m] between a disc of `radius` swept from `a` to `b` and the
/// disc `obstacle`; negative when they overlap.
double swept_disc_clearance(const Vec2& a, const Vec2& b, double radius, const Disc& obstacle);

/// True if the swept disc and `obstacle` share no interior point.
bool swept_disc_clear(const Vec2& a, const Vec2& b, double radius, const Disc& obstacle);

/// True if a disc of `radius` swept from `a` to `b` stays in the convex
/// `region`. Exact: the swept shape is the convex hull of its end discs.
bool swept_disc_inside(const ConvexRegion& region, const Vec2& a, const Vec2& b, double radius);

}  // namespace terraclean::geometry
