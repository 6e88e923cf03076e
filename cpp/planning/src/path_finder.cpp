#include "terraclean/planning/path_finder.hpp"

#include <algorithm>
#include <cmath>

#include "terraclean/geometry/sweep.hpp"

namespace terraclean::planning {

namespace {

/// How many cells around a point are tried to join it to the grid.
constexpr int kConnectRadius = 2;

}  // namespace

void PathFinder::reset(const geometry::ConvexRegion& territory, double body_radius, double resolution) {
  territory_ = &territory;
  body_radius_ = body_radius;
  resolution_ = resolution;
  grid_ready_ = false;
  exhausted_start_.reset();
  expansions_ = 0;
  searches_ = 0;
}

void PathFinder::object_removed(const Disc& object) {
  if (grid_ready_) {
    grid_.remove_obstacle(object);
  }
  exhausted_start_.reset();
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
  if (!grid_ready_) {
    grid_.reset(*territory_, body_radius_, resolution_);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (objects.alive(i)) {
        grid_.add_obstacle(objects.disc(i));
      }
    }
    grid_ready_ = true;
    exhausted_start_.reset();
  }
  const auto start = connect(from, objects, true);
  const auto goal = connect(to, objects, false);
  if (!start || !goal) {
    return std::nullopt;
  }
  if (exhausted_start_ && *exhausted_start_ == *start && !astar_.reached(*goal)) {
    return std::nullopt;  // the goal lies outside the start's component, known from a failed search
  }
  const GridPath cells = astar_.find_path(grid_.view(), *start, *goal);
  expansions_ += cells.expansions;
  ++searches_;
  if (!cells.found) {
    exhausted_start_ = *start;
    return std::nullopt;
  }
  exhausted_start_.reset();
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

}  // namespace terraclean::planning
