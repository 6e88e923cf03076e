#include "terraclean/planning/kinematic_push.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terraclean::planning {

namespace {

/// Backing-up margin [m], so that "inside" survives rounding.
constexpr double kInsideMargin = 1e-9;

}  // namespace

double exit_distance(const geometry::ConvexRegion& territory, const Disc& object, const Vec2& direction) {
  // The distance to a convex region grows monotonically once the centre has
  // left it, so the first t with distance >= r is found by bisection, keeping
  // `outside` always at a point that is fully outside.
  const auto is_out = [&](double t) { return territory.signed_distance(object.center + direction * t) >= object.radius; };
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
  PushResult result;
  result.object_final = object.center + direction * exit_distance(territory, object, direction);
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
