#pragma once
/// The robot's configuration space on a grid, for A*: a cell is free when the
/// robot's circumscribed circle, centred anywhere within half a cell diagonal
/// of the cell's centre, stays inside the territory and clear of every
/// remaining object. So a straight step between two free neighbours is
/// collision-free in exact geometry, however coarse the grid.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/types.hpp"
#include "terraclean/planning/grid_astar.hpp"

namespace terraclean::planning {

using geometry::Disc;
using geometry::Vec2;

class OccupancyGrid {
 public:
  /// Covers the territory's bounding box with square cells of `resolution`
  /// [m], for a robot whose circumscribed radius is `body_radius` [m]. No
  /// obstacles yet. Reuses the buffers of the previous reset.
  void reset(const geometry::ConvexRegion& territory, double body_radius, double resolution);

  /// Marks the cells an object blocks (its circle inflated by the
  /// clearance). Appends the cells that were free and now are blocked to
  /// `newly_blocked`, if given (row-major indices).
  void add_obstacle(const Disc& object, std::vector<std::size_t>* newly_blocked = nullptr);
  /// Undoes add_obstacle() for the same disc. Appends the cells that are now
  /// free to `freed`, if given.
  void remove_obstacle(const Disc& object, std::vector<std::size_t>* freed = nullptr);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  /// Inflation radius [m]: the body radius plus half a cell diagonal.
  double clearance() const { return clearance_; }
  GridView view() const { return {width_, height_, blocked_.data()}; }

  /// The cell containing `p`, or nullopt if `p` lies off the grid.
  std::optional<GridCell> cell_of(const Vec2& p) const;
  /// Centre of a cell [m].
  Vec2 center_of(GridCell cell) const;
  bool on_grid(GridCell cell) const { return cell.x >= 0 && cell.y >= 0 && cell.x < width_ && cell.y < height_; }
  bool free(GridCell cell) const { return on_grid(cell) && blocked_[index(cell)] == 0; }

 private:
  std::size_t index(GridCell cell) const {
    return static_cast<std::size_t>(cell.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(cell.x);
  }
  template <typename Visit>
  void for_each_covered(const Disc& object, const Visit& visit);
  /// Where the row at `y` [m] lies at least the clearance inside, roughly
  /// (the x interval [m]), or nullopt where it does not.
  std::optional<std::pair<double, double>> inside_run(const geometry::ConvexRegion& territory, double y) const;
  void refresh(std::size_t i) { blocked_[i] = static_cast<std::uint8_t>(outside_[i] != 0 || cover_[i] != 0); }

  Vec2 origin_{0.0, 0.0};  // lower-left corner of cell (0, 0)
  double resolution_ = 0.01;
  double clearance_ = 0.0;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> outside_;  // the body would leave the territory
  std::vector<std::uint16_t> cover_;   // how many objects block the cell
  std::vector<std::uint8_t> blocked_;  // outside_ or cover_ > 0
};

}  // namespace terraclean::planning
