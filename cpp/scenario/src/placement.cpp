#include "placement.hpp"

#include <algorithm>
#include <cmath>

#include "number_text.hpp"

namespace terraclean::scenario::detail {

using geometry::Vec2;

double quantise(double value) { return std::round(value * 1e4) / 1e4; }

Vec2 random_point(Rng& rng, const geometry::Bounds& bounds) {
  const double x = quantise(rng.uniform(bounds.min.x(), bounds.max.x()));
  const double y = quantise(rng.uniform(bounds.min.y(), bounds.max.y()));
  return {x, y};
}

double draw_radius(const GeneratorOptions& options, Rng& rng) {
  return options.radius_max > options.radius_min
             ? std::clamp(quantise(rng.uniform(options.radius_min, options.radius_max)), options.radius_min,
                          options.radius_max)
             : options.radius_min;
}

std::string territory_text(const GeneratorOptions& options) {
  return (options.territory == TerritoryShape::circle ? "circle:" : "square:") +
         number_text(options.territory_size);
}

Object make_object(std::size_t index, const Vec2& position, double radius) {
  Object object;
  object.id = "o" + std::to_string(index + 1);
  object.position = position;
  object.radius = radius;
  return object;
}

bool DiscGrid::clear(const Vec2& p, double radius, double gap) const {
  // Cells far enough out to hold any stored disc within reach.
  const auto reach = static_cast<std::int64_t>(std::ceil((radius + largest_radius_ + gap) / cell_));
  const std::int64_t span = std::max<std::int64_t>(1, reach);
  const auto [cx, cy] = cell_of(p);
  for (std::int64_t dx = -span; dx <= span; ++dx) {
    for (std::int64_t dy = -span; dy <= span; ++dy) {
      const auto it = cells_.find(key(cx + dx, cy + dy));
      if (it == cells_.end()) {
        continue;
      }
      for (const geometry::Disc& other : it->second) {
        if ((other.center - p).norm() < other.radius + radius + gap) {
          return false;
        }
      }
    }
  }
  return true;
}

void DiscGrid::add(const geometry::Disc& disc) {
  const auto [cx, cy] = cell_of(disc.center);
  cells_[key(cx, cy)].push_back(disc);
  largest_radius_ = std::max(largest_radius_, disc.radius);
}

std::pair<std::int64_t, std::int64_t> DiscGrid::cell_of(const Vec2& p) const {
  return {static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_))};
}

std::uint64_t DiscGrid::key(std::int64_t x, std::int64_t y) {
  return (static_cast<std::uint64_t>(x) << 32) ^ (static_cast<std::uint64_t>(y) & 0xffffffffULL);
}

}  // namespace terraclean::scenario::detail
