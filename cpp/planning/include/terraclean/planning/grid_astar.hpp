#pragma once
/// A* on an 8-connected occupancy grid: the path search of Condition 3
/// (docs/model.md, "Conditions for pushing an object out"), usable on its own.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace terraclean::planning {

/// A read-only, row-major occupancy grid: cell (x, y) is an obstacle when
/// `blocked[y * width + x] != 0`. The view does not own the cells.
struct GridView {
  int width = 0;
  int height = 0;
  const std::uint8_t* blocked = nullptr;
};

/// A grid cell: column `x`, row `y`.
struct GridCell {
  int x = 0;
  int y = 0;
  friend bool operator==(const GridCell&, const GridCell&) = default;
};

/// How the search moves.
struct AstarOptions {
  /// Cost of a diagonal step, in straight steps, in [1, 2]. The default,
  /// sqrt(2), gives octile (Euclidean along the grid) lengths; 1 gives
  /// Chebyshev lengths (and the fastest search).
  double diagonal_cost = 1.4142135623730951;
  /// Stop after this many expansions and report no path (0: no limit). The
  /// goal is still found if it is the last cell expanded.
  std::size_t max_expansions = 0;
  /// The heuristic's weight w, in [1, 10]. 1 gives the cheapest path; above
  /// 1 the search is weighted A* (no cell is expanded twice): the path costs
  /// at most w times the cheapest, and far fewer cells are expanded where
  /// obstacles make detours. Above 1 the general search runs whatever the
  /// diagonal cost.
  double heuristic_weight = 1.0;
};

/// The result of one search.
struct GridPath {
  bool found = false;
  std::vector<GridCell> cells;  ///< From the start to the goal, both included; empty if not found.
  double cost = 0.0;            ///< Path cost in straight steps (straight + diagonal_cost * diagonal); 0 if not found.
  std::size_t expansions = 0;   ///< Cells taken off the open list (the goal included; stale entries not).
};

/// Reusable A* search. Diagonal steps may pass between two blocked
/// orthogonal neighbours, as in most grid planners. The heuristic is the
/// octile distance for `diagonal_cost` (consistent, so paths are optimal),
/// times `heuristic_weight`.
/// Ties in f are broken towards the larger g, then the smaller cell index
/// (row-major), so the same grid always gives the same path. Costs are
/// summed exactly, in whole units of 2^-16 straight steps (the diagonal cost
/// rounded to them), so that equal-cost paths tie exactly and the tie break
/// keeps the search narrow; g in that tie break is compared as a float. The
/// reported cost is exact for the path found. Buffers grow to the largest grid seen and are reused:
/// a search allocates nothing once they are big enough, and clears nothing
/// (but for a sweep of the per-cell marks once every 1023 searches with
/// diagonal cost 1). Grids have at most 2^32 - 1 cells. One instance must not
/// be used from two threads at once.
class GridAstar {
 public:
  /// Cheapest path from `start` to `goal`. Not found (with 0 expansions)
  /// when either cell is blocked or outside the grid, and not found when no
  /// free 8-connected path exists. Throws std::invalid_argument for a grid
  /// without cells or without `blocked`, one with more than 2^32 - 1 cells,
  /// or a diagonal cost outside [1, 2].
  GridPath find_path(const GridView& grid, GridCell start, GridCell goal, const AstarOptions& options = {});

  /// True if the most recent search closed `cell`. After a search that found
  /// no path (without an expansion limit) between two free cells inside the
  /// grid, these are exactly the free cells 8-connected to its start. A
  /// search that did not run (an end blocked or outside) closed none.
  bool reached(GridCell cell) const;

  /// A search with no buffers yet; the first find_path() makes them. A copy
  /// has buffers of its own, in the state of the original's; a moved-from
  /// search starts again with none.
  GridAstar();
  ~GridAstar();
  GridAstar(const GridAstar& other);
  GridAstar& operator=(const GridAstar& other);
  GridAstar(GridAstar&&) noexcept;
  GridAstar& operator=(GridAstar&&) noexcept;

 private:
  class Search;  // the open lists, marks and buffers: grid_astar.cpp
  std::unique_ptr<Search> search_;
};

}  // namespace terraclean::planning
