// GridAstar against two references written here, sharing no code with it: a
// Dijkstra search for the optimal cost, and a plain A* over a std::set that
// pops in the documented order (smaller f, larger g, smaller cell index), for
// the exact path and expansion count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <queue>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "terraclean/planning/grid_astar.hpp"

namespace {

using terraclean::planning::AstarOptions;
using terraclean::planning::GridAstar;
using terraclean::planning::GridCell;
using terraclean::planning::GridPath;
using terraclean::planning::GridView;

constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kDiagonalCosts[] = {1.0, kSqrt2, 1.5, 2.0};

/// splitmix64: the same numbers on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t state_;
};

/// An owning occupancy grid; '#' is blocked in the text form.
struct Grid {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> cells;

  Grid(int w, int h) : width(w), height(h), cells(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0) {}
  explicit Grid(const std::vector<std::string>& rows)
      : Grid(static_cast<int>(rows.front().size()), static_cast<int>(rows.size())) {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) set(x, y, rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '#');
    }
  }
  GridView view() const { return {width, height, cells.data()}; }
  bool inside(GridCell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  std::size_t index(GridCell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.x);
  }
  bool blocked(GridCell c) const { return cells[index(c)] != 0; }
  bool free(GridCell c) const { return inside(c) && !blocked(c); }
  void set(int x, int y, bool b) { cells[index({x, y})] = b ? 1 : 0; }
};

Grid random_grid(Random& random, int width, int height, double density) {
  Grid grid(width, height);
  // Any nonzero byte is an obstacle, not only 1.
  for (std::uint8_t& c : grid.cells) c = random.uniform() < density ? static_cast<std::uint8_t>(1 + random.below(255)) : 0;
  return grid;
}

GridCell random_cell(Random& random, const Grid& grid) { return {random.below(grid.width), random.below(grid.height)}; }

std::vector<GridCell> neighbours(const Grid& grid, GridCell c) {
  std::vector<GridCell> out;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const GridCell n{c.x + dx, c.y + dy};
      if ((dx != 0 || dy != 0) && grid.free(n)) out.push_back(n);
    }
  }
  return out;
}

double step_cost(GridCell a, GridCell b, double diagonal) { return a.x != b.x && a.y != b.y ? diagonal : 1.0; }

/// Optimal cost by Dijkstra (infinity when unreachable or an end is not free).
double dijkstra_cost(const Grid& grid, GridCell start, GridCell goal, double diagonal) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!grid.free(start) || !grid.free(goal)) return kInf;
  std::vector<double> dist(grid.cells.size(), kInf);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[grid.index(start)] = 0.0;
  queue.push({0.0, grid.index(start)});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    const GridCell c{static_cast<int>(i % static_cast<std::size_t>(grid.width)),
                     static_cast<int>(i / static_cast<std::size_t>(grid.width))};
    if (c == goal) return d;
    for (const GridCell n : neighbours(grid, c)) {
      const double nd = d + step_cost(c, n, diagonal);
      if (nd < dist[grid.index(n)]) {
        dist[grid.index(n)] = nd;
        queue.push({nd, grid.index(n)});
      }
    }
  }
  return kInf;
}

/// The free cells 8-connected to `start`, by flood fill.
std::vector<bool> component(const Grid& grid, GridCell start) {
  std::vector<bool> seen(grid.cells.size(), false);
  if (!grid.free(start)) return seen;
  std::vector<GridCell> stack{start};
  seen[grid.index(start)] = true;
  while (!stack.empty()) {
    const GridCell c = stack.back();
    stack.pop_back();
    for (const GridCell n : neighbours(grid, c)) {
      if (!seen[grid.index(n)]) {
        seen[grid.index(n)] = true;
        stack.push_back(n);
      }
    }
  }
  return seen;
}

/// A* as documented, the slow and obvious way: the open set is a std::set
/// ordered by (f, -float(g), index) with f = g + h in double, h the octile
/// distance (dmax - dmin) + diagonal dmin; a cell's entry is replaced only
/// when g strictly improves; closed cells are final.
struct ReferenceResult {
  bool found = false;
  std::vector<GridCell> cells;
  std::size_t expansions = 0;
};
ReferenceResult reference_astar(const Grid& grid, GridCell start, GridCell goal, double diagonal,
                                std::size_t max_expansions = 0) {
  ReferenceResult result;
  if (!grid.free(start) || !grid.free(goal)) return result;
  // The documented order: costs in whole units of 2^-16 straight steps.
  constexpr double kUnits = 65536.0;
  const double diagonal_units = std::round(diagonal * kUnits);
  const auto h = [&](GridCell c) {
    const int dx = std::abs(c.x - goal.x);
    const int dy = std::abs(c.y - goal.y);
    const int dmin = std::min(dx, dy);
    const int dmax = std::max(dx, dy);
    return kUnits * static_cast<double>(dmax - dmin) + diagonal_units * static_cast<double>(dmin);
  };
  const auto unit_cost = [&](GridCell a, GridCell b) { return a.x != b.x && a.y != b.y ? diagonal_units : kUnits; };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> g(grid.cells.size(), kInf);
  std::vector<bool> closed(grid.cells.size(), false);
  std::vector<std::size_t> parent(grid.cells.size(), 0);
  using Key = std::tuple<double, float, std::size_t>;
  const auto key = [&](std::size_t i, GridCell c) { return Key{g[i] + h(c), -static_cast<float>(g[i]), i}; };
  std::set<Key> open;
  g[grid.index(start)] = 0.0;
  open.insert(key(grid.index(start), start));
  while (!open.empty()) {
    const std::size_t i = std::get<2>(*open.begin());
    open.erase(open.begin());
    closed[i] = true;
    ++result.expansions;
    const GridCell c{static_cast<int>(i % static_cast<std::size_t>(grid.width)),
                     static_cast<int>(i / static_cast<std::size_t>(grid.width))};
    if (c == goal) {
      result.found = true;
      for (std::size_t j = i;; j = parent[j]) {
        result.cells.insert(result.cells.begin(), GridCell{static_cast<int>(j % static_cast<std::size_t>(grid.width)),
                                                           static_cast<int>(j / static_cast<std::size_t>(grid.width))});
        if (j == grid.index(start)) break;
      }
      return result;
    }
    if (max_expansions != 0 && result.expansions >= max_expansions) return result;
    for (const GridCell n : neighbours(grid, c)) {
      const std::size_t j = grid.index(n);
      if (closed[j]) continue;
      const double ng = g[i] + unit_cost(c, n);
      if (!(ng < g[j])) continue;
      if (g[j] != kInf) open.erase(key(j, n));
      g[j] = ng;
      parent[j] = i;
      open.insert(key(j, n));
    }
  }
  return result;
}

/// The path is a chain of free, 8-adjacent cells from start to goal, and
/// its cost is what it says.
void expect_valid_path(const Grid& grid, const GridPath& path, GridCell start, GridCell goal, double diagonal) {
  ASSERT_TRUE(path.found);
  ASSERT_FALSE(path.cells.empty());
  EXPECT_EQ(path.cells.front(), start);
  EXPECT_EQ(path.cells.back(), goal);
  std::size_t straight = 0;
  std::size_t diagonals = 0;
  for (std::size_t k = 0; k < path.cells.size(); ++k) {
    ASSERT_TRUE(grid.free(path.cells[k])) << "cell " << k << " is blocked or outside";
    if (k == 0) continue;
    const int dx = std::abs(path.cells[k].x - path.cells[k - 1].x);
    const int dy = std::abs(path.cells[k].y - path.cells[k - 1].y);
    ASSERT_TRUE(std::max(dx, dy) == 1) << "step " << k << " is not to a neighbour";
    (dx != 0 && dy != 0 ? diagonals : straight) += 1;
  }
  EXPECT_DOUBLE_EQ(path.cost, static_cast<double>(straight) + diagonal * static_cast<double>(diagonals));
}

AstarOptions with_diagonal(double diagonal, std::size_t max_expansions = 0) {
  AstarOptions options;
  options.diagonal_cost = diagonal;
  options.max_expansions = max_expansions;
  return options;
}

// --- Simple cases -----------------------------------------------------------

TEST(GridAstar, StraightLine) {
  const Grid grid(8, 3);
  GridAstar astar;
  const GridPath path = astar.find_path(grid.view(), {0, 1}, {7, 1});
  expect_valid_path(grid, path, {0, 1}, {7, 1}, kSqrt2);
  EXPECT_DOUBLE_EQ(path.cost, 7.0);
  ASSERT_EQ(path.cells.size(), 8u);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(path.cells[static_cast<std::size_t>(x)], (GridCell{x, 1}));
  // With Chebyshev lengths the cost is the same and the path as short.
  const GridPath chebyshev = astar.find_path(grid.view(), {0, 1}, {7, 1}, with_diagonal(1.0));
  expect_valid_path(grid, chebyshev, {0, 1}, {7, 1}, 1.0);
  EXPECT_DOUBLE_EQ(chebyshev.cost, 7.0);
  EXPECT_EQ(chebyshev.cells.size(), 8u);
}

TEST(GridAstar, CopiesAndMovesCarryTheirOwnSearch) {
  const Grid walled({"..#.....",
                     "..#..#..",
                     "..#..#..",
                     ".....#.."});
  GridAstar astar;
  EXPECT_FALSE(astar.reached({0, 0}));  // nothing searched yet
  const GridPath path = astar.find_path(walled.view(), {0, 0}, {7, 0});
  ASSERT_TRUE(path.found);
  GridAstar copy(astar);
  EXPECT_EQ(copy.reached({7, 0}), astar.reached({7, 0}));
  const GridPath again = copy.find_path(walled.view(), {0, 0}, {7, 0});
  EXPECT_EQ(again.cells, path.cells);
  EXPECT_TRUE(astar.reached({7, 0}));  // the copy's search left the original's alone
  GridAstar moved(std::move(astar));
  EXPECT_TRUE(moved.reached({7, 0}));
  astar = GridAstar();  // a moved-from search is assigned a fresh one, and works
  EXPECT_EQ(astar.find_path(walled.view(), {0, 0}, {7, 0}).cells, path.cells);
}

TEST(GridAstar, Diagonal) {
  const Grid grid(6, 6);
  GridAstar astar;
  for (const double diagonal : kDiagonalCosts) {
    const GridPath path = astar.find_path(grid.view(), {0, 0}, {5, 5}, with_diagonal(diagonal));
    expect_valid_path(grid, path, {0, 0}, {5, 5}, diagonal);
    EXPECT_DOUBLE_EQ(path.cost, 5.0 * diagonal);
    if (diagonal < 2.0) {  // at 2 a staircase costs the same
      ASSERT_EQ(path.cells.size(), 6u);
      for (int k = 0; k < 6; ++k) EXPECT_EQ(path.cells[static_cast<std::size_t>(k)], (GridCell{k, k}));
    }
  }
}

TEST(GridAstar, AroundAWall) {
  const Grid grid({
      "...#...",
      "...#...",
      "...#...",
      "...#...",
      "...#...",
      "...#...",
      ".......",
  });
  GridAstar astar;
  const GridPath path = astar.find_path(grid.view(), {0, 0}, {6, 0});
  expect_valid_path(grid, path, {0, 0}, {6, 0}, kSqrt2);
  // Through the one gap, (3, 6): 3 diagonal and 3 straight steps each way.
  EXPECT_NEAR(path.cost, 6.0 + 6.0 * kSqrt2, 1e-12);
  bool through_gap = false;
  for (const GridCell c : path.cells) through_gap |= c == GridCell{3, 6};
  EXPECT_TRUE(through_gap);
}

TEST(GridAstar, DiagonalStepsCutCorners) {
  // The only way through is diagonal, between two blocked cells.
  const Grid grid({
      ".#",
      "#.",
  });
  GridAstar astar;
  const GridPath path = astar.find_path(grid.view(), {0, 0}, {1, 1});
  expect_valid_path(grid, path, {0, 0}, {1, 1}, kSqrt2);
  EXPECT_EQ(path.cells.size(), 2u);
}

TEST(GridAstar, NoPathOutOfAnEnclosure) {
  Grid grid(12, 10);
  for (int x = 2; x <= 8; ++x) {
    grid.set(x, 2, true);
    grid.set(x, 7, true);
  }
  for (int y = 2; y <= 7; ++y) {
    grid.set(2, y, true);
    grid.set(8, y, true);
  }
  const std::vector<bool> inside = component(grid, {5, 5});
  std::size_t inside_count = 0;
  for (const bool b : inside) inside_count += b ? 1 : 0;
  ASSERT_EQ(inside_count, 5u * 4u);
  for (const double diagonal : kDiagonalCosts) {
    GridAstar astar;
    const GridPath path = astar.find_path(grid.view(), {5, 5}, {11, 9}, with_diagonal(diagonal));
    EXPECT_FALSE(path.found);
    EXPECT_TRUE(path.cells.empty());
    EXPECT_EQ(path.cost, 0.0);
    EXPECT_EQ(path.expansions, inside_count);
    for (int y = 0; y < grid.height; ++y) {
      for (int x = 0; x < grid.width; ++x) {
        EXPECT_EQ(astar.reached({x, y}), inside[grid.index({x, y})]) << "(" << x << ", " << y << ")";
      }
    }
    // And the other way round: out of everything else, not into the box.
    const GridPath in = astar.find_path(grid.view(), {0, 0}, {5, 5}, with_diagonal(diagonal));
    EXPECT_FALSE(in.found);
    EXPECT_EQ(in.expansions, static_cast<std::size_t>(12 * 10) - inside_count - 2 * 7 - 2 * 4);
  }
}

TEST(GridAstar, StartIsGoal) {
  const Grid grid(5, 5);
  for (const double diagonal : kDiagonalCosts) {
    GridAstar astar;
    const GridPath path = astar.find_path(grid.view(), {2, 3}, {2, 3}, with_diagonal(diagonal));
    ASSERT_TRUE(path.found);
    ASSERT_EQ(path.cells.size(), 1u);
    EXPECT_EQ(path.cells[0], (GridCell{2, 3}));
    EXPECT_EQ(path.cost, 0.0);
    EXPECT_EQ(path.expansions, 1u);
    EXPECT_TRUE(astar.reached({2, 3}));
    EXPECT_FALSE(astar.reached({2, 2}));
  }
}

TEST(GridAstar, BlockedStartOrGoal) {
  Grid grid(6, 6);
  grid.set(0, 0, true);
  grid.set(5, 5, true);
  for (const double diagonal : kDiagonalCosts) {
    GridAstar astar;
    ASSERT_TRUE(astar.find_path(grid.view(), {1, 1}, {4, 4}, with_diagonal(diagonal)).found);
    for (const auto& [start, goal] : {std::pair{GridCell{0, 0}, GridCell{3, 3}}, std::pair{GridCell{3, 3}, GridCell{5, 5}},
                                      std::pair{GridCell{0, 0}, GridCell{0, 0}}}) {
      const GridPath path = astar.find_path(grid.view(), start, goal, with_diagonal(diagonal));
      EXPECT_FALSE(path.found);
      EXPECT_TRUE(path.cells.empty());
      EXPECT_EQ(path.expansions, 0u);
      // Nothing is left over from the search before.
      EXPECT_FALSE(astar.reached({1, 1}));
      EXPECT_FALSE(astar.reached({3, 3}));
    }
  }
}

TEST(GridAstar, OutOfRange) {
  const Grid grid(4, 3);
  GridAstar astar;
  const GridCell outside[] = {{-1, 0}, {0, -1}, {4, 0}, {0, 3}, {std::numeric_limits<int>::min(), 0},
                              {std::numeric_limits<int>::max(), std::numeric_limits<int>::max()}};
  for (const GridCell c : outside) {
    for (const double diagonal : kDiagonalCosts) {
      for (const auto& [start, goal] : {std::pair{c, GridCell{1, 1}}, std::pair{GridCell{1, 1}, c}}) {
        const GridPath path = astar.find_path(grid.view(), start, goal, with_diagonal(diagonal));
        EXPECT_FALSE(path.found);
        EXPECT_EQ(path.expansions, 0u);
      }
    }
    EXPECT_FALSE(astar.reached(c));
  }
}

TEST(GridAstar, RejectsBadArguments) {
  const Grid grid(3, 3);
  GridAstar astar;
  EXPECT_THROW(astar.find_path({0, 3, grid.cells.data()}, {0, 0}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(astar.find_path({3, 0, grid.cells.data()}, {0, 0}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(astar.find_path({-3, 3, grid.cells.data()}, {0, 0}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(astar.find_path({0, 0, nullptr}, {0, 0}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(astar.find_path({3, 3, nullptr}, {0, 0}, {1, 1}), std::invalid_argument);
  // More cells than 32-bit indices can name: refused before any is read.
  EXPECT_THROW(astar.find_path({70000, 70000, grid.cells.data()}, {0, 0}, {1, 1}), std::invalid_argument);
  for (const double diagonal : {0.0, 0.99, 2.01, -1.0, std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(astar.find_path(grid.view(), {0, 0}, {2, 2}, with_diagonal(diagonal)), std::invalid_argument)
        << diagonal;
  }
  EXPECT_TRUE(astar.find_path(grid.view(), {0, 0}, {2, 2}).found);
}

TEST(GridAstar, OneRowAndOneColumnGrids) {
  for (const double diagonal : kDiagonalCosts) {
    GridAstar astar;
    const Grid row(9, 1);
    const GridPath along = astar.find_path(row.view(), {8, 0}, {0, 0}, with_diagonal(diagonal));
    expect_valid_path(row, along, {8, 0}, {0, 0}, diagonal);
    EXPECT_EQ(along.cost, 8.0);
    const Grid column(1, 9);
    const GridPath down = astar.find_path(column.view(), {0, 1}, {0, 7}, with_diagonal(diagonal));
    expect_valid_path(column, down, {0, 1}, {0, 7}, diagonal);
    EXPECT_EQ(down.cost, 6.0);
    EXPECT_EQ(down.expansions, 7u);
    EXPECT_TRUE(astar.reached({0, 4}));
    EXPECT_FALSE(astar.reached({0, 8}));
  }
}

// --- Against the references ---------------------------------------------------

/// Random grids of many shapes and densities, with ends that may be blocked.
struct Case {
  Grid grid;
  GridCell start;
  GridCell goal;
};
Case random_case(std::uint64_t seed) {
  Random random(seed);
  const bool big = seed % 7 == 0;
  const int width = big ? 60 + random.below(100) : 1 + random.below(40);
  const int height = big ? 60 + random.below(100) : 1 + random.below(40);
  const double densities[] = {0.0, 0.05, 0.15, 0.27, 0.35, 0.45, 0.6};
  Case c{random_grid(random, width, height, densities[random.below(7)]), {}, {}};
  c.start = random_cell(random, c.grid);
  c.goal = random_cell(random, c.grid);
  if (seed % 3 != 0) {  // mostly free ends
    c.grid.set(c.start.x, c.start.y, false);
    c.grid.set(c.goal.x, c.goal.y, false);
  }
  return c;
}

TEST(GridAstar, OptimalAndInTheDocumentedOrderOnRandomGrids) {
  GridAstar astar;  // one instance throughout: its buffers are reused
  std::size_t found = 0;
  std::size_t not_found = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const Case c = random_case(seed);
    for (const double diagonal : kDiagonalCosts) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", diagonal cost " + std::to_string(diagonal));
      const GridPath path = astar.find_path(c.grid.view(), c.start, c.goal, with_diagonal(diagonal));
      const double optimal = dijkstra_cost(c.grid, c.start, c.goal, diagonal);
      ASSERT_EQ(path.found, std::isfinite(optimal));
      const ReferenceResult reference = reference_astar(c.grid, c.start, c.goal, diagonal);
      EXPECT_EQ(path.expansions, reference.expansions);
      if (!path.found) {
        ++not_found;
        EXPECT_TRUE(path.cells.empty());
        // reached() is then the start's component, or empty when the search
        // did not run (an end blocked).
        const bool ran = c.grid.free(c.start) && c.grid.free(c.goal);
        EXPECT_EQ(ran, path.expansions > 0);
        const std::vector<bool> expected = ran ? component(c.grid, c.start) : std::vector<bool>(c.grid.cells.size());
        std::size_t mismatches = 0;
        for (int y = 0; y < c.grid.height; ++y) {
          for (int x = 0; x < c.grid.width; ++x) mismatches += astar.reached({x, y}) != expected[c.grid.index({x, y})];
        }
        EXPECT_EQ(mismatches, 0u);
        continue;
      }
      ++found;
      expect_valid_path(c.grid, path, c.start, c.goal, diagonal);
      // Optimal up to the rounding of the diagonal to 2^-16 steps.
      EXPECT_NEAR(path.cost, optimal, 1e-9 * std::max(1.0, optimal) + 0x1p-17 * static_cast<double>(path.cells.size()));
      EXPECT_EQ(path.cells, reference.cells);
      EXPECT_TRUE(astar.reached(c.start));
      EXPECT_TRUE(astar.reached(c.goal));
    }
  }
  // Both outcomes are well represented.
  EXPECT_GT(found, 600u);
  EXPECT_GT(not_found, 200u);
}

TEST(GridAstar, LargeOpenAndClutteredGrids) {
  // Long searches: big buckets and heaps, runs of free cells, every code path.
  GridAstar astar;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Random random(1000 + seed);
    const int n = 200 + 40 * static_cast<int>(seed);
    const Grid grid = random_grid(random, n, n - 17, seed % 2 == 0 ? 0.08 : 0.3);
    Grid open = grid;
    const GridCell start{random.below(10), random.below(10)};
    const GridCell goal{n - 1 - random.below(10), n - 18 - random.below(10)};
    open.set(start.x, start.y, false);
    open.set(goal.x, goal.y, false);
    for (const double diagonal : {1.0, kSqrt2}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", diagonal cost " + std::to_string(diagonal));
      const GridPath path = astar.find_path(open.view(), start, goal, with_diagonal(diagonal));
      const double optimal = dijkstra_cost(open, start, goal, diagonal);
      ASSERT_EQ(path.found, std::isfinite(optimal));
      if (!path.found) continue;
      expect_valid_path(open, path, start, goal, diagonal);
      EXPECT_NEAR(path.cost, optimal, 1e-9 * optimal);
      const ReferenceResult reference = reference_astar(open, start, goal, diagonal);
      EXPECT_EQ(path.expansions, reference.expansions);
      EXPECT_EQ(path.cells, reference.cells);
    }
  }
}

// --- Determinism, reuse, limits -------------------------------------------------

TEST(GridAstar, SamePathTwiceAndAfterAnotherGrid) {
  Random random(77);
  const Grid grid = random_grid(random, 90, 70, 0.25);
  Grid first = grid;
  first.set(0, 0, false);
  first.set(89, 69, false);
  const Grid other = random_grid(random, 150, 160, 0.2);
  for (const double diagonal : kDiagonalCosts) {
    GridAstar astar;
    const GridPath a = astar.find_path(first.view(), {0, 0}, {89, 69}, with_diagonal(diagonal));
    const GridPath b = astar.find_path(first.view(), {0, 0}, {89, 69}, with_diagonal(diagonal));
    // A bigger grid in between (the buffers grow), then a failed search,
    // then the other diagonal costs' search mode.
    astar.find_path(other.view(), {3, 4}, {140, 150}, with_diagonal(diagonal));
    astar.find_path(first.view(), {-1, 0}, {3, 3}, with_diagonal(diagonal));
    astar.find_path(other.view(), {3, 4}, {140, 150}, with_diagonal(diagonal == 1.0 ? kSqrt2 : 1.0));
    const GridPath c = astar.find_path(first.view(), {0, 0}, {89, 69}, with_diagonal(diagonal));
    const GridPath fresh = GridAstar().find_path(first.view(), {0, 0}, {89, 69}, with_diagonal(diagonal));
    for (const GridPath* p : {&b, &c, &fresh}) {
      EXPECT_EQ(p->found, a.found);
      EXPECT_EQ(p->cells, a.cells);
      EXPECT_EQ(p->cost, a.cost);
      EXPECT_EQ(p->expansions, a.expansions);
    }
  }
}

TEST(GridAstar, ManySearchesWithOneInstance) {
  // Past the unit-step marks' tag range (1023 searches), which is swept
  // clean: results stay those of a fresh instance.
  Random random(5);
  const Grid a = random_grid(random, 30, 20, 0.25);
  const Grid b = random_grid(random, 25, 35, 0.25);
  GridAstar reused;
  for (int k = 0; k < 2200; ++k) {
    const Grid& grid = k % 2 == 0 ? a : b;
    const GridCell start = random_cell(random, grid);
    const GridCell goal = random_cell(random, grid);
    const double diagonal = k % 5 == 0 ? kSqrt2 : 1.0;
    const GridPath got = reused.find_path(grid.view(), start, goal, with_diagonal(diagonal));
    if (k % 50 != 0) continue;  // check every 50th search in full
    const GridPath want = GridAstar().find_path(grid.view(), start, goal, with_diagonal(diagonal));
    ASSERT_EQ(got.found, want.found) << k;
    EXPECT_EQ(got.cells, want.cells) << k;
    EXPECT_EQ(got.expansions, want.expansions) << k;
    if (!got.found) {
      const bool ran = grid.free(start) && grid.free(goal);
      const std::vector<bool> expected = ran ? component(grid, start) : std::vector<bool>(grid.cells.size());
      for (int y = 0; y < grid.height; ++y) {
        for (int x = 0; x < grid.width; ++x) {
          ASSERT_EQ(reused.reached({x, y}), expected[grid.index({x, y})]) << k;
        }
      }
    }
  }
}

TEST(GridAstar, MaxExpansions) {
  Random random(11);
  Grid grid = random_grid(random, 60, 50, 0.2);
  grid.set(0, 0, false);
  grid.set(59, 49, false);
  for (const double diagonal : kDiagonalCosts) {
    GridAstar astar;
    const GridPath full = astar.find_path(grid.view(), {0, 0}, {59, 49}, with_diagonal(diagonal));
    ASSERT_TRUE(full.found);
    ASSERT_GT(full.expansions, 10u);
    // Enough expansions to take the goal off the open list: found.
    const GridPath exact = astar.find_path(grid.view(), {0, 0}, {59, 49}, with_diagonal(diagonal, full.expansions));
    EXPECT_TRUE(exact.found);
    EXPECT_EQ(exact.cells, full.cells);
    EXPECT_EQ(exact.expansions, full.expansions);
    // One fewer: not found, and exactly that many expansions.
    for (const std::size_t limit : {full.expansions - 1, std::size_t{1}, full.expansions / 2}) {
      const GridPath cut = astar.find_path(grid.view(), {0, 0}, {59, 49}, with_diagonal(diagonal, limit));
      EXPECT_FALSE(cut.found);
      EXPECT_TRUE(cut.cells.empty());
      EXPECT_EQ(cut.expansions, limit);
      EXPECT_EQ(cut.expansions, reference_astar(grid, {0, 0}, {59, 49}, diagonal, limit).expansions);
      std::size_t closed = 0;
      for (int y = 0; y < grid.height; ++y) {
        for (int x = 0; x < grid.width; ++x) closed += astar.reached({x, y}) ? 1 : 0;
      }
      EXPECT_EQ(closed, limit);
    }
    // A limit above what is needed changes nothing.
    const GridPath loose = astar.find_path(grid.view(), {0, 0}, {59, 49}, with_diagonal(diagonal, 1000000));
    EXPECT_EQ(loose.cells, full.cells);
  }
}

}  // namespace
