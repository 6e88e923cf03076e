#include "terraclean/planning/corridor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace terraclean::planning {

geometry::OrientedRect Corridor::rectangle() const { return geometry::OrientedRect::from_axis(origin, end(), width); }

double corridor_width(double object_radius, double maneuver_radius) {
  return std::max(2.0 * object_radius, 2.0 * maneuver_radius);
}

std::optional<Corridor> corridor_along(const geometry::ConvexRegion& territory, const Disc& object, double heading,
                                       double maneuver_radius) {
  Corridor corridor;
  corridor.origin = object.center;
  corridor.heading = wrap_angle(heading);
  corridor.direction = geometry::unit_vector(corridor.heading);
  if (!territory.contains(object.center)) {
    // A centre already beyond the line: only headings that go on away from
    // the territory have a corridor, of length 0. (A plan's objects start
    // inside; the live loop meets objects left astride the line.)
    if (territory.disc_outside(object) || territory.ray_exit(object.center, corridor.direction)) {
      return std::nullopt;
    }
    corridor.length = 0.0;
    corridor.width = corridor_width(object.radius, maneuver_radius);
    return corridor;
  }
  const auto exit = territory.ray_exit(object.center, corridor.direction);
  corridor.length = exit ? exit->distance : 0.0;
  corridor.width = corridor_width(object.radius, maneuver_radius);
  return corridor;
}

double minimal_corridor_heading(const geometry::ConvexRegion& territory, const Vec2& center) {
  if (!territory.contains(center)) {
    const Vec2 away = center - territory.nearest_boundary_point(center);  // straight on out
    return std::atan2(away.y(), away.x());
  }
  Vec2 towards = territory.nearest_boundary_point(center) - center;
  if (towards.norm() <= 1e-12 * (1.0 + territory.extent())) {
    // On the boundary every outward heading has length 0. Take the outward
    // normal there: the nearest boundary direction seen from a point just
    // inside.
    const Vec2 inside = center + (territory.center() - center) * 1e-6;
    towards = territory.nearest_boundary_point(inside) - inside;
  }
  return std::atan2(towards.y(), towards.x());
}

Vec2 start_place(const Disc& object, const Vec2& direction, double maneuver_radius) {
  return object.center - direction * (object.radius + maneuver_radius);
}

double wrap_angle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, kTwoPi);  // in [-pi, pi]
  if (wrapped <= -std::numbers::pi) {
    wrapped += kTwoPi;
  }
  return wrapped;
}

}  // namespace terraclean::planning

namespace terraclean::planning {

// Both senses alternately, counter-clockwise first: the first clear corridor
// found is then the one closest in angle to T_min, so the shortest nearby
// push, and a neighbour that blocks T_min on one side does not send the
// search the long way round. The paper rotates until the search "returns to
// T_min"; alternating covers the same full turn.
std::vector<double> rotation_order(double step) {
  std::vector<double> rotations{0.0};
  constexpr double kTolerance = 1e-9;
  for (int k = 1;; ++k) {
    const double angle = k * step;
    if (angle < std::numbers::pi - kTolerance) {
      rotations.push_back(angle);
      rotations.push_back(-angle);
    } else {
      if (angle <= std::numbers::pi + kTolerance) {
        rotations.push_back(std::numbers::pi);
      }
      break;
    }
  }
  return rotations;
}

}  // namespace terraclean::planning
