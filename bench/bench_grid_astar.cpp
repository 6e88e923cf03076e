// Grid A* on random-obstacle grids and perfect mazes, 256^2 to 2048^2 cells.
// Grids are built once per size and seed; the timed loop is one search with a
// reused GridAstar, as in repeated planning.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "terraclean/planning/grid_astar.hpp"

namespace {

using terraclean::planning::AstarOptions;
using terraclean::planning::GridAstar;
using terraclean::planning::GridCell;
using terraclean::planning::GridView;

struct Problem {
  int size = 0;
  std::vector<std::uint8_t> blocked;
  GridCell start;
  GridCell goal;
  GridView view() const { return {size, size, blocked.data()}; }
};

/// Uniform in [0, 1) from the top 53 bits (the standard distributions differ
/// between library implementations).
double uniform(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

/// Obstacles with probability 0.27; start and goal in free opposite corners,
/// connected (the next seed is tried otherwise).
Problem random_problem(int n) {
  for (std::uint64_t seed = 1;; ++seed) {
    std::mt19937_64 engine(seed * 7919 + static_cast<std::uint64_t>(n));
    Problem p;
    p.size = n;
    p.blocked.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
    for (std::uint8_t& b : p.blocked) b = uniform(engine) < 0.27 ? 1 : 0;
    p.start = {0, 0};
    p.goal = {n - 1, n - 1};
    p.blocked.front() = 0;
    p.blocked.back() = 0;
    GridAstar astar;
    if (astar.find_path(p.view(), p.start, p.goal).found) return p;
  }
}

/// A perfect maze by randomized depth-first search: cells at odd
/// coordinates of an m x m lattice, 1-cell walls; start and goal in opposite
/// corner cells.
Problem maze_problem(int n) {
  const int m = (n - 1) / 2;
  Problem p;
  p.size = n;
  p.blocked.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 1);
  const auto at = [&](int x, int y) -> std::uint8_t& {
    return p.blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(n) + static_cast<std::size_t>(x)];
  };
  std::mt19937_64 engine(static_cast<std::uint64_t>(n) * 104729 + 17);
  std::vector<std::uint8_t> visited(static_cast<std::size_t>(m) * static_cast<std::size_t>(m), 0);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  visited[0] = 1;
  at(1, 1) = 0;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    std::pair<int, int> options[4];
    int count = 0;
    const auto consider = [&](int a, int b) {
      if (a >= 0 && b >= 0 && a < m && b < m && !visited[static_cast<std::size_t>(b) * m + a]) options[count++] = {a, b};
    };
    consider(i + 1, j);
    consider(i - 1, j);
    consider(i, j + 1);
    consider(i, j - 1);
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const auto [a, b] = options[static_cast<int>(uniform(engine) * count)];
    visited[static_cast<std::size_t>(b) * m + a] = 1;
    at(i + a + 1, j + b + 1) = 0;  // the wall between the two cells
    at(2 * a + 1, 2 * b + 1) = 0;
    stack.emplace_back(a, b);
  }
  p.start = {1, 1};
  p.goal = {2 * m - 1, 2 * m - 1};
  return p;
}

const Problem& cached(bool maze, int n) {
  static std::map<std::pair<bool, int>, Problem> problems;
  auto it = problems.find({maze, n});
  if (it == problems.end()) it = problems.emplace(std::pair{maze, n}, maze ? maze_problem(n) : random_problem(n)).first;
  return it->second;
}

void run(benchmark::State& state, bool maze, double diagonal_cost) {
  const Problem& p = cached(maze, static_cast<int>(state.range(0)));
  GridAstar astar;
  AstarOptions options;
  options.diagonal_cost = diagonal_cost;
  std::size_t expansions = astar.find_path(p.view(), p.start, p.goal, options).expansions;  // grow the buffers
  for (auto _ : state) {
    auto path = astar.find_path(p.view(), p.start, p.goal, options);
    if (!path.found) throw std::logic_error("benchmark grid without a path");
    expansions = path.expansions;
    benchmark::DoNotOptimize(path);
  }
  state.counters["expansions"] = static_cast<double>(expansions);
  state.counters["ns_per_expansion"] = benchmark::Counter(
      static_cast<double>(expansions) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_GridAstarRandomOctile(benchmark::State& state) { run(state, false, 1.4142135623730951); }
void BM_GridAstarRandomChebyshev(benchmark::State& state) { run(state, false, 1.0); }
void BM_GridAstarMazeOctile(benchmark::State& state) { run(state, true, 1.4142135623730951); }
void BM_GridAstarMazeChebyshev(benchmark::State& state) { run(state, true, 1.0); }

BENCHMARK(BM_GridAstarRandomOctile)->Arg(256)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridAstarRandomChebyshev)->Arg(256)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridAstarMazeOctile)->Arg(256)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridAstarMazeChebyshev)->Arg(256)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
