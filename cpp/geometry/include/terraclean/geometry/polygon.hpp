#pragma once
/// Polygon checks: vertex count, degeneracy, self-intersection, convexity,
/// orientation and area.

#include <string_view>
#include <vector>

#include "terraclean/geometry/types.hpp"

namespace terraclean::geometry {

/// What is wrong with a polygon, if anything.
enum class PolygonDefect {
  none,               ///< A valid convex polygon.
  too_few_vertices,   ///< Fewer than 3 vertices.
  non_finite,         ///< A coordinate is NaN or infinite.
  duplicate_vertex,   ///< Two consecutive vertices coincide.
  degenerate,         ///< Zero area, or three consecutive vertices collinear.
  self_intersecting,  ///< Two non-adjacent edges cross or touch.
  non_convex,         ///< Simple, but turns both left and right.
};

/// Human-readable rule for a defect, e.g. "must be convex".
std::string_view describe(PolygonDefect defect);

/// Signed area [m^2]: positive for counter-clockwise vertex order.
double signed_area(const std::vector<Vec2>& vertices);

/// Classifies `vertices` (either orientation). Collinear consecutive vertices
/// count as degenerate: a convex polygon here is strictly convex.
PolygonDefect check_convex_polygon(const std::vector<Vec2>& vertices);

/// The same polygon in counter-clockwise order (reversed if clockwise).
std::vector<Vec2> to_counter_clockwise(std::vector<Vec2> vertices);

}  // namespace terraclean::geometry
