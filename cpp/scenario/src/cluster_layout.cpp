// The cluster layout, the paper's first failure case: compact clusters of
// cans closer to each other than 2 R_MR, so that no start place behind a can
// is free; against the line, the cans there cannot be pushed out either.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "layouts.hpp"
#include "number_text.hpp"
#include "placement.hpp"

namespace terraclean::scenario::detail {
namespace {

using geometry::Vec2;

/// A cluster slid against the line has its nearest can this far from it [m]...
constexpr double kLineGapMin = 0.001;
/// ... and no further.
constexpr double kLineGapMax = 0.003;

/// A site (i, j) of the triangular lattice i a + j b, a = (1, 0), b = (1/2, sqrt(3)/2).
using Site = std::pair<int, int>;

/// The six lattice neighbours of a site, counter-clockwise from +a.
constexpr Site kNeighbourSteps[6] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};

/// A compact but irregular patch of `size` sites, grown from a seed site by
/// adding, one at a time, a random free neighbour of the patch, each drawn
/// with a weight of its neighbours in the patch (so holes and notches fill
/// first and the patch stays round, not stringy). Returns the sites' centres
/// at lattice `pitch` [m], around their centroid.
std::vector<Vec2> grow_patch(int size, double pitch, Rng& rng) {
  std::vector<Site> patch{{0, 0}};
  std::set<Site> taken{{0, 0}};
  std::vector<Site> frontier;  // a free site once per neighbour it has in the patch
  const auto extend = [&](const Site& site) {
    for (const Site& step : kNeighbourSteps) {
      const Site next{site.first + step.first, site.second + step.second};
      if (taken.count(next) == 0) {
        frontier.push_back(next);
      }
    }
  };
  extend(patch.front());
  while (static_cast<int>(patch.size()) < size) {
    const Site site = frontier[static_cast<std::size_t>(rng.below(frontier.size()))];
    frontier.erase(std::remove(frontier.begin(), frontier.end(), site), frontier.end());
    patch.push_back(site);
    taken.insert(site);
    extend(site);
  }
  std::vector<Vec2> centres;
  centres.reserve(patch.size());
  Vec2 centroid(0.0, 0.0);
  for (const auto& [i, j] : patch) {
    centres.emplace_back(pitch * (i + 0.5 * j), pitch * (std::sqrt(3.0) / 2.0) * j);
    centroid += centres.back();
  }
  centroid /= static_cast<double>(centres.size());
  for (Vec2& centre : centres) {
    centre -= centroid;
  }
  return centres;
}

/// Largest signed distance of a can's edge to the boundary [m] (negative:
/// every can inside) with the cluster's offsets `around` moved to `at`.
double outermost_edge(const geometry::ConvexRegion& territory, const Vec2& at, const std::vector<Vec2>& around,
                      const std::vector<double>& radii) {
  double outermost = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < around.size(); ++i) {
    outermost = std::max(outermost, territory.signed_distance(at + around[i]) + radii[i]);
  }
  return outermost;
}

/// Slides the cluster from `from` along `direction` until its outermost can's
/// edge is `gap` [m] from the boundary; `from` must leave it further in.
Vec2 slide_to_line(const geometry::ConvexRegion& territory, const Vec2& from, const Vec2& direction, double gap,
                   const std::vector<Vec2>& around, const std::vector<double>& radii) {
  // The outermost edge is convex along the line: below -gap at 0, above it
  // once the cluster has crossed the whole territory.
  double low = 0.0;
  double high = 2.0 * territory.extent() + 1.0;
  for (int step = 0; step < 64; ++step) {
    const double middle = 0.5 * (low + high);
    (outermost_edge(territory, from + middle * direction, around, radii) < -gap ? low : high) = middle;
  }
  return from + low * direction;
}

/// Places the clusters one after another, each clear of those before it.
class ClusterPlacer {
 public:
  ClusterPlacer(const GeneratorOptions& options, Rng& rng, Scenario& scenario)
      : options_(options),
        rng_(rng),
        scenario_(scenario),
        pitch_(2.0 * options.radius_max + gap()),
        separation_(std::max(2.0 * options.robot.maneuver_radius, options.min_gap)),
        placed_(2.0 * options.radius_max + separation_) {}

  void place_all() {
    for (int q = 0; q < options_.clusters; ++q) {
      place(q);
    }
  }

 private:
  /// The edge-to-edge gap between neighbouring cans of a cluster [m].
  double gap() const { return options_.gap_fraction * 2.0 * options_.robot.maneuver_radius; }

  void place(int q) {
    const geometry::ConvexRegion& territory = scenario_.territory;
    const std::vector<Vec2> shape = grow_patch(options_.cluster_size, pitch_, rng_);
    std::vector<double> radii;
    radii.reserve(shape.size());
    for (std::size_t i = 0; i < shape.size(); ++i) {
      radii.push_back(draw_radius(options_, rng_));
    }
    std::vector<Vec2> around(shape.size());
    std::vector<Vec2> positions(shape.size());
    for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
      const double turn = rng_.uniform(0.0, 2.0 * std::numbers::pi);
      Vec2 at = random_point(rng_, territory.bounds());
      const double c = std::cos(turn);
      const double s = std::sin(turn);
      for (std::size_t i = 0; i < shape.size(); ++i) {
        around[i] = Vec2(c * shape[i].x() - s * shape[i].y(), s * shape[i].x() + c * shape[i].y());
      }
      if (options_.against_line) {
        const double heading = rng_.uniform(0.0, 2.0 * std::numbers::pi);
        const double line_gap = rng_.uniform(kLineGapMin + kQuantum, kLineGapMax - kQuantum);
        if (outermost_edge(territory, at, around, radii) >= -line_gap) {
          continue;
        }
        at = slide_to_line(territory, at, Vec2(std::cos(heading), std::sin(heading)), line_gap, around, radii);
      }
      for (std::size_t i = 0; i < shape.size(); ++i) {
        positions[i] = Vec2(quantise(at.x() + around[i].x()), quantise(at.y() + around[i].y()));
      }
      if (fits(positions, radii)) {
        for (std::size_t i = 0; i < positions.size(); ++i) {
          placed_.add({positions[i], radii[i]});
          scenario_.objects.push_back(make_object(scenario_.objects.size(), positions[i], radii[i]));
        }
        return;
      }
    }
    double across = 0.0;
    for (const Vec2& centre : shape) {
      across = std::max(across, 2.0 * (centre.norm() + options_.radius_max));
    }
    throw GeneratorError("cannot place cluster " + std::to_string(q + 1) + " of " +
                         std::to_string(options_.clusters) + ": " + std::to_string(options_.max_attempts) +
                         " random places" + (options_.against_line ? " against the line" : "") + " for its " +
                         std::to_string(options_.cluster_size) + " cans (gap-fraction " +
                         number_text(options_.gap_fraction) + ", edge gap " + metres_text(gap()) + ", up to " +
                         metres_text(across) + " across) all failed in " + territory_text(options_) +
                         ", clusters " + metres_text(separation_) +
                         " apart; ask for fewer or smaller clusters or a larger territory");
  }

  /// True if the rounded cans keep off each other, the line (by
  /// boundary_gap, or 1 to 3 mm against it) and the other clusters.
  bool fits(const std::vector<Vec2>& positions, const std::vector<double>& radii) const {
    const geometry::ConvexRegion& territory = scenario_.territory;
    DiscGrid own(pitch_);
    double nearest_line = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const double line_gap = -(territory.signed_distance(positions[i]) + radii[i]);
      nearest_line = std::min(nearest_line, line_gap);
      if (line_gap < options_.boundary_gap || !own.clear(positions[i], radii[i], 0.0) ||
          !placed_.clear(positions[i], radii[i], separation_)) {
        return false;
      }
      own.add({positions[i], radii[i]});
    }
    return !options_.against_line || (nearest_line >= kLineGapMin && nearest_line <= kLineGapMax);
  }

  const GeneratorOptions& options_;
  Rng& rng_;
  Scenario& scenario_;
  double pitch_;       ///< Centre distance of neighbouring cans [m].
  double separation_;  ///< Smallest edge gap between cans of different clusters [m].
  DiscGrid placed_;    ///< The cans of the clusters placed so far.
};

}  // namespace

void lay_out_clusters(const GeneratorOptions& options, Rng& rng, Scenario& scenario) {
  ClusterPlacer(options, rng, scenario).place_all();
  place_robot_clear_of_objects(options, rng, scenario);
}

}  // namespace terraclean::scenario::detail
