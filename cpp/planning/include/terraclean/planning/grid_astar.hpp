#pragma once
/// A* on an 8-connected occupancy grid: the path search of Condition 3
/// (docs/model.md, "Conditions for pushing an object out"), usable on its own.

#include <cstddef>
#include <cstdint>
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

 private:
  /// Two searches share the interface. Both keep, per cell, a mark whose
  /// tag tells whether the cell belongs to the current search: `tag` (seen,
  /// pushed: the rest of the mark is valid) or `tag + 1` (closed); any other
  /// tag means "not seen", so nothing is cleared between searches.
  ///  - General diagonal cost: a 4-ary heap, and per cell a 32-bit mark
  ///    (tag << 3 | step code) with g, the best known cost (16 bytes).
  ///  - Diagonal cost 1 (unit steps; grids up to 2^30 cells): a bucket
  ///    queue, one bucket per f value, and per cell a 16-bit mark
  ///    (tag << 5 | (f mod 4) << 3 | step code): every open f lies in
  ///    [f_min, f_min + 2], so f mod 4 gives an open cell's f (its g comes
  ///    with its open-list entry). The tag has 11 bits: the marks are
  ///    cleared once every 1023 searches.
  /// The step code is the step that led to the cell (see grid_astar.cpp).
  struct CellState {
    std::uint32_t mark = 0;
    double g = 0.0;
  };
  /// An entry of the general open list, ordered as the 128-bit number
  /// (f, tie) so that it compares without branches. Entries are never
  /// updated: a cell pushed again with a lower g leaves a stale entry behind,
  /// skipped when popped (the cell is closed by then).
  struct HeapEntry {
    std::uint64_t f = 0;    ///< Bits of f = g + h as a double (f >= 0, so they order like f).
    std::uint64_t tie = 0;  ///< (~bits of float(g)) << 32 | cell index: larger g, then smaller index first.
  };
  class HeapQueue;  // defined in grid_astar.cpp

  /// Both return whether they reached the goal; then `goal_g` is its g.
  bool search_general(const GridView& grid, std::uint32_t start, std::uint32_t goal, double diagonal, double weight,
                      std::size_t max_expansions, std::size_t& expansions, double& goal_g);
  bool search_unit(const GridView& grid, std::uint32_t start, std::uint32_t goal, std::size_t max_expansions,
                   std::size_t& expansions, double& goal_g);
  /// Step code of a cell reached by the most recent search.
  unsigned step_code(std::size_t index) const;

  std::vector<CellState> cells_;                 ///< General search, grown when first needed.
  std::vector<std::uint16_t> unit_marks_;        ///< Unit-step search, grown when first needed.
  std::vector<HeapEntry> heap_;                  ///< General open list, reused between searches.
  std::vector<HeapEntry> hot_;
  std::vector<unsigned long long> buckets_[3];   ///< Unit-step open list, reused between searches.
  std::vector<unsigned long long> sort_scratch_;
  std::uint32_t general_tag_ = 0;  ///< Even, below 2^29; 0 only before the first general search.
  std::uint32_t unit_tag_ = 0;     ///< Even, below 2^11; 0 only before the first unit-step search.
  bool last_unit_ = false;         ///< Which search ran most recently.
  int width_ = 0;                  ///< Grid of the most recent search (0 when it did not run).
  int height_ = 0;
};

}  // namespace terraclean::planning
