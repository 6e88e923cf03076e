#pragma once
/// A convex region of the plane, a disc or a convex polygon: the territory A
/// of the territory-cleaning model (docs/model.md, "The task").

#include <optional>
#include <vector>

#include "terraclean/geometry/types.hpp"

namespace terraclean::geometry {

/// Where a ray leaves a region.
struct RayExit {
  Vec2 point;       ///< Exit point on the boundary [m].
  double distance;  ///< Distance from the ray origin to `point` [m], >= 0.
};

/// Axis-aligned bounding box.
struct Bounds {
  Vec2 min;  ///< Lower-left corner [m].
  Vec2 max;  ///< Upper-right corner [m].
};

/// A closed convex region: a disc or a strictly convex polygon with its
/// vertices in counter-clockwise order. Immutable once built.
class ConvexRegion {
 public:
  /// A disc of `radius` [m] > 0 around `center` [m].
  static ConvexRegion circle(const Vec2& center, double radius);

  /// A convex polygon, in either orientation; stored counter-clockwise.
  /// Throws std::invalid_argument unless check_convex_polygon() is none.
  static ConvexRegion polygon(std::vector<Vec2> vertices);

  /// An axis-aligned square of side `side` [m] centred on `center`.
  static ConvexRegion square(const Vec2& center, double side);

  /// True if both are the same region: the same kind, centre, radius and
  /// vertices, bit for bit.
  bool operator==(const ConvexRegion& other) const;

  bool is_circle() const { return is_circle_; }
  /// Circle centre [m]; for a polygon, the vertex centroid.
  const Vec2& center() const { return center_; }
  /// Circle radius [m]; 0 for a polygon.
  double radius() const { return radius_; }
  /// Polygon vertices, counter-clockwise [m]; empty for a circle.
  const std::vector<Vec2>& vertices() const { return vertices_; }

  /// Area [m^2].
  double area() const;
  /// Bounding box [m].
  Bounds bounds() const;
  /// The diameter of the bounding box's larger side [m]: the "scale".
  double extent() const;

  /// True if `p` lies in the closed region.
  bool contains(const Vec2& p) const;

  /// Signed distance from `p` to the boundary [m]: negative inside, zero on
  /// the boundary, positive outside (then it is the distance to the region).
  double signed_distance(const Vec2& p) const;

  /// The boundary point nearest to `p` [m]. For a circle's centre, where
  /// every boundary point is nearest, the point in direction +x.
  Vec2 nearest_boundary_point(const Vec2& p) const;

  /// Where the ray from `origin` along `direction` (any non-zero length)
  /// leaves the region. nullopt if the ray never meets the closed region.
  /// For an origin inside, the exit is the unique boundary crossing; for an
  /// origin outside, the far crossing.
  std::optional<RayExit> ray_exit(const Vec2& origin, const Vec2& direction) const;

  /// True if the whole closed disc lies in the region.
  bool contains_disc(const Disc& disc) const;

  /// True if the disc and the region share no interior point: the disc lies
  /// fully outside (touching the boundary counts as outside).
  bool disc_outside(const Disc& disc) const;

 private:
  ConvexRegion() = default;

  bool is_circle_ = false;
  Vec2 center_{0.0, 0.0};
  double radius_ = 0.0;
  std::vector<Vec2> vertices_;
};

}  // namespace terraclean::geometry
