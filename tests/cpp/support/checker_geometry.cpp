// The plan checker's own geometry; see checker_geometry.hpp.
// Deliberately shares no code with the project's libraries.

#include "support/checker_geometry.hpp"

#include <cstddef>
#include <limits>

namespace terraclean::test::checker {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

double distance_to_segment(Point p, Point a, Point b) {
  const Point ab = b - a;
  const double length_squared = dot(ab, ab);
  if (length_squared == 0.0) {
    return distance(p, a);
  }
  const double t = std::clamp(dot(p - a, ab) / length_squared, 0.0, 1.0);
  return distance(p, a + t * ab);
}

double distance_to_corridor(Point p, Point origin, Point u, double length, double half_width) {
  const Point d = p - origin;
  const double along = dot(d, u);
  const double across = std::abs(dot(d, left_normal(u)));
  const double beyond_ends = std::max({0.0, -along, along - length});
  const double beyond_sides = std::max(0.0, across - half_width);
  return std::hypot(beyond_ends, beyond_sides);
}

Territory Territory::circle(Point center, double radius) {
  Territory territory;
  territory.is_circle_ = true;
  territory.center_ = center;
  territory.radius_ = radius;
  return territory;
}

Territory Territory::polygon(std::vector<Point> vertices) {
  if (signed_area(vertices) < 0.0) {
    std::reverse(vertices.begin(), vertices.end());
  }
  Territory territory;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Point from = vertices[i];
    const Point to = vertices[(i + 1) % vertices.size()];
    const double length = distance(from, to);
    if (length > 0.0) {
      const Point along = (1.0 / length) * (to - from);
      territory.edges_.push_back({from, to, {along.y, -along.x}});
    }
  }
  return territory;
}

double Territory::signed_area(const std::vector<Point>& vertices) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Point a = vertices[i];
    const Point b = vertices[(i + 1) % vertices.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice_area;
}

double Territory::signed_distance(Point p) const {
  if (is_circle_) {
    return distance(p, center_) - radius_;
  }
  double deepest = -kInfinity;
  for (const Edge& edge : edges_) {
    deepest = std::max(deepest, dot(edge.outward, p - edge.from));
  }
  if (deepest <= 0.0) {
    return deepest;
  }
  double nearest = kInfinity;
  for (const Edge& edge : edges_) {
    nearest = std::min(nearest, distance_to_segment(p, edge.from, edge.to));
  }
  return nearest;
}

double Territory::exit_distance(Point origin, Point u) const {
  if (is_circle_) {
    const Point d = origin - center_;
    const double half_b = dot(u, d);
    const double c = dot(d, d) - radius_ * radius_;
    return -half_b + std::sqrt(std::max(0.0, half_b * half_b - c));
  }
  double exit = kInfinity;
  for (const Edge& edge : edges_) {
    const double approach = dot(edge.outward, u);
    if (approach > 0.0) {
      exit = std::min(exit, std::max(0.0, dot(edge.outward, edge.from - origin)) / approach);
    }
  }
  return exit;
}

std::optional<double> Territory::nearest_boundary_heading(Point p) const {
  if (is_circle_) {
    const Point d = p - center_;
    if (norm(d) <= kTieTolerance) {
      return std::nullopt;
    }
    return std::atan2(d.y, d.x);
  }
  const double deepest = signed_distance(p);
  std::optional<double> heading;
  int nearest_edges = 0;
  for (const Edge& edge : edges_) {
    if (dot(edge.outward, p - edge.from) >= deepest - kTieTolerance) {
      ++nearest_edges;
      heading = std::atan2(edge.outward.y, edge.outward.x);
    }
  }
  if (nearest_edges != 1) {
    return std::nullopt;
  }
  return heading;
}

}  // namespace terraclean::test::checker
