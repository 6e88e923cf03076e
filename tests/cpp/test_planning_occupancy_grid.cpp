// OccupancyGrid against the per-cell rules it documents, evaluated here cell
// by cell: after reset() a cell is free exactly when its centre lies at least
// the clearance inside the territory; an obstacle blocks the cells whose
// centres lie closer than its radius plus the clearance, and add/remove
// report exactly the cells that changed. Lengths in metres.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "eigen_near.hpp"
#include "random_source.hpp"
#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/polygon.hpp"
#include "terraclean/geometry/sweep.hpp"
#include "terraclean/planning/occupancy_grid.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;

/// A convex polygon of 3 to 12 vertices at random angles on a circle of
/// random centre and radius [m]; angles at least 0.05 rad apart.
ConvexRegion random_polygon(test::RandomSource& random) {
  for (;;) {
    const std::size_t n = 3 + random.index(10);
    const Vec2 center = random.in_box(-3.0, 3.0);
    const double radius = random.uniform(0.2, 1.5);
    std::vector<double> angles;
    for (std::size_t k = 0; k < n; ++k) angles.push_back(random.uniform(0.0, 2.0 * test::kPi));
    std::sort(angles.begin(), angles.end());
    bool spread = angles.front() + 2.0 * test::kPi - angles.back() >= 0.05;
    for (std::size_t k = 1; k < n; ++k) spread = spread && angles[k] - angles[k - 1] >= 0.05;
    std::vector<Vec2> vertices;
    for (const double angle : angles) vertices.push_back(center + radius * geometry::unit_vector(angle));
    if (spread && geometry::check_convex_polygon(vertices) == geometry::PolygonDefect::none) {
      return ConvexRegion::polygon(vertices);
    }
  }
}

ConvexRegion random_circle(test::RandomSource& random) {
  return ConvexRegion::circle(random.in_box(-3.0, 3.0), random.uniform(0.2, 1.5));
}

/// Polygons with edges along the grid's rows and columns, and nearly so.
std::vector<ConvexRegion> aligned_polygons() {
  return {ConvexRegion::square({0.0, 0.0}, 1.0),
          ConvexRegion::square({0.013, -0.007}, 0.77),
          ConvexRegion::polygon({{0.0, 0.0}, {1.0, 0.0}, {0.5, 0.6}}),
          ConvexRegion::polygon({{0.0, 0.0}, {1.2, 1e-7}, {1.2, 0.3}, {0.0, 0.3}}),
          ConvexRegion::polygon({{-0.5, -0.1}, {0.5, -0.1}, {0.5, 0.1}, {-0.5, 0.1}}),
          ConvexRegion::polygon({{0.0, -1.0}, {0.05, 0.0}, {0.0, 1.0}, {-0.05, 0.0}})};
}

/// A resolution [m] giving between about 5 and 200 cells across `territory`.
double random_resolution(test::RandomSource& random, const ConvexRegion& territory) {
  return territory.extent() / random.uniform(5.0, 200.0);
}

/// The grid's lower-left corner [m].
Vec2 grid_origin(const OccupancyGrid& grid) {
  return grid.center_of({0, 0}) - Vec2(0.5, 0.5) * grid.resolution();
}

/// Every cell's free() equals "centre at least the clearance inside, and
/// farther than radius + clearance from each obstacle's centre".
void expect_per_cell_rule(const OccupancyGrid& grid, const ConvexRegion& territory,
                          const std::vector<Disc>& obstacles, const std::string& what) {
  int mismatches = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Vec2 centre = grid.center_of({x, y});
      bool expected = territory.signed_distance(centre) <= -grid.clearance();
      for (const Disc& obstacle : obstacles) {
        const double reach = obstacle.radius + grid.clearance();
        expected = expected && !((centre - obstacle.center).squaredNorm() < reach * reach);
      }
      if (grid.free({x, y}) != expected && ++mismatches <= 5) {
        ADD_FAILURE() << what << ": cell (" << x << ", " << y << ") of " << grid.width() << " x " << grid.height()
                      << " is " << (grid.free({x, y}) ? "free" : "blocked") << ", signed distance "
                      << territory.signed_distance(centre) << " against clearance " << grid.clearance();
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << what;
}

/// The grid covers the territory's bounding box with cells of its resolution.
void expect_covers_bounds(const OccupancyGrid& grid, const ConvexRegion& territory) {
  const geometry::Bounds bounds = territory.bounds();
  EXPECT_EIGEN_NEAR(grid_origin(grid), bounds.min, 1e-12);
  EXPECT_GE(grid.width() * grid.resolution(), bounds.max.x() - bounds.min.x() - 1e-12);
  EXPECT_GE(grid.height() * grid.resolution(), bounds.max.y() - bounds.min.y() - 1e-12);
}

/// Body radii [m] for a territory of `extent` [m]: none, the Kegelring
/// robot's, and large ones, up to more than the territory holds.
std::vector<double> body_radii(double extent) { return {0.0, 0.0992, 0.05 * extent, 0.3 * extent, 0.6 * extent}; }

TEST(OccupancyGrid, ResetFreesExactlyTheCellsInsideOnCircles) {
  test::RandomSource random(31);
  for (int trial = 0; trial < 40; ++trial) {
    const ConvexRegion territory = random_circle(random);
    for (const double body : body_radii(territory.extent())) {
      const double resolution = random_resolution(random, territory);
      OccupancyGrid grid;
      grid.reset(territory, body, resolution);
      expect_covers_bounds(grid, territory);
      EXPECT_NEAR(grid.clearance(), body + resolution * std::sqrt(0.5), 1e-8);
      expect_per_cell_rule(grid, territory, {},
                           "circle " + std::to_string(trial) + ", body " + std::to_string(body) + ", resolution " +
                               std::to_string(resolution));
    }
  }
}

TEST(OccupancyGrid, ResetFreesExactlyTheCellsInsideOnPolygons) {
  test::RandomSource random(32);
  std::vector<ConvexRegion> territories = aligned_polygons();
  for (int k = 0; k < 60; ++k) territories.push_back(random_polygon(random));
  for (int k = 0; k < 20; ++k) territories.push_back(ConvexRegion::polygon(random.convex_polygon(3 + random.index(8))));
  int free_cells = 0;
  for (std::size_t t = 0; t < territories.size(); ++t) {
    const ConvexRegion& territory = territories[t];
    for (const double body : body_radii(territory.extent())) {
      const double resolution = random_resolution(random, territory);
      OccupancyGrid grid;
      grid.reset(territory, body, resolution);
      expect_covers_bounds(grid, territory);
      expect_per_cell_rule(grid, territory, {},
                           "polygon " + std::to_string(t) + ", body " + std::to_string(body) + ", resolution " +
                               std::to_string(resolution));
      for (int y = 0; y < grid.height(); ++y) {
        for (int x = 0; x < grid.width(); ++x) free_cells += grid.free({x, y}) ? 1 : 0;
      }
    }
  }
  EXPECT_GT(free_cells, 10000) << "the rule was checked on free cells, not only on blocked ones";
}

TEST(OccupancyGrid, ShrunkOutlineThroughRowsOfCellCentres) {
  // The unit square with the body radius chosen so that the territory
  // shrunk by the clearance has its edges within a few nm of a row and a
  // column of cell centres: the run ends are settled by the exact rule.
  // The 1e-9 m is the grid's own margin against rounding.
  const ConvexRegion square = ConvexRegion::square({0.0, 0.0}, 1.0);
  const ConvexRegion disc = ConvexRegion::circle({0.0, 0.0}, 0.5);
  for (const double resolution : {0.1, 0.05, 0.02, 0.01, 1.0 / 64.0}) {
    for (int k = 1; k <= 3; ++k) {
      // Centres lie at -0.5 + (j + 0.5) resolution; take j = k from the edge.
      const double depth = (k + 0.5) * resolution;
      for (const double nudge : {-3e-9, -1e-9, -1e-10, 0.0, 1e-10, 1e-9, 3e-9}) {
        const double body = depth - resolution * std::sqrt(0.5) - 1e-9 + nudge;
        if (body < 0.0) continue;
        const std::string what = "resolution " + std::to_string(resolution) + ", k " + std::to_string(k) +
                                 ", nudge " + std::to_string(nudge * 1e9) + " nm";
        OccupancyGrid grid;
        grid.reset(square, body, resolution);
        expect_per_cell_rule(grid, square, {}, "square, " + what);
        grid.reset(disc, body, resolution);  // the top and bottom rows of the circle
        expect_per_cell_rule(grid, disc, {}, "circle, " + what);
      }
    }
  }
}

TEST(OccupancyGrid, ResetReusedForAnotherTerritory) {
  // The buffers of the previous reset are reused: nothing of it may remain.
  test::RandomSource random(33);
  OccupancyGrid grid;
  for (int trial = 0; trial < 20; ++trial) {
    const ConvexRegion territory = trial % 2 == 0 ? random_circle(random) : random_polygon(random);
    const double body = random.uniform(0.0, 0.2);
    const double resolution = random_resolution(random, territory);
    grid.reset(territory, body, resolution);
    std::vector<Disc> obstacles;
    for (int k = 0; k < 5; ++k) {
      obstacles.push_back({random.in_box(territory.bounds().min, territory.bounds().max), random.uniform(0.01, 0.2)});
      grid.add_obstacle(obstacles.back());
    }
    expect_per_cell_rule(grid, territory, obstacles, "trial " + std::to_string(trial));
  }
}

/// Per cell: 1 free, 0 blocked.
std::vector<int> free_map(const OccupancyGrid& grid) {
  std::vector<int> map;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) map.push_back(grid.free({x, y}) ? 1 : 0);
  }
  return map;
}

/// The row-major cells whose state went from `was` to the other one.
std::vector<std::size_t> changed_from(const std::vector<int>& before, const std::vector<int>& after, int was) {
  std::vector<std::size_t> changed;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (before[i] == was && after[i] != was) changed.push_back(i);
  }
  return changed;
}

TEST(OccupancyGrid, AddAndRemoveReportExactlyTheCellsThatChanged) {
  test::RandomSource random(34);
  for (int trial = 0; trial < 30; ++trial) {
    const ConvexRegion territory = trial % 2 == 0 ? random_circle(random) : random_polygon(random);
    const double body = random.uniform(0.0, 0.15);
    OccupancyGrid grid;
    grid.reset(territory, body, random_resolution(random, territory));
    const std::vector<int> empty = free_map(grid);
    // Obstacles that overlap each other, and some that hang off the grid.
    const geometry::Bounds bounds = territory.bounds();
    const Vec2 margin(0.3, 0.3);
    std::vector<Disc> obstacles;
    for (int k = 0; k < 12; ++k) {
      Vec2 centre = random.in_box(bounds.min - margin, bounds.max + margin);
      if (k % 4 == 3) centre = obstacles.back().center + random.in_box(-0.1, 0.1);
      obstacles.push_back({centre, random.uniform(0.005, 0.25)});
    }
    obstacles.push_back(obstacles.front());  // the same disc twice
    std::vector<Disc> present;
    for (const Disc& obstacle : obstacles) {
      const std::vector<int> before = free_map(grid);
      std::vector<std::size_t> reported{424242};  // appended to, not replaced
      grid.add_obstacle(obstacle, &reported);
      present.push_back(obstacle);
      ASSERT_FALSE(reported.empty());
      EXPECT_EQ(reported.front(), 424242u);
      reported.erase(reported.begin());
      std::sort(reported.begin(), reported.end());
      EXPECT_EQ(std::adjacent_find(reported.begin(), reported.end()), reported.end()) << "a cell reported twice";
      EXPECT_EQ(reported, changed_from(before, free_map(grid), 1)) << "trial " << trial;
      grid.add_obstacle(obstacle, nullptr);  // no out-vector: allowed
      grid.remove_obstacle(obstacle, nullptr);
    }
    expect_per_cell_rule(grid, territory, present, "trial " + std::to_string(trial) + " with obstacles");
    // Remove them in another order: each removal frees exactly the cells no
    // other obstacle (nor the territory) still blocks.
    std::vector<std::size_t> order(obstacles.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = (k * 7 + 3) % order.size();
    std::sort(order.begin(), order.end());
    order.erase(std::unique(order.begin(), order.end()), order.end());
    ASSERT_EQ(order.size(), obstacles.size());
    std::vector<bool> removed(obstacles.size(), false);
    for (std::size_t n = 0; n < order.size(); ++n) {
      const std::size_t k = (n * 5 + 2) % order.size();
      if (removed[k]) continue;
      removed[k] = true;
      const std::vector<int> before = free_map(grid);
      std::vector<std::size_t> freed;
      grid.remove_obstacle(obstacles[k], &freed);
      std::sort(freed.begin(), freed.end());
      EXPECT_EQ(std::adjacent_find(freed.begin(), freed.end()), freed.end()) << "a cell reported twice";
      EXPECT_EQ(freed, changed_from(before, free_map(grid), 0)) << "trial " << trial << ", removal " << k;
      EXPECT_TRUE(changed_from(before, free_map(grid), 1).empty()) << "removing never blocks";
    }
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      if (!removed[k]) grid.remove_obstacle(obstacles[k]);
    }
    EXPECT_EQ(free_map(grid), empty) << "all removed: back to the territory alone";
  }
}

}  // namespace
}  // namespace terraclean::planning
