#pragma once
// What the generator's layouts share: the coordinate resolution, random
// points and radii, object ids, and a grid of placed discs for fast
// clearance checks.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::scenario::detail {

/// Every generated coordinate is rounded to this step [m] (and radians), so
/// files are short and the checks run on the numbers that are written.
inline constexpr double kQuantum = 1e-4;

/// Rounds to a multiple of kQuantum, as the nearest double to that decimal
/// (so files hold 0.2478, not 0.24780000000000002).
double quantise(double value);

/// A point uniform in `bounds` [m], each coordinate rounded to kQuantum.
geometry::Vec2 random_point(Rng& rng, const geometry::Bounds& bounds);

/// A radius uniform in the options' range [m], rounded and kept in it; no
/// draw when the range is a single value.
double draw_radius(const GeneratorOptions& options, Rng& rng);

/// The territory as "circle:R" or "square:S", for names and messages.
std::string territory_text(const GeneratorOptions& options);

/// The `index`-th object (from 0), id "o<index+1>", a disc at `position` of
/// `radius` [m].
Object make_object(std::size_t index, const geometry::Vec2& position, double radius);

/// Draws the robot's pose at random until its manoeuvre disc, grown by
/// robot_gap, lies inside the territory and clear of every object already
/// in `scenario`. Throws GeneratorError ("cannot place the robot") after
/// max_attempts tries.
void place_robot_clear_of_objects(const GeneratorOptions& options, Rng& rng, Scenario& scenario);

/// Uniform grid of placed discs, for neighbour checks that look at nearby
/// cells only.
class DiscGrid {
 public:
  /// `cell` [m] > 0: best about the diameter of a disc plus the usual gap.
  explicit DiscGrid(double cell) : cell_(cell) {}

  /// True if a disc at `p` [m] with `radius` [m] keeps `gap` [m] from every
  /// stored disc (touching is clear for a gap of 0).
  bool clear(const geometry::Vec2& p, double radius, double gap) const;

  void add(const geometry::Disc& disc);

 private:
  std::pair<std::int64_t, std::int64_t> cell_of(const geometry::Vec2& p) const;
  static std::uint64_t key(std::int64_t x, std::int64_t y);

  double cell_;
  double largest_radius_ = 0.0;
  std::unordered_map<std::uint64_t, std::vector<geometry::Disc>> cells_;
};

}  // namespace terraclean::scenario::detail
