#include "terraclean/planning/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
    throw std::invalid_argument("grid resolution " + std::to_string(resolution) + " m gives " +
                                std::to_string(static_cast<long long>(columns)) + " x " +
                                std::to_string(static_cast<long long>(rows)) +
                                " cells for this territory; the limit is 4096 x 4096, so use a coarser grid");
  }
  width_ = std::max(1, static_cast<int>(columns));
  height_ = std::max(1, static_cast<int>(rows));
  resolution_ = resolution;
  origin_ = bounds.min;
  clearance_ = body_radius + resolution * std::sqrt(0.5) + kInflationMargin;

  const std::size_t cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  outside_.assign(cells, 0);
  cover_.assign(cells, 0);
  blocked_.assign(cells, 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = index({x, y});
      outside_[i] = static_cast<std::uint8_t>(territory.signed_distance(center_of({x, y})) > -clearance_);
      refresh(i);
    }
  }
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

void OccupancyGrid::add_obstacle(const Disc& object) {
  for_each_covered(object, [&](std::size_t i) {
    if (cover_[i] < std::numeric_limits<std::uint16_t>::max()) {
      ++cover_[i];
    }
    refresh(i);
  });
}

void OccupancyGrid::remove_obstacle(const Disc& object) {
  for_each_covered(object, [&](std::size_t i) {
    if (cover_[i] > 0) {
      --cover_[i];
    }
    refresh(i);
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
