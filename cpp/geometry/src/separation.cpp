#include "terraclean/geometry/separation.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>
#include <vector>

namespace terraclean::geometry {

namespace {

/// Projection interval of points (any range of Vec2) on an axis.
template <typename Points>
std::pair<double, double> project(const Points& points, const Vec2& axis) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Vec2& p : points) {
    const double d = p.dot(axis);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

bool separated_on(const Vec2& axis, const std::array<Vec2, 4>& corners, const std::vector<Vec2>& polygon) {
  const auto [a_lo, a_hi] = project(corners, axis);
  const auto [b_lo, b_hi] = project(polygon, axis);
  return a_hi <= b_lo || b_hi <= a_lo;
}

}  // namespace

bool rect_outside(const ConvexRegion& territory, const OrientedRect& rect) {
  if (territory.is_circle()) {
    return rect.distance_to(territory.center()) >= territory.radius();
  }
  const std::array<Vec2, 4> corners = rect.corners();
  const Vec2 u = rect.axis();
  if (separated_on(u, corners, territory.vertices()) ||
      separated_on(Vec2{-u.y(), u.x()}, corners, territory.vertices())) {
    return true;
  }
  const std::vector<Vec2>& v = territory.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 edge = v[(i + 1) % v.size()] - v[i];
    if (separated_on(Vec2{edge.y(), -edge.x()}, corners, v)) {
      return true;
    }
  }
  return false;
}


}  // namespace terraclean::geometry
