// The ring layout, the paper's second failure case: a closed ring of cans
// whose gaps are too narrow for the robot, with the robot outside it (no
// path to any start place) or inside it, and possibly cans inside it.

#include <cmath>
#include <numbers>
#include <string>

#include "layouts.hpp"
#include "number_text.hpp"
#include "placement.hpp"

namespace terraclean::scenario::detail {
namespace {

using geometry::Vec2;

/// The ring as placed: centre [m], phase [rad] and how far its cans reach.
struct Ring {
  Vec2 center{0.0, 0.0};
  double radius = 0.0;  ///< Of the circle of can centres [m].
  double phase = 0.0;   ///< Angle of the first can's unshifted centre [rad].
  double outer = 0.0;   ///< No can reaches further from the centre [m] (jitter and rounding included).
  double inner = 0.0;   ///< No can comes closer to the centre [m].
};

/// "a ring of N cans (ring-gap G m, radius R m)", for messages.
std::string ring_text(const GeneratorOptions& options) {
  const std::string facts = options.ring_radius
                                ? "ring-radius " + number_text(*options.ring_radius) + " m, gap " +
                                      metres_text(ring_gap_of(options))
                                : "ring-gap " + number_text(ring_gap_of(options)) + " m, radius " +
                                      metres_text(ring_radius_of(options));
  return "a ring of " + std::to_string(options.objects) + " cans (" + facts + ")";
}

/// A point uniform in the square of half-side `half` [m] around `center`,
/// rounded to kQuantum.
Vec2 random_point_near(Rng& rng, const Vec2& center, double half) {
  const double x = quantise(center.x() + rng.uniform(-half, half));
  const double y = quantise(center.y() + rng.uniform(-half, half));
  return {x, y};
}

/// How far from the territory's centre [m] the centre of a disc of radius
/// `reach` [m] can go and the disc stay inside: for a circle in any
/// direction, for a square along each axis. Negative if it does not fit.
double free_half_side(const GeneratorOptions& options, double reach) {
  const double half = options.territory == TerritoryShape::circle ? options.territory_size
                                                                   : 0.5 * options.territory_size;
  return half - reach;
}

/// The largest distance [m] between the centre of a disc of `reach_a` and
/// that of a disc of `reach_b`, both in the territory.
double widest_spread(const GeneratorOptions& options, double reach_a, double reach_b) {
  const double spread = free_half_side(options, reach_a) + free_half_side(options, reach_b);
  return options.territory == TerritoryShape::circle ? spread : std::sqrt(2.0) * spread;
}

/// The errors no seed avoids: the ring, the robot or the inside cans cannot fit.
void check_fit(const GeneratorOptions& options, const Ring& ring) {
  const double reach = options.robot.maneuver_radius + options.robot_gap;
  if (options.ring_radius && ring_gap_of(options) < 0.0) {
    const double needed = options.radius_max / std::sin(std::numbers::pi / options.objects);
    throw GeneratorError("ring-radius: a ring of " + std::to_string(options.objects) + " cans of radius " +
                         number_text(options.radius_max) + " m needs a radius of at least " + metres_text(needed) +
                         ", got " + number_text(*options.ring_radius));
  }
  if (free_half_side(options, ring.outer + options.boundary_gap) < 0.0) {
    const std::string shape = "a ring of " + std::to_string(options.objects) + " cans with " +
                              (options.ring_radius ? "ring-radius " + number_text(*options.ring_radius) + " m"
                                                   : "ring-gap " + number_text(ring_gap_of(options)) +
                                                         " m has radius " + metres_text(ring_radius_of(options)) +
                                                         " and");
    throw GeneratorError("ring: " + shape + " does not fit in " + territory_text(options) +
                         " (its cans reach " + metres_text(ring.outer) + " from its centre, boundary-gap " +
                         number_text(options.boundary_gap) + " m)");
  }
  if (options.robot_side == RobotSide::outside &&
      widest_spread(options, ring.outer + options.boundary_gap, reach) < ring.outer + reach) {
    throw GeneratorError("robot-side: outside " + ring_text(options) + ", the robot's manoeuvre disc (radius " +
                         metres_text(reach) + " with robot-gap) does not fit in " + territory_text(options) +
                         "; ask for a larger territory or a smaller ring");
  }
  if (options.robot_side == RobotSide::inside && ring.inner < reach) {
    throw GeneratorError("robot-side: inside " + ring_text(options) + ", the space clear of its cans (radius " +
                         metres_text(std::max(ring.inner, 0.0)) + ") is smaller than the robot's manoeuvre disc (" +
                         metres_text(reach) + " with robot-gap)");
  }
  if (options.inside > 0 && ring.inner < options.radius_max) {
    throw GeneratorError("inside: " + ring_text(options) + " has no room inside for a can of radius " +
                         number_text(options.radius_max) + " m");
  }
}

/// Draws the ring's centre and phase with the robot's pose until both fit.
Ring place_ring_and_robot(const GeneratorOptions& options, Rng& rng, Scenario& scenario, Ring ring) {
  const double reach = options.robot.maneuver_radius + options.robot_gap;
  const geometry::Bounds bounds = scenario.territory.bounds();
  const Vec2 ring_margin = Vec2::Constant(ring.outer + options.boundary_gap);
  const Vec2 robot_margin = Vec2::Constant(reach);
  const geometry::Bounds centres{bounds.min + ring_margin, bounds.max - ring_margin};
  const geometry::Bounds robot_centres{bounds.min + robot_margin, bounds.max - robot_margin};
  const double room_inside = ring.inner - reach;  // >= 0 for a robot inside (checked)
  Robot& robot = scenario.robot;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    ring.center = random_point(rng, centres);
    ring.phase = rng.uniform(0.0, 2.0 * std::numbers::pi / options.objects);
    if (options.robot_side == RobotSide::outside) {
      robot.pose.position = random_point(rng, robot_centres);
    } else {
      robot.pose.position = random_point_near(rng, ring.center, room_inside);
    }
    robot.pose.heading = quantise(rng.uniform(-std::numbers::pi, std::numbers::pi));
    const double distance = (robot.pose.position - ring.center).norm();
    const bool robot_fits = options.robot_side == RobotSide::outside ? distance >= ring.outer + reach
                                                                     : distance <= room_inside;
    if (robot_fits && scenario.territory.contains_disc({ring.center, ring.outer + options.boundary_gap}) &&
        scenario.territory.contains_disc({robot.pose.position, reach})) {
      return ring;
    }
  }
  throw GeneratorError("cannot place the ring and the robot: " + std::to_string(options.max_attempts) +
                       " random tries found no place for " + ring_text(options) + " in " + territory_text(options) +
                       " with the robot's manoeuvre disc (radius " + metres_text(reach) + " with robot-gap) " +
                       (options.robot_side == RobotSide::outside ? "outside" : "inside") +
                       " it; ask for a larger territory or a smaller ring");
}

/// Adds a can of `radius` at `position` if it stands `gap` [m] clear of every
/// can placed so far, inside the territory by boundary_gap and off the
/// robot's manoeuvre disc `robot_disc`; false, changing nothing, otherwise.
bool place_can_if_free(const GeneratorOptions& options, const geometry::Disc& robot_disc, const Vec2& position,
                       double radius, double gap, Scenario& scenario, DiscGrid& grid) {
  const bool free = grid.clear(position, radius, gap) &&
                    scenario.territory.contains_disc({position, radius + options.boundary_gap}) &&
                    (position - robot_disc.center).norm() >= robot_disc.radius + radius;
  if (free) {
    grid.add({position, radius});
    scenario.objects.push_back(make_object(scenario.objects.size(), position, radius));
  }
  return free;
}

/// The ring's cans, each shifted at random by up to `jitter`, never onto a
/// neighbour, the line or the robot's manoeuvre disc.
void place_ring_cans(const GeneratorOptions& options, Rng& rng, const Ring& ring, Scenario& scenario, DiscGrid& grid) {
  const geometry::Disc robot_disc{scenario.robot.pose.position, scenario.robot.maneuver_radius + options.robot_gap};
  const int tries = options.jitter > 0.0 ? options.max_attempts : 1;
  for (int k = 0; k < options.objects; ++k) {
    const double radius = draw_radius(options, rng);
    const double angle = ring.phase + 2.0 * std::numbers::pi * k / options.objects;
    const Vec2 spot = ring.center + ring.radius * Vec2(std::cos(angle), std::sin(angle));
    bool placed = false;
    for (int attempt = 0; attempt < tries && !placed; ++attempt) {
      Vec2 shift(0.0, 0.0);
      if (options.jitter > 0.0) {
        const double direction = rng.uniform(0.0, 2.0 * std::numbers::pi);
        shift = options.jitter * std::sqrt(rng.uniform()) * Vec2(std::cos(direction), std::sin(direction));
      }
      const Vec2 position(quantise(spot.x() + shift.x()), quantise(spot.y() + shift.y()));
      placed = place_can_if_free(options, robot_disc, position, radius, 0.0, scenario, grid);
    }
    if (!placed) {
      throw GeneratorError("ring-gap: cannot place ring can " + std::to_string(k + 1) + " of " +
                           std::to_string(options.objects) + ": rounded to 0.1 mm and shifted by up to jitter " +
                           number_text(options.jitter) + " m, it meets a neighbour; " + ring_text(options) +
                           "; ask for a larger ring-gap");
    }
  }
}

/// The cans inside the ring, wholly within its inner envelope, min_gap from
/// every can and clear of the robot's manoeuvre disc.
void place_inside_cans(const GeneratorOptions& options, Rng& rng, const Ring& ring, Scenario& scenario,
                       DiscGrid& grid) {
  const geometry::Disc robot_disc{scenario.robot.pose.position, scenario.robot.maneuver_radius + options.robot_gap};
  for (int k = 0; k < options.inside; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < options.max_attempts && !placed; ++attempt) {
      const double radius = draw_radius(options, rng);
      const double room = ring.inner - radius;
      const Vec2 position = random_point_near(rng, ring.center, room);
      placed = (position - ring.center).norm() <= room &&
               place_can_if_free(options, robot_disc, position, radius, options.min_gap, scenario, grid);
    }
    if (!placed) {
      throw GeneratorError("cannot place inside can " + std::to_string(k + 1) + " of " +
                           std::to_string(options.inside) + ": " + std::to_string(options.max_attempts) +
                           " random positions inside " + ring_text(options) + " all failed (min-gap " +
                           number_text(options.min_gap) + " m, the robot " +
                           (options.robot_side == RobotSide::inside ? "inside" : "outside") +
                           "); ask for fewer inside cans, a smaller min-gap or a larger ring");
    }
  }
}

}  // namespace

double ring_gap_of(const GeneratorOptions& options) {
  if (options.ring_radius) {
    return 2.0 * *options.ring_radius * std::sin(std::numbers::pi / options.objects) - 2.0 * options.radius_max;
  }
  return options.ring_gap.value_or(kDefaultRingGap);
}

double ring_radius_of(const GeneratorOptions& options) {
  if (options.ring_radius) {
    return *options.ring_radius;
  }
  return (2.0 * options.radius_max + ring_gap_of(options)) / (2.0 * std::sin(std::numbers::pi / options.objects));
}

void lay_out_ring(const GeneratorOptions& options, Rng& rng, Scenario& scenario) {
  Ring ring;
  ring.radius = ring_radius_of(options);
  // A can's centre moves by up to `jitter`, then by up to kQuantum / sqrt(2) when rounded.
  const double slack = options.radius_max + options.jitter + kQuantum;
  ring.outer = ring.radius + slack;
  ring.inner = ring.radius - slack;
  check_fit(options, ring);
  ring = place_ring_and_robot(options, rng, scenario, ring);
  DiscGrid grid(2.0 * options.radius_max + options.min_gap);
  place_ring_cans(options, rng, ring, scenario, grid);
  place_inside_cans(options, rng, ring, scenario, grid);
}

}  // namespace terraclean::scenario::detail
