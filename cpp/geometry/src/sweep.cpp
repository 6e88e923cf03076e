#include "terraclean/geometry/sweep.hpp"

#include <algorithm>

namespace terraclean::geometry {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_squared = ab.squaredNorm();
  if (!(length_squared > 0.0)) {
    return (p - a).norm();
  }
  const double t = std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0);
  if (t <= 0.0) {
    return (p - a).norm();
  }
  if (t >= 1.0) {
    return (p - b).norm();
  }
  return (p - (a + t * ab)).norm();
}

double swept_disc_clearance(const Vec2& a, const Vec2& b, double radius, const Disc& obstacle) {
  return distance_to_segment(obstacle.center, a, b) - radius - obstacle.radius;
}

bool swept_disc_clear(const Vec2& a, const Vec2& b, double radius, const Disc& obstacle) {
  return swept_disc_clearance(a, b, radius, obstacle) >= 0.0;
}

bool swept_disc_inside(const ConvexRegion& region, const Vec2& a, const Vec2& b, double radius) {
  // The erosion of a convex region by a disc is convex, so the segment's
  // centres stay in it iff both end points do.
  return region.contains_disc({a, radius}) && region.contains_disc({b, radius});
}

}  // namespace terraclean::geometry
