#pragma once
/// Corridors and start places (docs/model.md, Definitions 3, 4 and 6).

#include <optional>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/geometry/types.hpp"

namespace terraclean::planning {

using geometry::Disc;
using geometry::Vec2;

/// Corridor T of an object: the rectangle from its centre towards a point of
/// the territory's boundary (docs/model.md, Definition 3).
struct Corridor {
  Vec2 origin{0.0, 0.0};     ///< The object's centre c [m].
  double heading = 0.0;      ///< Push heading [rad], in (-pi, pi].
  Vec2 direction{1.0, 0.0};  ///< Unit push direction u.
  double length = 0.0;       ///< l: from c to the boundary along u [m].
  double width = 0.0;        ///< w = max(2 r, 2 R_MR) [m].

  /// The boundary point where the axis leaves the territory [m].
  Vec2 end() const { return origin + direction * length; }
  /// The corridor as a rectangle.
  geometry::OrientedRect rectangle() const;
};

/// w = max(w_O, w_MR) = max(2 r, 2 R_MR) [m].
double corridor_width(double object_radius, double maneuver_radius);

/// The corridor of `object` along `heading` [rad]. For a centre already
/// beyond the boundary (an object astride the line), a corridor of length 0
/// for headings that lead on away from the territory; nullopt for the
/// others, and for an object fully outside.
std::optional<Corridor> corridor_along(const geometry::ConvexRegion& territory, const Disc& object, double heading,
                                       double maneuver_radius);

/// Heading [rad] of the minimal corridor T_min: towards the boundary point
/// nearest to `center` (docs/model.md, Definition 4); for a centre beyond
/// the boundary, straight on away from that point. Where several boundary
/// points are nearest (a circle's centre), the one that
/// ConvexRegion::nearest_boundary_point picks.
double minimal_corridor_heading(const geometry::ConvexRegion& territory, const Vec2& center);

/// Start place S = c - u (r + R_MR): on the axis behind the object, where
/// F_MR touches it (docs/model.md, Definition 6) [m].
Vec2 start_place(const Disc& object, const Vec2& direction, double maneuver_radius);

/// `angle` [rad] wrapped to (-pi, pi].
double wrap_angle(double angle);

/// Rotations [rad] of the rotating corridor search (Algorithm 3, step 6)
/// around the minimal corridor, in the order tried: 0, +step, -step,
/// +2 step, ... up to half a turn, which is tried once. `step` in (0, pi].
std::vector<double> rotation_order(double step);

}  // namespace terraclean::planning
