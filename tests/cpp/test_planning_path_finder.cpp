// Condition 3: paths to the start place, exact however coarse the grid.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "random_source.hpp"
#include "terraclean/geometry/sweep.hpp"
#include "terraclean/planning/occupancy_grid.hpp"
#include "terraclean/planning/path_finder.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;

/// Every segment of `path` is clear of every alive disc and inside, tested
/// against all discs one by one.
void expect_exact(const std::vector<Vec2>& path, const ConvexRegion& territory, const std::vector<Disc>& discs,
                  double radius) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_TRUE(geometry::swept_disc_inside(territory, path[i], path[i + 1], radius)) << "segment " << i;
    for (const Disc& disc : discs) {
      EXPECT_GE(geometry::swept_disc_clearance(path[i], path[i + 1], radius, disc), 0.0) << "segment " << i;
    }
  }
}

TEST(OccupancyGrid, FreeCellsLeaveRoomForTheBodyAndHalfADiagonal) {
  const auto territory = ConvexRegion::square({0, 0}, 1.0);
  OccupancyGrid grid;
  grid.reset(territory, 0.1, 0.01);
  EXPECT_EQ(grid.width(), 100);
  EXPECT_EQ(grid.height(), 100);
  EXPECT_TRUE(grid.free(*grid.cell_of({0.0, 0.0})));
  EXPECT_FALSE(grid.free(*grid.cell_of({0.395, 0.0})));
  const Disc can{{0.0, 0.0}, 0.05};
  grid.add_obstacle(can);
  grid.add_obstacle(can);
  EXPECT_FALSE(grid.free(*grid.cell_of({0.1, 0.0})));
  grid.remove_obstacle(can);
  EXPECT_FALSE(grid.free(*grid.cell_of({0.1, 0.0}))) << "still covered once";
  grid.remove_obstacle(can);
  EXPECT_TRUE(grid.free(*grid.cell_of({0.0, 0.0})));
  EXPECT_FALSE(grid.cell_of({0.6, 0.0}));
  EXPECT_THROW(grid.reset(territory, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(grid.reset(territory, 0.1, 1e-5), std::invalid_argument) << "too many cells";
}

TEST(PathFinder, StraightWhenClear) {
  const auto territory = ConvexRegion::circle({0, 0}, 1.0);
  ObjectIndex index;
  index.reset({}, 0.2);
  PathFinder finder;
  finder.reset(territory, 0.1, 0.01);
  const auto path = finder.find({-0.5, 0}, {0.5, 0}, index);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->size(), 2u);
  EXPECT_EQ(finder.searches(), 0u);
}

TEST(PathFinder, AroundObstaclesExactlyAtAnyResolution) {
  test::RandomSource random(11);
  const auto territory = ConvexRegion::square({0, 0}, 2.0);
  int found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Disc> discs;
    for (int i = 0; i < 25; ++i) {
      discs.push_back({{random.uniform(-0.9, 0.9), random.uniform(-0.9, 0.9)}, random.uniform(0.02, 0.08)});
    }
    const Vec2 from(-0.85, random.uniform(-0.8, 0.8));
    const Vec2 to(0.85, random.uniform(-0.8, 0.8));
    ObjectIndex index;
    index.reset(discs, 0.3);
    PathFinder finder;
    const double resolution = std::vector<double>{0.005, 0.02, 0.07}[static_cast<std::size_t>(trial % 3)];
    finder.reset(territory, 0.1, resolution);
    const auto path = finder.find(from, to, index);
    if (!path) {
      continue;
    }
    ++found;
    EXPECT_EQ(path->front(), from);
    EXPECT_EQ(path->back(), to);
    expect_exact(*path, territory, discs, 0.1);
  }
  EXPECT_GT(found, 10);
}

TEST(PathFinder, NoPathIntoAClosedRingAndTheSecondAnswerIsFree) {
  const auto territory = ConvexRegion::circle({0, 0}, 0.5);
  std::vector<Disc> ring;
  for (int k = 0; k < 10; ++k) {
    const double angle = 2 * std::numbers::pi * k / 10;
    ring.push_back({{0.25 * std::cos(angle), 0.25 * std::sin(angle)}, 0.035});
  }
  ObjectIndex index;
  index.reset(ring, 0.3);
  PathFinder finder;
  finder.reset(territory, 0.0992, 0.005);
  EXPECT_FALSE(finder.find({0.0, -0.39}, {0.0, 0.0}, index));
  EXPECT_FALSE(finder.reachable({0.0, -0.39}, {0.0, 0.0}, index));
  EXPECT_FALSE(finder.find({0.0, -0.39}, {0.05, 0.02}, index));
  EXPECT_EQ(finder.expansions(), 0u) << "both answered from the grid's components, without a search";
  // Removing a ring object opens the ring.
  index.remove(0);
  finder.object_removed(ring[0]);
  const auto path = finder.find({0.0, -0.39}, {0.0, 0.0}, index);
  ASSERT_TRUE(path);
  expect_exact(*path, territory, {ring.begin() + 1, ring.end()}, 0.0992);
}

TEST(PathFinder, EndPointThatIsNotAPlaceForTheRobotHasNoPath) {
  const auto territory = ConvexRegion::circle({0, 0}, 0.5);
  const std::vector<Disc> discs{{{0.2, 0.0}, 0.05}};
  ObjectIndex index;
  index.reset(discs, 0.3);
  PathFinder finder;
  finder.reset(territory, 0.1, 0.01);
  EXPECT_FALSE(finder.find({-0.2, 0.0}, {0.25, 0.0}, index));   // on the object
  EXPECT_FALSE(finder.find({-0.2, 0.0}, {0.0, 0.45}, index));   // body leaves the territory
}

}  // namespace
}  // namespace terraclean::planning
