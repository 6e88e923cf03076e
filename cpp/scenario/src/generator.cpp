#include "terraclean/scenario/generator.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "layouts.hpp"
#include "number_text.hpp"
#include "placement.hpp"
#include "terraclean/scenario/rng.hpp"
#include "terraclean/scenario/validate.hpp"

namespace terraclean::scenario {
namespace {

using detail::kQuantum;
using detail::number_text;
using detail::territory_text;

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
  detail::lay_out_uniform(options, rng, scenario);
  require_valid(scenario, scenario.name);
  return scenario;
}

}  // namespace terraclean::scenario
