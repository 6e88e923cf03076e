#include "terraclean/planning/free_components.hpp"

#include <algorithm>
#include <utility>

namespace terraclean::planning {

namespace {

constexpr int kStepX[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
constexpr int kStepY[8] = {-1, -1, -1, 0, 0, 1, 1, 1};

bool free_cell(const GridView& grid, int x, int y) {
  return x >= 0 && y >= 0 && x < grid.width && y < grid.height &&
         grid.blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(grid.width) + static_cast<std::size_t>(x)] ==
             0;
}

}  // namespace

std::uint32_t FreeComponents::new_label() {
  const auto label = static_cast<std::uint32_t>(parent_.size());
  parent_.push_back(label);
  size_.push_back(0);
  return label;
}

std::uint32_t FreeComponents::find(std::uint32_t label) {
  while (parent_[label] != label) {
    parent_[label] = parent_[parent_[label]];  // path halving
    label = parent_[label];
  }
  return label;
}

void FreeComponents::unite(std::uint32_t a, std::uint32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) {
    return;
  }
  if (size_[a] < size_[b]) {
    std::swap(a, b);
  }
  parent_[b] = a;
  size_[a] += size_[b];
}

void FreeComponents::build(const GridView& grid) {
  // Row by row: each run of free cells gets a label, joined to the runs of
  // the row below that touch it, diagonally included.
  const std::size_t cells = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  labels_.assign(cells, kNone);
  parent_.clear();
  size_.clear();
  exact_ = true;
  struct Run {
    int first;
    int last;
    std::uint32_t label;
  };
  std::vector<Run> below;
  std::vector<Run> row;
  const auto width = static_cast<std::size_t>(grid.width);
  for (int y = 0; y < grid.height; ++y) {
    row.clear();
    const std::uint8_t* blocked = grid.blocked + static_cast<std::size_t>(y) * width;
    std::uint32_t* labels = labels_.data() + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < grid.width;) {
      if (blocked[x] != 0) {
        ++x;
        continue;
      }
      const int first = x;
      while (x < grid.width && blocked[x] == 0) ++x;
      const std::uint32_t label = new_label();
      size_[label] = static_cast<std::size_t>(x - first);
      std::fill(labels + first, labels + x, label);
      row.push_back({first, x - 1, label});
    }
    std::size_t k = 0;
    for (const Run& run : row) {
      while (k < below.size() && below[k].last < run.first - 1) ++k;
      for (std::size_t j = k; j < below.size() && below[j].first <= run.last + 1; ++j) {
        unite(run.label, below[j].label);
      }
    }
    std::swap(below, row);
  }
  // Every cell's label its component's root, so that lookups stay short.
  for (std::uint32_t& label : labels_) {
    if (label != kNone) label = find(label);
  }
}

void FreeComponents::cells_freed(const GridView& grid, std::span<const std::size_t> freed) {
  if (!built()) {
    return;
  }
  const auto width = static_cast<std::size_t>(grid.width);
  // A freed cell is given its own label first, then joined to every free,
  // labelled neighbour; freed cells next to each other join the same way.
  for (const std::size_t cell : freed) {
    if (grid.blocked[cell] != 0) {
      continue;
    }
    const std::uint32_t label = new_label();
    labels_[cell] = label;
    size_[label] = 1;
  }
  for (const std::size_t cell : freed) {
    if (labels_[cell] == kNone) {
      continue;
    }
    const int x = static_cast<int>(cell % width);
    const int y = static_cast<int>(cell / width);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kStepX[k];
      const int ny = y + kStepY[k];
      if (!free_cell(grid, nx, ny)) {
        continue;
      }
      const std::uint32_t other = labels_[static_cast<std::size_t>(ny) * width + static_cast<std::size_t>(nx)];
      if (other != kNone) {
        unite(labels_[cell], other);
      }
    }
  }
}

void FreeComponents::cells_blocked(std::span<const std::size_t> blocked) {
  if (!built()) {
    return;
  }
  for (const std::size_t cell : blocked) {
    labels_[cell] = kNone;
  }
  exact_ = exact_ && blocked.empty();
}

std::uint32_t FreeComponents::label_of(const GridView& grid, GridCell cell) {
  if (!free_cell(grid, cell.x, cell.y)) {
    return kNone;
  }
  const std::uint32_t label =
      labels_[static_cast<std::size_t>(cell.y) * static_cast<std::size_t>(grid.width) + static_cast<std::size_t>(cell.x)];
  return label == kNone ? kNone : find(label);
}

bool FreeComponents::may_connect(const GridView& grid, GridCell a, GridCell b) {
  if (!built()) {
    return true;  // nothing known yet
  }
  const std::uint32_t first = label_of(grid, a);
  return first != kNone && first == label_of(grid, b);
}

std::size_t FreeComponents::component_size(const GridView& grid, GridCell cell) {
  if (!built()) {
    return 0;
  }
  const std::uint32_t label = label_of(grid, cell);
  return label == kNone ? 0 : size_[label];
}

}  // namespace terraclean::planning
