#pragma once
/// Condition 3 (PAPER.md): a path that takes the robot to the start place.
/// The straight line when it is clear; otherwise A* on an occupancy grid,
/// smoothed by line of sight. Every segment returned is checked in exact
/// geometry: the robot's circumscribed circle, swept along it, stays inside
/// the territory and meets no remaining object.

#include <cstddef>
#include <optional>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/planning/grid_astar.hpp"
#include "terraclean/planning/object_index.hpp"
#include "terraclean/planning/occupancy_grid.hpp"

namespace terraclean::planning {

class PathFinder {
 public:
  /// Prepares for a territory and a robot of circumscribed radius
  /// `body_radius` [m], with A* cells of `resolution` [m]. The grid is built
  /// on the first search that needs it, from the objects alive then.
  void reset(const geometry::ConvexRegion& territory, double body_radius, double resolution);

  /// Tell the finder that `object` left the territory (was removed from the
  /// index), so that the grid frees its cells.
  void object_removed(const Disc& object);

  /// A path from `from` to `to` [m] that avoids every alive object of
  /// `objects`, or nullopt if none is found. The first point is `from`, the
  /// last `to`; a robot already at `to` gets {from, to}.
  std::optional<std::vector<Vec2>> find(const Vec2& from, const Vec2& to, ObjectIndex& objects);

  /// True if the robot's circle swept from `a` to `b` stays inside the
  /// territory and meets no alive object (exact geometry).
  bool segment_clear(const Vec2& a, const Vec2& b, ObjectIndex& objects) const;

  /// A* cells expanded since reset().
  std::size_t expansions() const { return expansions_; }
  /// A* searches run since reset().
  std::size_t searches() const { return searches_; }

 private:
  std::optional<GridCell> connect(const Vec2& point, ObjectIndex& objects, bool leaving) const;
  std::vector<Vec2> smooth(const std::vector<Vec2>& waypoints, ObjectIndex& objects) const;

  const geometry::ConvexRegion* territory_ = nullptr;
  double body_radius_ = 0.0;
  double resolution_ = 0.01;
  OccupancyGrid grid_;
  bool grid_ready_ = false;
  GridAstar astar_;
  // After a search from this cell found nothing, astar_.reached() is its
  // whole component until the grid or the start changes.
  std::optional<GridCell> exhausted_start_;
  std::size_t expansions_ = 0;
  std::size_t searches_ = 0;
};

}  // namespace terraclean::planning
