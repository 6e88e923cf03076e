// Condition 3: paths to the start place, exact however coarse the grid. A
// finder that keeps its grid across resets, or is told of objects that left
// or moved, answers as a fresh finder does; reachable() answers as find()
// does. Lengths in metres.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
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

/// Random objects on a territory, kept in an index; `discs` mirrors where
/// each one is now and `alive` whether it is still there.
struct Layout {
  ConvexRegion territory;
  std::vector<Disc> discs;
  std::vector<bool> alive;
  ObjectIndex index;

  Layout(ConvexRegion region, test::RandomSource& random, int count) : territory(std::move(region)) {
    const geometry::Bounds bounds = territory.bounds();
    while (static_cast<int>(discs.size()) < count) {
      const Disc disc{random.in_box(bounds.min, bounds.max), random.uniform(0.02, 0.09)};
      if (territory.contains(disc.center)) discs.push_back(disc);
    }
    alive.assign(discs.size(), true);
    index.reset(discs, 0.3);
  }
  std::vector<Disc> alive_discs() const {
    std::vector<Disc> out;
    for (std::size_t i = 0; i < discs.size(); ++i) {
      if (alive[i]) out.push_back(discs[i]);
    }
    return out;
  }
  Vec2 random_point(test::RandomSource& random) const {
    const geometry::Bounds bounds = territory.bounds();
    for (;;) {
      const Vec2 p = random.in_box(bounds.min, bounds.max);
      if (territory.contains(p)) return p;
    }
  }
  /// Mostly a place where a robot of `body` radius fits (inside, clear of
  /// every alive object), sometimes any point inside.
  Vec2 random_place(test::RandomSource& random, double body) const {
    for (int tries = 0; tries < 200 && random.uniform() < 0.9; ++tries) {
      const Vec2 p = random_point(random);
      bool fits = territory.contains_disc({p, body});
      for (std::size_t i = 0; fits && i < discs.size(); ++i) {
        fits = !alive[i] || (p - discs[i].center).norm() >= body + discs[i].radius;
      }
      if (fits) return p;
    }
    return random_point(random);
  }
};

ConvexRegion layout_territory(int trial) {
  switch (trial % 3) {
    case 0: return ConvexRegion::circle({0.0, 0.0}, 0.8);
    case 1: return ConvexRegion::square({0.2, -0.1}, 1.4);
    default: return ConvexRegion::polygon({{-0.8, -0.5}, {0.9, -0.7}, {0.7, 0.6}, {-0.4, 0.8}});
  }
}

/// What the fresh finder answered.
enum class Answer { none, straight, around };

/// Both finders give the same answer for (from, to), and the paths they
/// give are exact for the objects where they are now.
Answer expect_same_answer(PathFinder& finder, PathFinder& fresh, Layout& layout, const Vec2& from, const Vec2& to,
                        double body, const std::string& what) {
  const auto path = finder.find(from, to, layout.index);
  const auto expected = fresh.find(from, to, layout.index);
  EXPECT_EQ(path.has_value(), expected.has_value())
      << what << ": from (" << from.x() << ", " << from.y() << ") to (" << to.x() << ", " << to.y() << ")";
  EXPECT_EQ(finder.reachable(from, to, layout.index), expected.has_value()) << what;
  const std::vector<Disc> alive = layout.alive_discs();
  for (const auto* found : {&path, &expected}) {
    if (found->has_value()) {
      EXPECT_EQ((*found)->front(), from);
      EXPECT_EQ((*found)->back(), to);
      expect_exact(**found, layout.territory, alive, body);
    }
  }
  EXPECT_EQ(finder.reachable_cells(from, layout.index), fresh.reachable_cells(from, layout.index)) << what;
  return !expected ? Answer::none : expected->size() == 2 ? Answer::straight : Answer::around;
}

TEST(PathFinder, ResetAgainAfterObjectsChangedAnswersAsAFreshFinder) {
  test::RandomSource random(61);
  const double body = 0.0992;
  int answers[3] = {0, 0, 0};  // by Answer
  for (int trial = 0; trial < 9; ++trial) {
    Layout layout(layout_territory(trial), random, 30);
    const double resolution = std::vector<double>{0.01, 0.02, 0.045}[static_cast<std::size_t>(trial / 3)];
    PathFinder kept;
    kept.reset(layout.territory, body, resolution);
    for (int query = 0; query < 10; ++query) {  // builds and uses its grid
      kept.find(layout.random_place(random, body), layout.random_place(random, body), layout.index);
    }
    for (int round = 0; round < 3; ++round) {
      // Objects leave and move (and one moves off the territory) between
      // resets, without the finder being told: reset() must catch up.
      for (int change = 0; change < 6; ++change) {
        const std::size_t i = random.index(layout.discs.size());
        if (change % 3 == 0) {
          layout.index.remove(i);
          layout.alive[i] = false;
        } else {
          const Vec2 to = change == 5 ? Vec2(5.0, 5.0) : layout.random_point(random);
          layout.index.move(i, to);
          layout.discs[i].center = to;
        }
      }
      // The second round resets with an equal copy of the territory.
      const ConvexRegion copy = layout.territory;
      kept.reset(round == 1 ? copy : layout.territory, body, resolution);
      PathFinder fresh;
      fresh.reset(layout.territory, body, resolution);
      for (int query = 0; query < 12; ++query) {
        const Answer answer = expect_same_answer(kept, fresh, layout, layout.random_place(random, body),
                                                 layout.random_place(random, body), body,
                                                 "trial " + std::to_string(trial) + ", round " + std::to_string(round));
        ++answers[static_cast<int>(answer)];
      }
      kept.reset(layout.territory, body, resolution);  // not to keep a reference to `copy`
    }
  }
  EXPECT_GT(answers[0], 30) << "no path";
  EXPECT_GT(answers[2], 30) << "a path around objects";
}

TEST(PathFinder, ReachableAgreesWithFind) {
  test::RandomSource random(62);
  const double body = 0.0992;
  int yes = 0;
  int no = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Layout layout(layout_territory(trial), random, 20 + static_cast<int>(random.index(30)));
    PathFinder finder;
    finder.reset(layout.territory, body, std::vector<double>{0.01, 0.03}[static_cast<std::size_t>(trial % 2)]);
    for (int query = 0; query < 40; ++query) {
      const Vec2 from = layout.random_place(random, body);
      const Vec2 to = layout.random_place(random, body);
      // Either one asked first, so that neither relies on the other's work.
      bool reachable = false;
      bool found = false;
      std::optional<std::vector<Vec2>> path;
      if (query % 2 == 0) {
        reachable = finder.reachable(from, to, layout.index);
        path = finder.find(from, to, layout.index);
      } else {
        path = finder.find(from, to, layout.index);
        reachable = finder.reachable(from, to, layout.index);
      }
      found = path.has_value();
      if (path) expect_exact(*path, layout.territory, layout.alive_discs(), body);
      EXPECT_EQ(reachable, found) << "trial " << trial << ", query " << query;
      (found ? yes : no) += 1;
      // Now and then an object leaves or moves, and the finder is told.
      if (query % 7 == 6) {
        const std::size_t i = random.index(layout.discs.size());
        if (!layout.alive[i]) continue;
        const Disc before = layout.discs[i];
        if (query % 2 == 0) {
          layout.index.remove(i);
          layout.alive[i] = false;
          finder.object_removed(before);
        } else {
          layout.discs[i].center = layout.random_point(random);
          layout.index.move(i, layout.discs[i].center);
          finder.object_moved(before, layout.discs[i]);
        }
      }
    }
  }
  EXPECT_GT(yes, 50);
  EXPECT_GT(no, 50);
}

TEST(PathFinder, ObjectMovedKeepsTheGridConsistent) {
  test::RandomSource random(63);
  const double body = 0.0992;
  for (int trial = 0; trial < 9; ++trial) {
    Layout layout(layout_territory(trial), random, 25);
    const double resolution = std::vector<double>{0.01, 0.02, 0.04}[static_cast<std::size_t>(trial % 3)];
    PathFinder finder;
    finder.reset(layout.territory, body, resolution);
    Vec2 from = layout.random_place(random, body);
    Vec2 to = layout.random_place(random, body);
    finder.find(from, to, layout.index);
    for (int step = 0; step < 15; ++step) {
      const std::size_t i = random.index(layout.discs.size());
      if (!layout.alive[i]) continue;
      const Disc before = layout.discs[i];
      // Moves onto the last path's middle, to anywhere, or out of the way.
      Vec2 target = layout.random_point(random);
      if (const auto path = finder.find(from, to, layout.index); path && step % 3 == 0) {
        target = 0.5 * ((*path)[path->size() / 2] + (*path)[(path->size() - 1) / 2]);
      }
      if (step % 5 == 4) {
        layout.index.remove(i);
        layout.alive[i] = false;
        finder.object_removed(before);
      } else {
        layout.discs[i].center = target;
        layout.index.move(i, target);
        finder.object_moved(before, layout.discs[i]);
      }
      PathFinder fresh;
      fresh.reset(layout.territory, body, resolution);
      const std::string what = "trial " + std::to_string(trial) + ", step " + std::to_string(step);
      expect_same_answer(finder, fresh, layout, from, to, body, what);
      for (int query = 0; query < 4; ++query) {
        expect_same_answer(finder, fresh, layout, layout.random_place(random, body), layout.random_place(random, body),
                           body, what);
      }
      if (step % 4 == 3) {
        from = layout.random_place(random, body);
        to = layout.random_place(random, body);
      }
    }
  }
}

}  // namespace
}  // namespace terraclean::planning
