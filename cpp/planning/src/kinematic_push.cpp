#include "terraclean/planning/kinematic_push.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace terraclean::planning {

namespace {

/// Backing-up margin [m], so that "inside" survives rounding.
constexpr double kInsideMargin = 1e-9;

/// The larger t with |c + t u - p| = radius, if the ray meets that circle.
std::optional<double> leave_circle(const Vec2& c, const Vec2& u, const Vec2& p, double radius) {
  const Vec2 offset = c - p;
  const double along = offset.dot(u);
  const double discriminant = along * along - offset.squaredNorm() + radius * radius;
  if (discriminant < 0.0) {
    return std::nullopt;
  }
  return -along + std::sqrt(discriminant);
}

/// Where the ray from the object's centre along the unit `u` leaves the
/// territory grown by r (its points within r of it): for a circle, its
/// circle of radius R + r; for a polygon, an edge moved out by r, or an arc
/// of radius r about a vertex, whichever the crossing lies on.
std::optional<double> crossing_grown_outline(const geometry::ConvexRegion& territory, const Disc& object,
                                             const Vec2& u) {
  const Vec2& c = object.center;
  const double r = object.radius;
  if (territory.is_circle()) {
    return leave_circle(c, u, territory.center(), territory.radius() + r);
  }
  const auto& vertices = territory.vertices();
  const std::size_t n = vertices.size();
  std::optional<double> found;
  const auto take = [&](double t) {
    if (t >= 0.0 && (!found || t > *found)) found = t;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[(i + 1) % n];
    const Vec2 edge = b - a;
    const Vec2 outward = Vec2(edge.y(), -edge.x()).normalized();
    const double approach = outward.dot(u);
    if (approach > 0.0) {
      const double t = (r - outward.dot(c - a)) / approach;
      const double along = (c + u * t - a).dot(edge) / edge.squaredNorm();
      if (along >= 0.0 && along <= 1.0) take(t);
    }
    // The arc about vertex b, between this edge's normal and the next's.
    if (const auto t = leave_circle(c, u, b, r)) {
      const Vec2 from_vertex = c + u * *t - b;
      const Vec2 next = vertices[(i + 2) % n] - b;
      if (from_vertex.dot(edge) >= 0.0 && from_vertex.dot(next) <= 0.0) take(*t);
    }
  }
  return found;
}

}  // namespace

double exit_distance(const geometry::ConvexRegion& territory, const Disc& object, const Vec2& direction) {
  const auto is_out = [&](double t) { return territory.signed_distance(object.center + direction * t) >= object.radius; };
  // Where the centre crosses the outline of the territory grown by r, worked
  // out; checked, and found by bisection should rounding defeat it.
  if (const auto t = crossing_grown_outline(territory, object, direction); t && is_out(*t)) {
    return *t + kPushMargin;
  }
  // The distance to a convex region grows monotonically once the centre has
  // left it, so the first t with distance >= r is found by bisection, keeping
  // `outside` always at a point that is fully outside.
  const auto exit = territory.ray_exit(object.center, direction);
  double inside = 0.0;
  double outside = (exit ? exit->distance : 0.0) + object.radius;
  for (int doubling = 0; doubling < 64 && !is_out(outside); ++doubling) {
    inside = outside;
    outside = 2.0 * outside + territory.extent();
  }
  for (int step = 0; step < 200 && outside - inside > 1e-13 * (1.0 + outside); ++step) {
    const double middle = 0.5 * (inside + outside);
    (is_out(middle) ? outside : inside) = middle;
  }
  return outside + kPushMargin;
}

double advance_inside(const geometry::ConvexRegion& territory, const Vec2& from, const Vec2& direction, double radius) {
  if (territory.is_circle()) {
    const Vec2 offset = from - territory.center();
    const double along = direction.dot(offset);
    const double reach = territory.radius() - radius;
    const double discriminant = along * along - offset.squaredNorm() + reach * reach;
    if (reach < 0.0 || discriminant < 0.0) {
      return 0.0;
    }
    return std::max(0.0, -along + std::sqrt(discriminant));
  }
  const auto& vertices = territory.vertices();
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec2 edge = vertices[(i + 1) % vertices.size()] - vertices[i];
    const Vec2 outward = Vec2(edge.y(), -edge.x()).normalized();
    const double approach = outward.dot(direction);
    if (approach > 0.0) {
      limit = std::min(limit, (-radius - outward.dot(from - vertices[i])) / approach);
    }
  }
  return std::isfinite(limit) ? std::max(0.0, limit) : 0.0;
}

std::optional<PushResult> kinematic_push(const geometry::ConvexRegion& territory, const Disc& object,
                                         const Vec2& direction, const Vec2& start, const PushingRobot& robot) {
  return kinematic_push_by(territory, object, direction, start, robot, exit_distance(territory, object, direction));
}

std::optional<PushResult> kinematic_push_by(const geometry::ConvexRegion& territory, const Disc& object,
                                            const Vec2& direction, const Vec2& start, const PushingRobot& robot,
                                            double travel) {
  PushResult result;
  result.object_final = object.center + direction * travel;
  const Vec2 pushing_at = result.object_final - direction * (object.radius + robot.nose);
  if (!territory.contains(pushing_at)) {
    return std::nullopt;
  }
  const double pushed = std::max(0.0, direction.dot(pushing_at - start));
  const double allowed = std::max(0.0, advance_inside(territory, start, direction, robot.body_radius) - kInsideMargin);
  result.robot_final = start + direction * std::min(pushed, allowed);
  return result;
}

}  // namespace terraclean::planning

namespace terraclean::planning {

GroupTravel group_travel(const geometry::ConvexRegion& territory, const Disc& object, std::span<const Disc> carried,
                         const Vec2& direction) {
  // The face's final axis coordinate F: far enough for each object alone.
  double face = exit_distance(territory, object, direction) - object.radius;
  for (const Disc& other : carried) {
    const double ahead = (other.center - object.center).dot(direction);
    face = std::max(face, ahead - other.radius + exit_distance(territory, other, direction));
  }
  GroupTravel result;
  result.travel = face + object.radius;
  for (const Disc& other : carried) {
    result.carried.push_back(carried_final(object, other, direction, result.travel));
  }
  return result;
}

Vec2 carried_final(const Disc& object, const Disc& other, const Vec2& direction, double travel) {
  const double face = travel - object.radius;
  const double ahead = (other.center - object.center).dot(direction);
  return other.center + direction * std::max(0.0, face - (ahead - other.radius));
}

std::optional<PushResult> relocation_push(const geometry::ConvexRegion& territory, const Disc& object,
                                          const Vec2& direction, double distance, const PushingRobot& robot,
                                          double maneuver_radius) {
  PushResult result;
  result.object_final = object.center + direction * distance;
  if (!territory.contains_disc({result.object_final, object.radius})) {
    return std::nullopt;
  }
  const Vec2 pushing_at = result.object_final - direction * (object.radius + robot.nose);
  if (!territory.contains_disc({pushing_at, robot.body_radius})) {
    return std::nullopt;
  }
  result.robot_final = result.object_final - direction * (object.radius + maneuver_radius);
  if (!territory.contains_disc({result.robot_final, maneuver_radius})) {
    return std::nullopt;
  }
  return result;
}

}  // namespace terraclean::planning
