#include "terraclean/planning/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <stdexcept>
#include <string>

namespace terraclean::planning {

namespace {

/// Cells beyond this count are refused: a 4096 x 4096 grid is 16.8 M cells.
constexpr double kMaxCells = 4096.0 * 4096.0;
/// Extra inflation [m] against rounding in the exact re-check.
constexpr double kInflationMargin = 1e-9;

}  // namespace

void OccupancyGrid::reset(const geometry::ConvexRegion& territory, double body_radius, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("grid resolution must be a finite number > 0, got " + std::to_string(resolution));
  }
  const geometry::Bounds bounds = territory.bounds();
  const Vec2 size = bounds.max - bounds.min;
  const double columns = std::ceil(size.x() / resolution);
  const double rows = std::ceil(size.y() / resolution);
  if (columns * rows > kMaxCells) {
    char cells[64];
    std::snprintf(cells, sizeof cells, "%.0f x %.0f", columns, rows);
    throw std::invalid_argument("grid resolution " + std::to_string(resolution) + " m gives " + cells +
                                " cells for this territory; the limit is 4096 x 4096, so use a coarser grid");
  }
  width_ = std::max(1, static_cast<int>(columns));
  height_ = std::max(1, static_cast<int>(rows));
  resolution_ = resolution;
  origin_ = bounds.min;
  clearance_ = body_radius + resolution * std::sqrt(0.5) + kInflationMargin;

  const std::size_t cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  outside_.assign(cells, 1);
  cover_.assign(cells, 0);
  // A row's cells whose centres lie at least the clearance inside form one
  // run (the territory shrunk by the clearance is convex). Found on the
  // shrunk region's outline, the run's ends are then settled by the exact
  // test, cell by cell, so that the grid is what testing every cell gives.
  const auto outside = [&](int x, int y) { return territory.signed_distance(center_of({x, y})) > -clearance_; };
  for (int y = 0; y < height_; ++y) {
    const auto run = inside_run(territory, center_of({0, y}).y());
    if (!run) {
      continue;
    }
    const double first = std::ceil((run->first - origin_.x()) / resolution_ - 0.5);
    const double last = std::floor((run->second - origin_.x()) / resolution_ - 0.5);
    int low = static_cast<int>(std::clamp(first, 0.0, static_cast<double>(width_)));
    int high = static_cast<int>(std::clamp(last, -1.0, static_cast<double>(width_ - 1)));
    // Settle the ends exactly: grow while the neighbour is inside, shrink
    // while the end is outside.
    while (low > 0 && !outside(low - 1, y)) --low;
    while (low <= high && outside(low, y)) ++low;
    while (high + 1 < width_ && !outside(high + 1, y)) ++high;
    while (high >= low && outside(high, y)) --high;
    for (int x = low; x <= high; ++x) {
      outside_[index({x, y})] = 0;
    }
  }
  blocked_.assign(outside_.begin(), outside_.end());
}

std::optional<std::pair<double, double>> OccupancyGrid::inside_run(const geometry::ConvexRegion& territory,
                                                                   double y) const {
  // The x interval [m] of the horizontal line at `y` where the territory,
  // shrunk by the clearance, lies; widened a little, as the ends are
  // settled exactly afterwards.
  constexpr double kSlack = 1e-9;
  if (territory.is_circle()) {
    const double reach = territory.radius() - clearance_;
    const double dy = y - territory.center().y();
    if (reach < 0.0 || std::abs(dy) > reach) {
      return std::nullopt;
    }
    const double half = std::sqrt(reach * reach - dy * dy);
    return std::pair{territory.center().x() - half - kSlack, territory.center().x() + half + kSlack};
  }
  // Inside a convex polygon, the distance to the boundary is the least
  // distance to an edge's line: intersect the half-planes moved in by the
  // clearance.
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  const auto& vertices = territory.vertices();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec2& a = vertices[i];
    const Vec2 edge = vertices[(i + 1) % vertices.size()] - a;
    const Vec2 inward = Vec2(-edge.y(), edge.x()).normalized();  // counter-clockwise polygon
    // inward . (p - a) >= clearance, with p = (x, y).
    const double rest = clearance_ - inward.y() * (y - a.y()) + inward.x() * a.x();
    if (inward.x() > 1e-15) {
      low = std::max(low, rest / inward.x());
    } else if (inward.x() < -1e-15) {
      high = std::min(high, rest / inward.x());
    } else if (rest - inward.x() * a.x() > kSlack) {
      return std::nullopt;  // beyond a horizontal edge, clearly
    }
  }
  if (!(low <= high)) {
    return std::nullopt;
  }
  return std::pair{low - kSlack, high + kSlack};
}

template <typename Visit>
void OccupancyGrid::for_each_covered(const Disc& object, const Visit& visit) {
  const double reach = object.radius + clearance_;
  const auto low = [&](double v, double o) { return static_cast<int>(std::floor((v - reach - o) / resolution_)); };
  const int x0 = std::max(0, low(object.center.x(), origin_.x()));
  const int y0 = std::max(0, low(object.center.y(), origin_.y()));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::floor((object.center.x() + reach - origin_.x()) / resolution_)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::floor((object.center.y() + reach - origin_.y()) / resolution_)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if ((center_of({x, y}) - object.center).squaredNorm() < reach * reach) {
        visit(index({x, y}));
      }
    }
  }
}

void OccupancyGrid::add_obstacle(const Disc& object, std::vector<std::size_t>* newly_blocked) {
  for_each_covered(object, [&](std::size_t i) {
    const bool was_free = blocked_[i] == 0;
    if (cover_[i] < std::numeric_limits<std::uint16_t>::max()) {
      ++cover_[i];
    }
    refresh(i);
    if (newly_blocked != nullptr && was_free && blocked_[i] != 0) {
      newly_blocked->push_back(i);
    }
  });
}

void OccupancyGrid::remove_obstacle(const Disc& object, std::vector<std::size_t>* freed) {
  for_each_covered(object, [&](std::size_t i) {
    const bool was_blocked = blocked_[i] != 0;
    if (cover_[i] > 0) {
      --cover_[i];
    }
    refresh(i);
    if (freed != nullptr && was_blocked && blocked_[i] == 0) {
      freed->push_back(i);
    }
  });
}

std::optional<GridCell> OccupancyGrid::cell_of(const Vec2& p) const {
  const double x = std::floor((p.x() - origin_.x()) / resolution_);
  const double y = std::floor((p.y() - origin_.y()) / resolution_);
  if (!(x >= 0.0 && y >= 0.0 && x < width_ && y < height_)) {
    return std::nullopt;
  }
  return GridCell{static_cast<int>(x), static_cast<int>(y)};
}

Vec2 OccupancyGrid::center_of(GridCell cell) const {
  return origin_ + Vec2((cell.x + 0.5) * resolution_, (cell.y + 0.5) * resolution_);
}

}  // namespace terraclean::planning
