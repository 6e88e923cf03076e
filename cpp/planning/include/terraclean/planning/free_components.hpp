#pragma once
/// Which free cells of an occupancy grid are connected to which: the answer
/// to "can the robot get there at all?" (Condition 3) without a search.
///
/// Cells are 8-connected, exactly as GridAstar moves (a diagonal step may pass
/// between two blocked orthogonal neighbours), so two free cells have the
/// same component exactly when A* finds a path between them. The labels are
/// made by one flood of the grid, then kept up to date as obstacles leave
/// (freed cells join their neighbours' components, which merge). An
/// obstacle added can split a component; the labels then still join what is
/// connected but may also join what no longer is, until the next flood.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "terraclean/planning/grid_astar.hpp"

namespace terraclean::planning {

class FreeComponents {
 public:
  /// Labels every free cell of `grid` (one pass over its rows, O(cells)).
  void build(const GridView& grid);

  /// Tells the labels that the cells `freed` (row-major indices, each once)
  /// of `grid` have just become free: each joins the components of its free
  /// neighbours, merging them. O(freed cells). Nothing before build().
  void cells_freed(const GridView& grid, std::span<const std::size_t> freed);

  /// Tells the labels that the cells `blocked` of the grid have just become
  /// blocked: they lose their labels, and the labels may now join cells that
  /// are no longer connected (exact() turns false).
  void cells_blocked(std::span<const std::size_t> blocked);

  /// True while the labels join exactly the connected cells; false after
  /// cells_blocked() until the next build().
  bool exact() const { return exact_; }
  /// True once build() has run.
  bool built() const { return !labels_.empty(); }

  /// False if `a` and `b` are certainly not connected (one of them blocked,
  /// or in different components). True if they are connected, or, when not
  /// exact() or before build(), may be.
  bool may_connect(const GridView& grid, GridCell a, GridCell b);

  /// The number of free cells in the component of `cell` (0 if blocked), as
  /// the labels have it.
  std::size_t component_size(const GridView& grid, GridCell cell);

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::uint32_t find(std::uint32_t label);
  std::uint32_t new_label();
  void unite(std::uint32_t a, std::uint32_t b);
  std::uint32_t label_of(const GridView& grid, GridCell cell);

  std::vector<std::uint32_t> labels_;  // per cell: its label, or kNone
  std::vector<std::uint32_t> parent_;  // union-find over labels
  std::vector<std::size_t> size_;      // free cells per root label
  bool exact_ = true;
};

}  // namespace terraclean::planning
