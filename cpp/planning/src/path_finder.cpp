#include "terraclean/planning/path_finder.hpp"

#include <algorithm>
#include <cmath>

#include "terraclean/geometry/sweep.hpp"

namespace terraclean::planning {

namespace {

/// How many cells around a point are tried to join it to the grid.
constexpr int kConnectRadius = 2;

bool same_disc(const Disc& a, const Disc& b) { return a.center == b.center && a.radius == b.radius; }

/// Orders discs by centre, then radius, bit for bit, for the grid's diff.
bool disc_before(const Disc& a, const Disc& b) {
  if (a.center.x() != b.center.x()) return a.center.x() < b.center.x();
  if (a.center.y() != b.center.y()) return a.center.y() < b.center.y();
  return a.radius < b.radius;
}

}  // namespace

void PathFinder::reset(const geometry::ConvexRegion& territory, double body_radius, double resolution,
                       double astar_weight) {
  territory_ = &territory;
  astar_options_.heuristic_weight = astar_weight;
  const bool same_grid = grid_ready_ && grid_territory_ && *grid_territory_ == territory &&
                         body_radius_ == body_radius && resolution_ == resolution;
  if (!same_grid) {
    grid_ready_ = false;
    grid_territory_.reset();
    marked_.clear();
  }
  body_radius_ = body_radius;
  resolution_ = resolution;
  needs_sync_ = true;
  expansions_ = 0;
  searches_ = 0;
}

void PathFinder::add(const Disc& object) {
  changed_.clear();
  grid_.add_obstacle(object, &changed_);
  components_.cells_blocked(changed_);
}

void PathFinder::remove(const Disc& object) {
  changed_.clear();
  grid_.remove_obstacle(object, &changed_);
  components_.cells_freed(grid_.view(), changed_);
}

void PathFinder::object_removed(const Disc& object) {
  if (!grid_ready_ || needs_sync_) {
    return;  // the next search brings the grid up to date
  }
  const auto it = std::find_if(marked_.begin(), marked_.end(), [&](const Disc& d) { return same_disc(d, object); });
  if (it != marked_.end()) {
    remove(object);
    marked_.erase(it);
  }
}

void PathFinder::object_moved(const Disc& from, const Disc& to) {
  if (!grid_ready_ || needs_sync_) {
    return;
  }
  const auto it = std::find_if(marked_.begin(), marked_.end(), [&](const Disc& d) { return same_disc(d, from); });
  if (it != marked_.end()) {
    remove(from);
    *it = to;
    add(to);
  }
}

void PathFinder::prepare(ObjectIndex& objects) {
  if (grid_ready_ && !needs_sync_) {
    return;
  }
  std::vector<Disc> alive;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects.alive(i)) {
      alive.push_back(objects.disc(i));
    }
  }
  needs_sync_ = false;
  if (!grid_ready_) {
    grid_.reset(*territory_, body_radius_, resolution_);
    for (const Disc& disc : alive) {
      grid_.add_obstacle(disc);
    }
    grid_ready_ = true;
    grid_territory_ = *territory_;
    marked_ = std::move(alive);
    components_ = {};  // built when a search first needs them
    return;
  }
  // Only the discs that differ from what the grid holds change its cells.
  std::sort(alive.begin(), alive.end(), disc_before);
  std::sort(marked_.begin(), marked_.end(), disc_before);
  std::size_t a = 0;
  std::size_t m = 0;
  while (a < alive.size() || m < marked_.size()) {
    if (m < marked_.size() && a < alive.size() && same_disc(marked_[m], alive[a])) {
      ++a;
      ++m;
    } else if (m < marked_.size() && (a == alive.size() || disc_before(marked_[m], alive[a]))) {
      remove(marked_[m++]);
    } else {
      add(alive[a++]);
    }
  }
  marked_ = std::move(alive);
  if (!components_.exact()) {
    // Labelled afresh when next needed, as for a new grid: a kept grid then
    // answers exactly as a new one would.
    components_ = {};
  }
}

FreeComponents& PathFinder::exact_components() {
  if (!components_.built() || !components_.exact()) {
    components_.build(grid_.view());
  }
  return components_;
}

bool PathFinder::segment_clear(const Vec2& a, const Vec2& b, ObjectIndex& objects) const {
  return geometry::swept_disc_inside(*territory_, a, b, body_radius_) &&
         !objects.sweep_meets(a, b, body_radius_).has_value();
}

std::optional<GridCell> PathFinder::connect(const Vec2& point, ObjectIndex& objects, bool leaving) const {
  const auto home = grid_.cell_of(point);
  if (!home) {
    return std::nullopt;
  }
  // Free cells near the point, nearest first (ties by row, then column).
  std::vector<std::pair<double, GridCell>> nearby;
  for (int dy = -kConnectRadius; dy <= kConnectRadius; ++dy) {
    for (int dx = -kConnectRadius; dx <= kConnectRadius; ++dx) {
      const GridCell cell{home->x + dx, home->y + dy};
      if (grid_.free(cell)) {
        nearby.emplace_back((grid_.center_of(cell) - point).squaredNorm(), cell);
      }
    }
  }
  std::stable_sort(nearby.begin(), nearby.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, cell] : nearby) {
    const Vec2 centre = grid_.center_of(cell);
    if (leaving ? segment_clear(point, centre, objects) : segment_clear(centre, point, objects)) {
      return cell;
    }
  }
  return std::nullopt;
}

std::vector<Vec2> PathFinder::smooth(const std::vector<Vec2>& waypoints, ObjectIndex& objects) const {
  // Greedy line of sight: from each kept point, skip ahead while the direct
  // segment is clear in exact geometry.
  std::vector<Vec2> kept{waypoints.front()};
  std::size_t anchor = 0;
  for (std::size_t next = 2; next < waypoints.size(); ++next) {
    if (!segment_clear(waypoints[anchor], waypoints[next], objects)) {
      anchor = next - 1;
      kept.push_back(waypoints[anchor]);
    }
  }
  kept.push_back(waypoints.back());
  return kept;
}

std::optional<std::vector<Vec2>> PathFinder::find(const Vec2& from, const Vec2& to, ObjectIndex& objects) {
  if (segment_clear(from, to, objects)) {
    return std::vector<Vec2>{from, to};
  }
  if (!segment_clear(from, from, objects) || !segment_clear(to, to, objects)) {
    return std::nullopt;  // an end point itself is not a place the robot can be
  }
  prepare(objects);
  const auto start = connect(from, objects, true);
  const auto goal = connect(to, objects, false);
  if (!start || !goal) {
    return std::nullopt;
  }
  if (!components_.built()) {
    components_.build(grid_.view());
  }
  if (!components_.may_connect(grid_.view(), *start, *goal)) {
    return std::nullopt;  // the goal lies outside the start's component
  }
  const GridPath cells = astar_.find_path(grid_.view(), *start, *goal, astar_options_);
  expansions_ += cells.expansions;
  ++searches_;
  if (!cells.found) {
    components_.build(grid_.view());  // they joined what is no longer connected
    return std::nullopt;
  }
  std::vector<Vec2> waypoints{from};
  for (const GridCell& cell : cells.cells) {
    waypoints.push_back(grid_.center_of(cell));
  }
  waypoints.push_back(to);
  std::vector<Vec2> path = smooth(waypoints, objects);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!segment_clear(path[i], path[i + 1], objects)) {
      return std::nullopt;  // cannot happen with the inflated grid; never emit an unchecked path
    }
  }
  return path;
}

bool PathFinder::reachable(const Vec2& from, const Vec2& to, ObjectIndex& objects) {
  if (segment_clear(from, to, objects)) {
    return true;
  }
  if (!segment_clear(from, from, objects) || !segment_clear(to, to, objects)) {
    return false;
  }
  prepare(objects);
  const auto start = connect(from, objects, true);
  const auto goal = connect(to, objects, false);
  return start && goal && exact_components().may_connect(grid_.view(), *start, *goal);
}

std::size_t PathFinder::reachable_cells(const Vec2& from, ObjectIndex& objects) {
  if (!segment_clear(from, from, objects)) {
    return 0;
  }
  prepare(objects);
  const auto start = connect(from, objects, true);
  return start ? exact_components().component_size(grid_.view(), *start) : 0;
}

}  // namespace terraclean::planning
