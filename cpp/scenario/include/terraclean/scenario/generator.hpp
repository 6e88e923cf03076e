#pragma once
/// Random valid scenarios for experiments and property tests
/// (`terraclean generate`). Same options, same bytes, on every machine.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "terraclean/scenario/scenario.hpp"

namespace terraclean::scenario {

enum class TerritoryShape { circle, square };

/// How the objects are laid out.
enum class Layout {
  uniform,  ///< Each object anywhere, by rejection sampling.
  ring,     ///< A closed ring of cans (the paper's failure case 2), cans inside it at random.
  cluster,  ///< Compact clusters of cans closer than 2 R_MR (the paper's failure case 1).
};

/// Where a ring layout puts the robot.
enum class RobotSide { outside, inside };

/// What to generate. Defaults give a Kegelring-sized ring with 8 cans.
struct GeneratorOptions {
  std::uint64_t seed = 0;
  Layout layout = Layout::uniform;                   ///< How the objects are laid out.
  int objects = 8;           ///< Number of objects, >= 0; for a ring, the ring's cans, >= 3. Unused by cluster.
  TerritoryShape territory = TerritoryShape::circle;
  double territory_size = 0.5;                       ///< Circle radius or square side [m].
  double min_gap = 0.0;      ///< Smallest edge-to-edge gap between objects' circles [m], >= 0; for a ring,
                             ///< of the cans inside it; for clusters, between clusters if above 2 R_MR.
  double radius_min = 0.035; ///< Object radius range [m], 0 < min <= max.
  double radius_max = 0.035;
  double boundary_gap = 0.0; ///< Smallest gap from an object's circle to the boundary [m], >= 0.
  double robot_gap = 0.0;    ///< Extra gap between objects and the robot's manoeuvre disc [m], >= 0.
  Robot robot;               ///< Robot parameters; its pose is drawn at random.

  // Ring layout: `objects` cans with their centres on a circle, evenly spaced.
  /// Edge-to-edge gap between neighbouring ring cans [m], >= 0; the ring's
  /// radius follows. Unset with ring_radius unset means kDefaultRingGap.
  std::optional<double> ring_gap;
  /// Radius of the circle of ring-can centres [m], > 0, instead of ring_gap
  /// (the gap then follows). Give one or the other.
  std::optional<double> ring_radius;
  int inside = 0;                            ///< Cans placed at random inside the ring, >= 0.
  RobotSide robot_side = RobotSide::outside; ///< The robot's manoeuvre disc outside or inside the ring.
  double jitter = 0.002;                     ///< Largest random shift of a ring can's centre [m], >= 0.

  // Cluster layout: `clusters` hexagonally packed patches of `cluster_size` cans.
  int clusters = 1;          ///< Number of clusters, >= 1.
  int cluster_size = 5;      ///< Cans per cluster, >= 1.
  double gap_fraction = 0.5; ///< Edge-to-edge gap between neighbouring cans of a cluster, as a fraction of
                             ///< 2 R_MR, > 0.
  bool against_line = false; ///< Slide each cluster until a can is 1 to 3 mm from the boundary.

  int max_attempts = 20000;  ///< Placement tries per object (or ring, or cluster) before giving up, > 0.
  std::string name;          ///< Scenario name; empty gives a name from the options.
  double time_limit = 120.0; ///< The scenario's time limit [s], > 0.
};

/// The ring's edge gap [m] when neither ring_gap nor ring_radius is given.
inline constexpr double kDefaultRingGap = 0.05;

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

/// The layout named "uniform", "ring" or "cluster"; GeneratorError otherwise.
Layout parse_layout(const std::string& text);
/// The layout's name, as parse_layout reads it.
std::string layout_name(Layout layout);

/// The robot side named "outside" or "inside"; GeneratorError otherwise.
RobotSide parse_robot_side(const std::string& text);

/// Lays the objects out as `options.layout` says, with all coordinates
/// rounded to 0.1 mm before the checks:
/// - uniform: the robot's pose, then each object by rejection sampling;
/// - ring: the ring's centre, phase and the robot's pose, then the ring's
///   cans (each shifted by up to `jitter`, never onto a neighbour), then the
///   cans inside it;
/// - cluster: each cluster grown on a triangular lattice, turned and placed
///   (or slid against the line), then the robot's pose clear of every can.
/// The result passes validate(). Throws GeneratorError naming the option at
/// fault, or, after max_attempts tries, saying what could not be placed
/// ("cannot place ...").
Scenario generate(const GeneratorOptions& options);

}  // namespace terraclean::scenario
