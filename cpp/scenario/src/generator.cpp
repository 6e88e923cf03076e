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

/// Largest count of objects a layout may ask for.
constexpr long long kMostObjects = 1'000'000;
/// Largest boundary gap [m] a cluster against the line allows: its nearest can is 1 to 3 mm from the line.
constexpr double kLargestLineBoundaryGap = 0.001;

void require(bool ok, const std::string& option, const std::string& rule, double value) {
  if (!ok) {
    throw GeneratorError(option + ": " + rule + ", got " + number_text(value));
  }
}

void check_options(const GeneratorOptions& options) {
  require(options.objects >= 0 && options.objects <= kMostObjects, "objects", "must be in [0, 1000000]",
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
  require(std::isfinite(options.time_limit) && options.time_limit > 0.0, "time-limit", "must be > 0 s",
          options.time_limit);
  require(std::isfinite(options.robot.maneuver_radius) && options.robot.maneuver_radius >= options.robot.circumradius(),
          "maneuver-radius",
          "must be >= the footprint's circumscribed radius " + number_text(options.robot.circumradius()) + " m",
          options.robot.maneuver_radius);
}

/// Throws if an option of one layout is set (away from its default) for another.
void require_layout(bool set, Layout wanted, const std::string& option, const GeneratorOptions& options) {
  if (set && options.layout != wanted) {
    throw GeneratorError(option + ": only applies to layout " + layout_name(wanted) + ", got layout " +
                         layout_name(options.layout));
  }
}

void check_ring_options(const GeneratorOptions& options) {
  if (options.ring_gap) {
    require(std::isfinite(*options.ring_gap) && *options.ring_gap >= 0.0 && *options.ring_gap <= 1e6, "ring-gap",
            "must be >= 0 and <= 1e6 m", *options.ring_gap);
  }
  if (options.ring_radius) {
    require(std::isfinite(*options.ring_radius) && *options.ring_radius > 0.0 && *options.ring_radius <= 1e6,
            "ring-radius", "must be > 0 and <= 1e6 m", *options.ring_radius);
  }
  if (options.ring_gap && options.ring_radius) {
    throw GeneratorError("ring-gap and ring-radius: give one or the other, got ring-gap " +
                         number_text(*options.ring_gap) + " and ring-radius " + number_text(*options.ring_radius));
  }
  require(options.inside >= 0 && options.inside <= kMostObjects - options.objects, "inside",
          "must be in [0, 1000000 - objects]", options.inside);
  require(std::isfinite(options.jitter) && options.jitter >= 0.0 && options.jitter <= 1e6, "jitter",
          "must be >= 0 and <= 1e6 m", options.jitter);
  if (options.layout == Layout::ring) {
    require(options.objects >= 3, "objects", "a ring needs at least 3 cans", options.objects);
  }
}

void check_cluster_options(const GeneratorOptions& options) {
  require(options.clusters >= 1 && options.clusters <= kMostObjects, "clusters", "must be in [1, 1000000]",
          options.clusters);
  require(options.cluster_size >= 1 && options.cluster_size <= kMostObjects, "cluster-size",
          "must be in [1, 1000000]", options.cluster_size);
  require(static_cast<long long>(options.clusters) * options.cluster_size <= kMostObjects, "cluster-size",
          "times clusters (" + std::to_string(options.clusters) + ") must be <= 1000000", options.cluster_size);
  require(std::isfinite(options.gap_fraction) && options.gap_fraction > 0.0 && options.gap_fraction <= 1e6,
          "gap-fraction", "must be > 0 and <= 1e6", options.gap_fraction);
  if (options.against_line) {
    require(options.boundary_gap <= kLargestLineBoundaryGap, "boundary-gap",
            "must be <= " + number_text(kLargestLineBoundaryGap) +
                " m with against-line (its cluster's nearest can is 1 to 3 mm from the line)",
            options.boundary_gap);
  }
}

/// The options of the ring and cluster layouts: valid, and only for their layout.
void check_layout_options(const GeneratorOptions& options) {
  const GeneratorOptions defaults;
  require_layout(options.ring_gap.has_value(), Layout::ring, "ring-gap", options);
  require_layout(options.ring_radius.has_value(), Layout::ring, "ring-radius", options);
  require_layout(options.inside != defaults.inside, Layout::ring, "inside", options);
  require_layout(options.robot_side != defaults.robot_side, Layout::ring, "robot-side", options);
  require_layout(options.jitter != defaults.jitter, Layout::ring, "jitter", options);
  require_layout(options.clusters != defaults.clusters, Layout::cluster, "clusters", options);
  require_layout(options.cluster_size != defaults.cluster_size, Layout::cluster, "cluster-size", options);
  require_layout(options.gap_fraction != defaults.gap_fraction, Layout::cluster, "gap-fraction", options);
  require_layout(options.against_line, Layout::cluster, "against-line", options);
  check_ring_options(options);
  check_cluster_options(options);
}

/// "generated-<layout>-<territory>-<what makes the layout>-seed<seed>".
std::string default_name(const GeneratorOptions& options) {
  const std::string seed = "-seed" + std::to_string(options.seed);
  switch (options.layout) {
    case Layout::ring:
      return "generated-ring-" + territory_text(options) + "-n" + std::to_string(options.objects) +
             (options.inside > 0 ? "-in" + std::to_string(options.inside) : "") +
             (options.ring_radius ? "-radius" + number_text(*options.ring_radius)
                                  : "-gap" + number_text(detail::ring_gap_of(options))) +
             (options.robot_side == RobotSide::inside ? "-robot-inside" : "") + seed;
    case Layout::cluster:
      return "generated-cluster-" + territory_text(options) + "-n" + std::to_string(options.clusters) + "x" +
             std::to_string(options.cluster_size) + "-fraction" + number_text(options.gap_fraction) +
             (options.against_line ? "-line" : "") + seed;
    case Layout::uniform:
      break;
  }
  return "generated-" + territory_text(options) + "-n" + std::to_string(options.objects) + "-gap" +
         number_text(options.min_gap) + seed;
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

Layout parse_layout(const std::string& text) {
  if (text == "uniform") {
    return Layout::uniform;
  }
  if (text == "ring") {
    return Layout::ring;
  }
  if (text == "cluster") {
    return Layout::cluster;
  }
  throw GeneratorError("layout: must be uniform, ring or cluster, got \"" + text + "\"");
}

std::string layout_name(Layout layout) {
  switch (layout) {
    case Layout::ring:
      return "ring";
    case Layout::cluster:
      return "cluster";
    case Layout::uniform:
      break;
  }
  return "uniform";
}

RobotSide parse_robot_side(const std::string& text) {
  if (text == "outside") {
    return RobotSide::outside;
  }
  if (text == "inside") {
    return RobotSide::inside;
  }
  throw GeneratorError("robot-side: must be outside or inside, got \"" + text + "\"");
}

Scenario generate(const GeneratorOptions& options) {
  check_options(options);
  check_layout_options(options);
  Scenario scenario;
  scenario.territory = territory_of(options);
  scenario.robot = options.robot;
  scenario.name = !options.name.empty() ? options.name : default_name(options);
  scenario.time_limit = options.time_limit;
  Rng rng(options.seed);
  switch (options.layout) {
    case Layout::uniform:
      detail::lay_out_uniform(options, rng, scenario);
      break;
    case Layout::ring:
      detail::lay_out_ring(options, rng, scenario);
      break;
    case Layout::cluster:
      detail::lay_out_clusters(options, rng, scenario);
      break;
  }
  require_valid(scenario, scenario.name);
  return scenario;
}

}  // namespace terraclean::scenario
