// FreeComponents against GridAstar and a flood fill written here: on random
// occupancy grids, two cells share a component exactly when A* finds a path
// between them (both 8-connected), and a component's size is the number of
// free cells a flood fill from it reaches. Freeing cells keeps the labels
// exact; blocking cells makes them an over-approximation until the next
// build. Grid sizes are in cells.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "random_source.hpp"
#include "terraclean/planning/free_components.hpp"
#include "terraclean/planning/grid_astar.hpp"

namespace terraclean::planning {
namespace {

/// An owning row-major grid of blocked flags (non-zero: blocked).
struct Cells {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> blocked;

  Cells(int w, int h)
      : width(w), height(h), blocked(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0) {}
  GridView view() const { return {width, height, blocked.data()}; }
  bool on_grid(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
  bool free(int x, int y) const { return on_grid(x, y) && blocked[index(x, y)] == 0; }
  GridCell cell(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width)), static_cast<int>(i / static_cast<std::size_t>(width))};
  }
};

int below(test::RandomSource& random, int n) { return static_cast<int>(random.index(static_cast<std::size_t>(n))); }

/// The cells of a rough blob around (cx, cy): a disc of `radius` cells.
std::vector<std::size_t> blob(const Cells& cells, int cx, int cy, int radius) {
  std::vector<std::size_t> out;
  for (int y = cy - radius; y <= cy + radius; ++y) {
    for (int x = cx - radius; x <= cx + radius; ++x) {
      if (cells.on_grid(x, y) && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius) {
        out.push_back(cells.index(x, y));
      }
    }
  }
  return out;
}

/// A random grid: scattered single blocked cells plus a few blobs and walls,
/// so that there are several components of varied shapes.
Cells random_cells(test::RandomSource& random, int width, int height) {
  Cells cells(width, height);
  const double scatter = random.uniform(0.0, 0.45);
  for (std::uint8_t& b : cells.blocked) {
    b = random.uniform() < scatter ? static_cast<std::uint8_t>(1 + below(random, 255)) : 0;
  }
  const int blobs = below(random, 6);
  for (int k = 0; k < blobs; ++k) {
    for (const std::size_t i : blob(cells, below(random, width), below(random, height), below(random, 5))) {
      cells.blocked[i] = 1;
    }
  }
  if (random.uniform() < 0.5) {  // a wall across the grid, with a gap now and then
    const int x = below(random, width);
    for (int y = 0; y < height; ++y) {
      cells.blocked[cells.index(x, y)] = random.uniform() < 0.9 ? 1 : 0;
    }
  }
  return cells;
}

/// Per cell, the number of its 8-connected component (-1 for a blocked
/// cell), by a breadth-first flood; `sizes` gets each component's cell count.
std::vector<int> flood_labels(const Cells& cells, std::vector<std::size_t>& sizes) {
  std::vector<int> label(cells.blocked.size(), -1);
  sizes.clear();
  std::vector<std::size_t> queue;
  for (std::size_t seed = 0; seed < cells.blocked.size(); ++seed) {
    if (cells.blocked[seed] != 0 || label[seed] != -1) {
      continue;
    }
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    queue.assign(1, seed);
    label[seed] = id;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      ++sizes.back();
      const GridCell c = cells.cell(queue[head]);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = c.x + dx;
          const int y = c.y + dy;
          if (cells.free(x, y) && label[cells.index(x, y)] == -1) {
            label[cells.index(x, y)] = id;
            queue.push_back(cells.index(x, y));
          }
        }
      }
    }
  }
  return label;
}

GridCell random_cell(test::RandomSource& random, const Cells& cells) {
  return {below(random, cells.width), below(random, cells.height)};
}

/// A free cell if one is found in a few tries, else any cell.
GridCell random_free_cell(test::RandomSource& random, const Cells& cells) {
  GridCell c = random_cell(random, cells);
  for (int tries = 0; tries < 20 && !cells.free(c.x, c.y); ++tries) {
    c = random_cell(random, cells);
  }
  return c;
}

/// How often the pairs checked were connected, and free but not connected.
struct PairCounts {
  int connected = 0;
  int separated = 0;
};

/// Checks the labels against A* for `pairs` random pairs and against the
/// flood for every cell's component size. With `exact` false, only that
/// may_connect() never denies a pair A* connects.
void expect_matches_astar(FreeComponents& components, const Cells& cells, test::RandomSource& random, int pairs,
                          bool exact, PairCounts* counts = nullptr) {
  GridAstar astar;
  std::vector<std::size_t> sizes;
  const std::vector<int> label = flood_labels(cells, sizes);
  for (int k = 0; k < pairs; ++k) {
    // Mostly free ends, so that the interesting answers are common.
    const GridCell a = k % 5 == 0 ? random_cell(random, cells) : random_free_cell(random, cells);
    const GridCell b = k % 7 == 0 ? random_cell(random, cells) : random_free_cell(random, cells);
    const bool connected = astar.find_path(cells.view(), a, b).found;
    const bool may = components.may_connect(cells.view(), a, b);
    if (counts != nullptr) {
      counts->connected += connected ? 1 : 0;
      counts->separated += !connected && cells.free(a.x, a.y) && cells.free(b.x, b.y) ? 1 : 0;
    }
    if (exact) {
      ASSERT_EQ(may, connected) << "cells (" << a.x << ", " << a.y << ") and (" << b.x << ", " << b.y << ")";
    } else {
      ASSERT_TRUE(may || !connected) << "denied a connected pair (" << a.x << ", " << a.y << ") and (" << b.x
                                     << ", " << b.y << ")";
      if (!cells.free(a.x, a.y) || !cells.free(b.x, b.y)) {
        ASSERT_FALSE(may) << "a blocked end is never connected";
      }
    }
    // The flood agrees with A* (so it is a fair reference for the sizes).
    const bool same_flood = cells.free(a.x, a.y) && cells.free(b.x, b.y) &&
                            label[cells.index(a.x, a.y)] == label[cells.index(b.x, b.y)];
    ASSERT_EQ(same_flood, connected);
  }
  if (!exact) {
    return;
  }
  for (std::size_t i = 0; i < cells.blocked.size(); ++i) {
    const GridCell c = cells.cell(i);
    const std::size_t expected = label[i] < 0 ? 0 : sizes[static_cast<std::size_t>(label[i])];
    ASSERT_EQ(components.component_size(cells.view(), c), expected) << "cell (" << c.x << ", " << c.y << ")";
  }
}

TEST(FreeComponents, ConnectsExactlyWhatAstarConnects) {
  test::RandomSource random(101);
  PairCounts counts;
  for (int trial = 0; trial < 120; ++trial) {
    const Cells cells = random_cells(random, 1 + below(random, 40), 1 + below(random, 40));
    FreeComponents components;
    EXPECT_FALSE(components.built());
    components.build(cells.view());
    EXPECT_TRUE(components.built());
    EXPECT_TRUE(components.exact());
    expect_matches_astar(components, cells, random, 150, true, &counts);
    if (::testing::Test::HasFatalFailure()) {
      return;
    }
  }
  // Both answers were asked often enough to mean something.
  EXPECT_GT(counts.connected, 2000);
  EXPECT_GT(counts.separated, 2000);
}

TEST(FreeComponents, DiagonalStepsBetweenBlockedNeighboursConnect) {
  // A diagonal of free cells in a blocked grid is one component, as A*
  // walks it; a free cell apart from it is not joined.
  Cells cells(6, 6);
  std::fill(cells.blocked.begin(), cells.blocked.end(), 1);
  for (int k = 0; k < 6; ++k) {
    cells.blocked[cells.index(k, k)] = 0;
  }
  cells.blocked[cells.index(5, 0)] = 0;
  FreeComponents components;
  components.build(cells.view());
  EXPECT_TRUE(components.may_connect(cells.view(), {0, 0}, {5, 5}));
  EXPECT_EQ(components.component_size(cells.view(), {2, 2}), 6u);
  EXPECT_FALSE(components.may_connect(cells.view(), {0, 0}, {5, 0}));
  EXPECT_EQ(components.component_size(cells.view(), {5, 0}), 1u);
  EXPECT_EQ(components.component_size(cells.view(), {1, 0}), 0u) << "blocked";
  EXPECT_FALSE(components.may_connect(cells.view(), {1, 0}, {1, 0})) << "a blocked cell reaches nothing";
  EXPECT_TRUE(components.may_connect(cells.view(), {3, 3}, {3, 3}));
  EXPECT_FALSE(components.may_connect(cells.view(), {0, 0}, {6, 6})) << "off the grid";
  EXPECT_FALSE(components.may_connect(cells.view(), {-1, 0}, {0, 0})) << "off the grid";
  // The other diagonal sense, rising to the left.
  Cells rising(6, 6);
  std::fill(rising.blocked.begin(), rising.blocked.end(), 1);
  for (int k = 0; k < 6; ++k) {
    rising.blocked[rising.index(5 - k, k)] = 0;
  }
  components.build(rising.view());
  EXPECT_TRUE(components.may_connect(rising.view(), {5, 0}, {0, 5}));
  EXPECT_EQ(components.component_size(rising.view(), {3, 2}), 6u);
}

TEST(FreeComponents, AllFreeAndAllBlockedGrids) {
  Cells open(17, 9);
  FreeComponents components;
  components.build(open.view());
  EXPECT_TRUE(components.may_connect(open.view(), {0, 0}, {16, 8}));
  EXPECT_EQ(components.component_size(open.view(), {4, 4}), 17u * 9u);
  Cells closed(5, 5);
  std::fill(closed.blocked.begin(), closed.blocked.end(), 1);
  components.build(closed.view());
  EXPECT_TRUE(components.exact());
  EXPECT_FALSE(components.may_connect(closed.view(), {0, 0}, {0, 0}));
  EXPECT_EQ(components.component_size(closed.view(), {2, 2}), 0u);
}

TEST(FreeComponents, FreedCellsKeepTheLabelsExact) {
  // Obstacles leave one by one: their cells are set free in the buffer and
  // reported; the labels must join what is now connected, and nothing else.
  test::RandomSource random(202);
  for (int trial = 0; trial < 60; ++trial) {
    Cells cells = random_cells(random, 5 + below(random, 35), 5 + below(random, 35));
    FreeComponents components;
    components.build(cells.view());
    for (int removal = 0; removal < 8; ++removal) {
      // Free a blob (only its blocked cells change), or a few single cells.
      std::vector<std::size_t> area =
          removal % 3 == 2 ? std::vector<std::size_t>{cells.index(below(random, cells.width), below(random, cells.height)),
                                                      cells.index(below(random, cells.width), below(random, cells.height))}
                           : blob(cells, below(random, cells.width), below(random, cells.height), 1 + below(random, 4));
      std::vector<std::size_t> freed;
      for (const std::size_t i : area) {
        if (cells.blocked[i] != 0) {
          cells.blocked[i] = 0;
          freed.push_back(i);
        }
      }
      components.cells_freed(cells.view(), freed);
      EXPECT_TRUE(components.exact());
      expect_matches_astar(components, cells, random, 60, true);
      if (::testing::Test::HasFatalFailure()) {
        return;
      }
    }
  }
}

TEST(FreeComponents, FreeingNothingChangesNothing) {
  test::RandomSource random(203);
  const Cells cells = random_cells(random, 20, 20);
  FreeComponents components;
  components.build(cells.view());
  components.cells_freed(cells.view(), {});
  components.cells_blocked({});
  EXPECT_TRUE(components.exact()) << "blocking no cell keeps the labels exact";
  expect_matches_astar(components, cells, random, 100, true);
}

TEST(FreeComponents, BlockedCellsOverApproximateUntilTheNextBuild) {
  // Obstacles arrive: the labels may still join what a new wall splits, but
  // never deny a pair that A* connects; a build makes them exact again.
  test::RandomSource random(303);
  for (int trial = 0; trial < 60; ++trial) {
    Cells cells = random_cells(random, 5 + below(random, 35), 5 + below(random, 35));
    FreeComponents components;
    components.build(cells.view());
    for (int arrival = 0; arrival < 6; ++arrival) {
      std::vector<std::size_t> area;
      if (arrival % 2 == 0) {
        area = blob(cells, below(random, cells.width), below(random, cells.height), 1 + below(random, 3));
      } else {  // a wall that may cut a component in two
        const int x = below(random, cells.width);
        for (int y = 0; y < cells.height; ++y) area.push_back(cells.index(x, y));
      }
      std::vector<std::size_t> newly;
      for (const std::size_t i : area) {
        if (cells.blocked[i] == 0) {
          cells.blocked[i] = 1;
          newly.push_back(i);
        }
      }
      components.cells_blocked(newly);
      if (!newly.empty()) {
        EXPECT_FALSE(components.exact());
      }
      expect_matches_astar(components, cells, random, 60, false);
      if (::testing::Test::HasFatalFailure()) {
        return;
      }
      // Some cells free again: still never a false "no".
      if (arrival == 3) {
        std::vector<std::size_t> freed;
        for (const std::size_t i : blob(cells, below(random, cells.width), below(random, cells.height), 2)) {
          if (cells.blocked[i] != 0) {
            cells.blocked[i] = 0;
            freed.push_back(i);
          }
        }
        components.cells_freed(cells.view(), freed);
        expect_matches_astar(components, cells, random, 60, false);
        if (::testing::Test::HasFatalFailure()) {
          return;
        }
      }
    }
    components.build(cells.view());
    EXPECT_TRUE(components.exact());
    expect_matches_astar(components, cells, random, 100, true);
    if (::testing::Test::HasFatalFailure()) {
      return;
    }
  }
}

TEST(FreeComponents, SplitByAWallIsDeniedOnlyAfterABuild) {
  // A 9 x 5 open grid, then a full wall at x = 4: the halves are no longer
  // connected. The labels may say "maybe" until rebuilt, then say no.
  Cells cells(9, 5);
  FreeComponents components;
  components.build(cells.view());
  std::vector<std::size_t> wall;
  for (int y = 0; y < 5; ++y) {
    cells.blocked[cells.index(4, y)] = 1;
    wall.push_back(cells.index(4, y));
  }
  components.cells_blocked(wall);
  EXPECT_FALSE(components.exact());
  EXPECT_FALSE(components.may_connect(cells.view(), {4, 2}, {0, 0})) << "a wall cell is blocked";
  GridAstar astar;
  EXPECT_FALSE(astar.find_path(cells.view(), {0, 0}, {8, 4}).found);
  components.build(cells.view());
  EXPECT_TRUE(components.exact());
  EXPECT_FALSE(components.may_connect(cells.view(), {0, 0}, {8, 4}));
  EXPECT_EQ(components.component_size(cells.view(), {0, 0}), 20u);
  // Opening one wall cell joins the halves again, exactly.
  cells.blocked[cells.index(4, 0)] = 0;
  const std::size_t opened[] = {cells.index(4, 0)};
  components.cells_freed(cells.view(), opened);
  EXPECT_TRUE(components.exact());
  EXPECT_TRUE(components.may_connect(cells.view(), {0, 4}, {8, 4}));
  EXPECT_EQ(components.component_size(cells.view(), {8, 4}), 41u);
}

TEST(FreeComponents, SizeIsWhatAFailedSearchReaches) {
  // After a search that finds no path between two free cells, GridAstar's
  // reached() marks exactly the start's component: its count is the size.
  test::RandomSource random(404);
  GridAstar astar;
  int compared = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const Cells cells = random_cells(random, 3 + below(random, 30), 3 + below(random, 30));
    FreeComponents components;
    components.build(cells.view());
    for (int k = 0; k < 20; ++k) {
      const GridCell a = random_free_cell(random, cells);
      const GridCell b = random_free_cell(random, cells);
      if (!cells.free(a.x, a.y) || !cells.free(b.x, b.y) || astar.find_path(cells.view(), a, b).found) {
        continue;
      }
      std::size_t reached = 0;
      for (std::size_t i = 0; i < cells.blocked.size(); ++i) {
        reached += astar.reached(cells.cell(i)) ? 1 : 0;
      }
      EXPECT_EQ(components.component_size(cells.view(), a), reached);
      ++compared;
    }
  }
  EXPECT_GT(compared, 50);
}

}  // namespace
}  // namespace terraclean::planning
