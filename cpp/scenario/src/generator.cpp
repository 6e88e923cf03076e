#include "terraclean/scenario/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>
#include <vector>

#include "number_text.hpp"
#include "terraclean/scenario/rng.hpp"
#include "terraclean/scenario/validate.hpp"

namespace terraclean::scenario {
namespace {

using geometry::Vec2;
using detail::number_text;

/// Every generated coordinate is rounded to this step [m] (and radians), so
/// files are short and the checks run on the numbers that are written.
constexpr double kQuantum = 1e-4;

/// Rounds to a multiple of kQuantum, as the nearest double to that decimal
/// (so files hold 0.2478, not 0.24780000000000002).
double quantise(double value) { return std::round(value * 1e4) / 1e4; }

void require(bool ok, const std::string& option, const std::string& rule, double value) {
  if (!ok) {
    throw GeneratorError(option + ": " + rule + ", got " + number_text(value));
  }
}

void check_options(const GeneratorOptions& options) {
  require(options.objects >= 0 && options.objects <= 1'000'000, "objects", "must be in [0, 1000000]",
          options.objects);
  require(std::isfinite(options.territory_size) && options.territory_size > 0.0, "territory size", "must be > 0",
          options.territory_size);
  require(std::isfinite(options.min_gap) && options.min_gap >= 0.0, "min-gap", "must be >= 0", options.min_gap);
  require(std::isfinite(options.territory_size) && options.territory_size <= 1e6, "territory size",
          "must be <= 1e6 m", options.territory_size);
  require(std::isfinite(options.radius_min) && options.radius_min >= kQuantum, "radius",
          "minimum must be >= " + number_text(kQuantum) + " m (the coordinate resolution)", options.radius_min);
  require(std::isfinite(options.radius_max) && options.radius_max >= options.radius_min, "radius",
          "maximum must be >= the minimum " + number_text(options.radius_min), options.radius_max);
  require(std::isfinite(options.boundary_gap) && options.boundary_gap >= 0.0, "boundary-gap", "must be >= 0",
          options.boundary_gap);
  require(std::isfinite(options.robot_gap) && options.robot_gap >= 0.0, "robot-gap", "must be >= 0",
          options.robot_gap);
  require(options.max_attempts > 0, "max-attempts", "must be > 0", options.max_attempts);
  require(std::isfinite(options.robot.maneuver_radius) && options.robot.maneuver_radius >= options.robot.circumradius(),
          "maneuver-radius",
          "must be >= the footprint's circumscribed radius " + number_text(options.robot.circumradius()) + " m",
          options.robot.maneuver_radius);
}

std::string territory_text(const GeneratorOptions& options) {
  return (options.territory == TerritoryShape::circle ? "circle:" : "square:") +
         number_text(options.territory_size);
}

/// Uniform grid of placed discs, for constant-time neighbour checks.
class DiscGrid {
 public:
  explicit DiscGrid(double cell) : cell_(cell) {}

  /// True if a disc at `p` with `radius` keeps `gap` from every stored disc.
  bool clear(const Vec2& p, double radius, double gap) const {
    const auto [cx, cy] = cell_of(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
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

  void add(const geometry::Disc& disc) {
    const auto [cx, cy] = cell_of(disc.center);
    cells_[key(cx, cy)].push_back(disc);
  }

 private:
  std::pair<std::int64_t, std::int64_t> cell_of(const Vec2& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)),
            static_cast<std::int64_t>(std::floor(p.y() / cell_))};
  }
  static std::uint64_t key(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) << 32) ^ (static_cast<std::uint64_t>(y) & 0xffffffffULL);
  }

  double cell_;
  std::unordered_map<std::uint64_t, std::vector<geometry::Disc>> cells_;
};

Vec2 random_point(Rng& rng, const geometry::Bounds& bounds) {
  const double x = quantise(rng.uniform(bounds.min.x(), bounds.max.x()));
  const double y = quantise(rng.uniform(bounds.min.y(), bounds.max.y()));
  return {x, y};
}

void place_robot(const GeneratorOptions& options, Rng& rng, Scenario& scenario) {
  const geometry::Bounds bounds = scenario.territory.bounds();
  Robot& robot = scenario.robot;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    robot.pose.position = random_point(rng, bounds);
    robot.pose.heading = quantise(rng.uniform(-std::numbers::pi, std::numbers::pi));
    // The robot must be able to turn where it stands: F_MR inside A.
    if (scenario.territory.contains_disc({robot.pose.position, robot.maneuver_radius})) {
      return;
    }
  }
  throw GeneratorError("cannot place the robot: its manoeuvre disc (radius " + number_text(robot.maneuver_radius) +
                       " m) does not fit in " + territory_text(options));
}

void place_objects(const GeneratorOptions& options, Rng& rng, Scenario& scenario) {
  const geometry::Bounds bounds = scenario.territory.bounds();
  const Robot& robot = scenario.robot;
  const geometry::Disc robot_disc{robot.pose.position, robot.maneuver_radius + options.robot_gap};
  DiscGrid grid(2.0 * options.radius_max + options.min_gap);
  for (int k = 0; k < options.objects; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < options.max_attempts && !placed; ++attempt) {
      const double radius =
          options.radius_max > options.radius_min
              ? std::clamp(quantise(rng.uniform(options.radius_min, options.radius_max)), options.radius_min,
                           options.radius_max)
              : options.radius_min;
      const Vec2 position = random_point(rng, bounds);
      placed = scenario.territory.contains_disc({position, radius + options.boundary_gap}) &&
               (position - robot_disc.center).norm() >= robot_disc.radius + radius &&
               grid.clear(position, radius, options.min_gap);
      if (placed) {
        grid.add({position, radius});
        Object object;
        object.id = "o" + std::to_string(k + 1);
        object.position = position;
        object.radius = radius;
        scenario.objects.push_back(object);
      }
    }
    if (!placed) {
      throw GeneratorError("cannot place object " + std::to_string(k + 1) + " of " +
                           std::to_string(options.objects) + ": " + std::to_string(options.max_attempts) +
                           " random positions all failed (min-gap " + number_text(options.min_gap) +
                           " m, radius " + number_text(options.radius_min) + ".." + number_text(options.radius_max) +
                           " m, territory " + territory_text(options) +
                           "); ask for fewer objects, a smaller min-gap or a larger territory");
    }
  }
}

/// The whole of `text` as a number, or a GeneratorError naming `option`.
double parse_number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw GeneratorError(option + ": must be a number in metres, got \"" + text + "\"");
  }
  return value;
}

}  // namespace

void parse_territory_spec(const std::string& spec, GeneratorOptions& options) {
  const std::size_t colon = spec.find(':');
  const std::string shape = spec.substr(0, colon);
  if (colon == std::string::npos || (shape != "circle" && shape != "square")) {
    throw GeneratorError("territory: must be circle:RADIUS or square:SIDE, got \"" + spec + "\"");
  }
  options.territory = shape == "circle" ? TerritoryShape::circle : TerritoryShape::square;
  options.territory_size = parse_number(spec.substr(colon + 1), "territory");
}

void parse_radius_spec(const std::string& spec, GeneratorOptions& options) {
  const std::size_t colon = spec.find(':');
  options.radius_min = parse_number(spec.substr(0, colon), "radius");
  options.radius_max = colon == std::string::npos ? options.radius_min : parse_number(spec.substr(colon + 1), "radius");
}

geometry::ConvexRegion territory_of(const GeneratorOptions& options) {
  return options.territory == TerritoryShape::circle
             ? geometry::ConvexRegion::circle({0.0, 0.0}, options.territory_size)
             : geometry::ConvexRegion::square({0.0, 0.0}, options.territory_size);
}

Scenario generate(const GeneratorOptions& options) {
  check_options(options);
  Scenario scenario;
  scenario.territory = territory_of(options);
  scenario.robot = options.robot;
  scenario.name = !options.name.empty()
                      ? options.name
                      : "generated-" + territory_text(options) + "-n" + std::to_string(options.objects) + "-gap" +
                            number_text(options.min_gap) + "-seed" + std::to_string(options.seed);
  Rng rng(options.seed);
  place_robot(options, rng, scenario);
  place_objects(options, rng, scenario);
  require_valid(scenario, scenario.name);
  return scenario;
}

}  // namespace terraclean::scenario
