#pragma once
/// Condition 3 (docs/model.md): a path that takes the robot to the start
/// place. The straight line when it is clear; otherwise A* on an occupancy
/// grid, smoothed by line of sight. Every segment returned is checked in
/// exact geometry: the robot's circumscribed circle, swept along it, stays
/// inside the territory and meets no remaining object.
///
/// The grid is kept between searches, and between resets for the same
/// territory, robot and cell size: only the cells of objects that left,
/// moved or arrived change, so a search costs what its path costs, not what
/// the territory's area costs. The grid's connected components answer "no
/// path" without a search.

#include <cstddef>
#include <optional>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/planning/free_components.hpp"
#include "terraclean/planning/grid_astar.hpp"
#include "terraclean/planning/object_index.hpp"
#include "terraclean/planning/occupancy_grid.hpp"

namespace terraclean::planning {

class PathFinder {
 public:
  /// Prepares for a territory and a robot of circumscribed radius
  /// `body_radius` [m], with A* cells of `resolution` [m]. A grid kept from
  /// the same territory, radius and resolution is reused: on the next search
  /// it is brought up to date with the objects alive then. `territory` must
  /// outlive the finder's use of it.
  /// A* runs with `astar_weight` (AstarOptions::heuristic_weight).
  void reset(const geometry::ConvexRegion& territory, double body_radius, double resolution,
             double astar_weight = 1.0);

  /// Tell the finder that `object` left the territory (was removed from the
  /// index), so that the grid frees its cells.
  void object_removed(const Disc& object);

  /// Tell the finder that an object moved from `from` to `to` (the index
  /// already has it at `to`).
  void object_moved(const Disc& from, const Disc& to);

  /// A path from `from` to `to` [m] that avoids every alive object of
  /// `objects`, or nullopt if none is found. The first point is `from`, the
  /// last `to`; a robot already at `to` gets {from, to}.
  std::optional<std::vector<Vec2>> find(const Vec2& from, const Vec2& to, ObjectIndex& objects);

  /// True if find(from, to, objects) would find a path, answered from the
  /// straight line or the grid's components, without building the path.
  bool reachable(const Vec2& from, const Vec2& to, ObjectIndex& objects);

  /// True if the robot's circle swept from `a` to `b` stays inside the
  /// territory and meets no alive object (exact geometry).
  bool segment_clear(const Vec2& a, const Vec2& b, ObjectIndex& objects) const;

  /// How many free grid cells the robot at `from` can reach (0 where it
  /// cannot join the grid) [cells]: a measure of the room it has.
  std::size_t reachable_cells(const Vec2& from, ObjectIndex& objects);

  /// A* cells expanded since reset().
  std::size_t expansions() const { return expansions_; }
  /// A* searches run since reset().
  std::size_t searches() const { return searches_; }

 private:
  std::optional<GridCell> connect(const Vec2& point, ObjectIndex& objects, bool leaving) const;
  std::vector<Vec2> smooth(const std::vector<Vec2>& waypoints, ObjectIndex& objects) const;
  /// Builds the grid, or brings it up to date with `objects`' alive discs.
  void prepare(ObjectIndex& objects);
  void add(const Disc& object);
  void remove(const Disc& object);
  /// The components, built or rebuilt where they may be inexact.
  FreeComponents& exact_components();

  const geometry::ConvexRegion* territory_ = nullptr;
  std::optional<geometry::ConvexRegion> grid_territory_;  // what the grid was built for
  double body_radius_ = 0.0;
  double resolution_ = 0.01;
  OccupancyGrid grid_;
  bool grid_ready_ = false;
  bool needs_sync_ = false;    // objects may differ from marked_
  std::vector<Disc> marked_;   // the discs the grid holds
  FreeComponents components_;
  std::vector<std::size_t> changed_;  // scratch: cells freed or blocked
  GridAstar astar_;
  AstarOptions astar_options_;
  std::size_t expansions_ = 0;
  std::size_t searches_ = 0;
};

}  // namespace terraclean::planning
