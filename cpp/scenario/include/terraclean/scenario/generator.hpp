#pragma once
/// Random valid scenarios for experiments and property tests
/// (`terraclean generate`). Same options, same bytes, on every machine.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "terraclean/scenario/scenario.hpp"

namespace terraclean::scenario {

enum class TerritoryShape { circle, square };

/// What to generate. Defaults give a Kegelring-sized ring with 8 cans.
struct GeneratorOptions {
  std::uint64_t seed = 0;
  int objects = 8;                                   ///< Number of objects, >= 0.
  TerritoryShape territory = TerritoryShape::circle;
  double territory_size = 0.5;                       ///< Circle radius or square side [m].
  double min_gap = 0.0;      ///< Smallest edge-to-edge gap between objects' circles [m], >= 0.
  double radius_min = 0.035; ///< Object radius range [m], 0 < min <= max.
  double radius_max = 0.035;
  double boundary_gap = 0.0; ///< Smallest gap from an object's circle to the boundary [m], >= 0.
  double robot_gap = 0.0;    ///< Extra gap between objects and the robot's manoeuvre disc [m], >= 0.
  Robot robot;               ///< Robot parameters; its pose is drawn at random.
  int max_attempts = 20000;  ///< Placement tries per object before giving up, > 0.
  std::string name;          ///< Scenario name; empty gives a name from the options.
};

/// Thrown when the options are invalid or the packing cannot be found.
class GeneratorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Sets the territory from "circle:RADIUS" or "square:SIDE" [m]. Throws
/// GeneratorError naming the text if it is not of that form.
void parse_territory_spec(const std::string& spec, GeneratorOptions& options);

/// The territory `options` describe: a circle of radius, or a square of
/// side, `territory_size` [m] around the origin.
geometry::ConvexRegion territory_of(const GeneratorOptions& options);

/// Sets the radius range from "MIN:MAX" or a single "RADIUS" [m]. Throws
/// GeneratorError naming the text if it is not of that form.
void parse_radius_spec(const std::string& spec, GeneratorOptions& options);

/// Draws the robot's pose, then each object by rejection sampling, with all
/// coordinates rounded to 0.1 mm before the checks. The result passes
/// validate(). Throws GeneratorError naming the option at fault, or, after
/// max_attempts tries for one object, saying how many were placed.
Scenario generate(const GeneratorOptions& options);

}  // namespace terraclean::scenario
