#include "terraclean/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace terraclean::geometry {

namespace {

/// |area| <= kAreaTolerance * extent^2 counts as zero area.
constexpr double kAreaTolerance = 1e-12;
/// |cross(e1, e2)| <= kCollinearTolerance * |e1| * |e2| (the sine of the turn
/// angle) counts as collinear.
constexpr double kCollinearTolerance = 1e-10;

double orientation(const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); }

int sign(double x) { return (x > 0.0) - (x < 0.0); }

/// For `p` collinear with a and b: true if `p` lies within the segment's box.
bool within_box(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

/// True if the closed segments [p1, p2] and [q1, q2] share a point.
bool segments_intersect(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const int d1 = sign(orientation(q1, q2, p1));
  const int d2 = sign(orientation(q1, q2, p2));
  const int d3 = sign(orientation(p1, p2, q1));
  const int d4 = sign(orientation(p1, p2, q2));
  if (d1 * d2 < 0 && d3 * d4 < 0) {
    return true;
  }
  return (d1 == 0 && within_box(q1, q2, p1)) || (d2 == 0 && within_box(q1, q2, p2)) ||
         (d3 == 0 && within_box(p1, p2, q1)) || (d4 == 0 && within_box(p1, p2, q2));
}

double bounding_extent(const std::vector<Vec2>& vertices) {
  Vec2 lo = vertices.front();
  Vec2 hi = vertices.front();
  for (const Vec2& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec2 size = hi - lo;
  return std::max(size.x(), size.y());
}

/// Sum of the unsigned areas of the triangles fanning out from vertex 0.
double spanned_area(const std::vector<Vec2>& vertices) {
  const Vec2& origin = vertices.front();
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    twice_area += std::abs(cross(vertices[i] - origin, vertices[i + 1] - origin));
  }
  return 0.5 * twice_area;
}

}  // namespace

std::string_view describe(PolygonDefect defect) {
  switch (defect) {
    case PolygonDefect::none:
      return "is a valid convex polygon";
    case PolygonDefect::too_few_vertices:
      return "must have at least 3 vertices";
    case PolygonDefect::non_finite:
      return "must have finite coordinates";
    case PolygonDefect::duplicate_vertex:
      return "must not repeat a vertex";
    case PolygonDefect::degenerate:
      return "must not be degenerate (zero area or collinear vertices)";
    case PolygonDefect::self_intersecting:
      return "must not intersect itself";
    case PolygonDefect::non_convex:
      return "must be convex";
  }
  return "has an unknown defect";
}

double signed_area(const std::vector<Vec2>& vertices) {
  if (vertices.size() < 3) {
    return 0.0;
  }
  // Relative to the first vertex, which keeps the sum well conditioned far
  // from the origin.
  const Vec2& origin = vertices.front();
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    twice_area += cross(vertices[i] - origin, vertices[i + 1] - origin);
  }
  return 0.5 * twice_area;
}

PolygonDefect check_convex_polygon(const std::vector<Vec2>& vertices) {
  const std::size_t n = vertices.size();
  if (n < 3) {
    return PolygonDefect::too_few_vertices;
  }
  for (const Vec2& v : vertices) {
    if (!v.allFinite()) {
      return PolygonDefect::non_finite;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (vertices[i] == vertices[(i + 1) % n]) {
      return PolygonDefect::duplicate_vertex;
    }
  }

  // Zero area: the vertices span (almost) no area. For a convex polygon the
  // fan measure below is its area; unlike the signed area it does not cancel
  // out for a self-intersecting one such as a symmetric bow tie.
  const double extent = bounding_extent(vertices);
  if (!(spanned_area(vertices) > kAreaTolerance * extent * extent)) {
    return PolygonDefect::degenerate;
  }
  std::vector<double> turns(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = vertices[(i + n - 1) % n];
    const Vec2& here = vertices[i];
    const Vec2& next = vertices[(i + 1) % n];
    const Vec2 e1 = here - prev;
    const Vec2 e2 = next - here;
    turns[i] = cross(e1, e2);
    if (!(std::abs(turns[i]) > kCollinearTolerance * e1.norm() * e2.norm())) {
      return PolygonDefect::degenerate;
    }
  }

  // Edge i runs from vertex i to vertex i + 1. Edges i and j are adjacent if
  // they share a vertex: j == i + 1, or i == 0 and j == n - 1.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) {
        continue;
      }
      if (segments_intersect(vertices[i], vertices[i + 1], vertices[j], vertices[(j + 1) % n])) {
        return PolygonDefect::self_intersecting;
      }
    }
  }

  // A simple polygon that always turns the same way is convex.
  const bool left = turns.front() > 0.0;
  for (const double turn : turns) {
    if ((turn > 0.0) != left) {
      return PolygonDefect::non_convex;
    }
  }
  return PolygonDefect::none;
}

std::vector<Vec2> to_counter_clockwise(std::vector<Vec2> vertices) {
  if (signed_area(vertices) < 0.0) {
    // Keep the first vertex first.
    std::reverse(vertices.begin() + 1, vertices.end());
  }
  return vertices;
}

}  // namespace terraclean::geometry
