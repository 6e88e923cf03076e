#include "placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

void place_robot_clear_of_objects(const GeneratorOptions& options, Rng& rng, Scenario& scenario) {
  const geometry::Bounds bounds = scenario.territory.bounds();
  Robot& robot = scenario.robot;
  const double reach = robot.maneuver_radius + options.robot_gap;
  DiscGrid grid(2.0 * options.radius_max);
  for (const Object& object : scenario.objects) {
    grid.add(object.disc());
  }
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    robot.pose.position = random_point(rng, bounds);
    robot.pose.heading = quantise(rng.uniform(-std::numbers::pi, std::numbers::pi));
    if (scenario.territory.contains_disc({robot.pose.position, reach}) && grid.clear(robot.pose.position, reach, 0.0)) {
      return;
    }
  }
  throw GeneratorError("cannot place the robot: " + std::to_string(options.max_attempts) +
                       " random poses all put its manoeuvre disc (radius " + number_text(robot.maneuver_radius) +
                       " m, robot-gap " + number_text(options.robot_gap) + " m) outside " +
                       territory_text(options) + " or on one of the " + std::to_string(scenario.objects.size()) +
                       " cans; ask for a larger territory or fewer cans");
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
