// A* on an 8-connected occupancy grid with reused, generation-stamped buffers.
//
// Per search the work is proportional to the cells touched, not to the grid:
// a cell's mark counts only when its tag matches the current search, so
// nothing is cleared in between. The open list pops in the order (smaller f,
// larger g, smaller cell index) and uses lazy deletion: a cell pushed again
// with a lower g leaves a stale entry behind, which comes out only after the
// fresh one (they share the cell's h), so after the cell is closed, and is
// then skipped. A closed cell is never opened again, so a weighted
// heuristic gives weighted A*.
//
// Two searches give that order:
//  - search_general, for any diagonal cost: a 4-ary heap of (f, tie) entries
//    plus a short sorted "hot" list for entries that would come out before
//    the heap's top (most often the child that continues a run), which skip
//    the heap.
//  - search_unit, for diagonal cost 1: f is an integer and, the heuristic
//    being consistent, a child's f is its parent's plus 0, 1 or 2, so every
//    open f lies in [f_min, f_min + 2]: three buckets, one per f value. The
//    bucket of f_min is kept sorted by (larger g, smaller index): a child
//    with the same f has a larger g than everything in it, and children are
//    generated in decreasing index, so each goes on at the end. The other
//    buckets are sorted once, when they become current.
//
//    The child that would come out next (the last one onto the current
//    bucket) is held in registers instead of going through the bucket.
//
// In the interior of the grid the free neighbours of a cell come from one
// 3 x 4 window of the occupancy bytes, as a bit mask (the parent, closed,
// left out), and the tests that decide which neighbours to update run
// without branches.

#include "terraclean/planning/grid_astar.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace terraclean::planning {

namespace {

/// The eight steps, by the code kept in a cell's mark: four straight ones
/// first, then the diagonals.
constexpr int kStepX[8] = {0, -1, 1, 0, -1, 1, -1, 1};
constexpr int kStepY[8] = {-1, 0, 0, 1, -1, -1, 1, 1};
constexpr unsigned kStepBits = 7;

/// The neighbours as bits of a 3 x 4 window around the cell, bit
/// 4 (dy + 1) + (dx + 1): a higher bit is a higher cell index. kWindowCode
/// maps a bit to its step code (-1: the centre, or not a neighbour).
constexpr int kWindowCode[11] = {4, 0, 5, -1, 1, -1, 2, -1, 6, 3, 7};
constexpr unsigned kWindowNeighbours = 0x757;
constexpr int kWindowBits[8] = {0, 1, 2, 4, 6, 8, 9, 10};
/// The window bit of the parent of a cell reached by step code `code`.
constexpr unsigned kParentBit[8] = {1u << 9, 1u << 6, 1u << 4, 1u << 1, 1u << 10, 1u << 8, 1u << 2, 1u << 0};
constexpr unsigned char kBitCount[128] = {
#define TC_B2(n) n, n + 1, n + 1, n + 2
#define TC_B4(n) TC_B2(n), TC_B2(n + 1), TC_B2(n + 1), TC_B2(n + 2)
#define TC_B6(n) TC_B4(n), TC_B4(n + 1), TC_B4(n + 1), TC_B4(n + 2)
    TC_B6(0), TC_B6(1)
#undef TC_B6
#undef TC_B4
#undef TC_B2
};
/// From this many free neighbours (besides the parent) on, loading all eight
/// marks without branches beats a loop over the free ones.
constexpr int kUnrollFrom = 4;
constexpr int window_dx(int bit) { return (bit & 3) - 1; }
constexpr int window_dy(int bit) { return (bit >> 2) - 1; }

/// Cell indices are 32-bit.
constexpr std::uint64_t kMaxCells = std::numeric_limits<std::uint32_t>::max();

/// Mark layouts (see the header): general tag << 3 | code; unit-step
/// tag << 5 | (f mod 4) << 3 | code.
constexpr unsigned kGeneralTagShift = 3;
constexpr unsigned kUnitTagShift = 5;
constexpr std::uint32_t kGeneralTagLimit = std::uint32_t{1} << (32 - kGeneralTagShift);
constexpr std::uint32_t kUnitTagLimit = std::uint32_t{1} << (16 - kUnitTagShift);

int abs_diff(int a, int b) { return a > b ? a - b : b - a; }

/// Bits of the free cells of the 3 x 4 window whose rows start at `first`,
/// `first + stride` and `first + 2 stride`: bit 4 row + column. Bits 12 to
/// 15 are set and mean nothing.
unsigned free_window(const std::uint8_t* first, std::uint64_t stride) {
  std::uint32_t rows[3];
  for (std::size_t r = 0; r < 3; ++r) std::memcpy(&rows[r], first + r * stride, 4);
#if defined(__SSE2__)
  const __m128i low = _mm_unpacklo_epi32(_mm_cvtsi32_si128(static_cast<int>(rows[0])),
                                         _mm_cvtsi32_si128(static_cast<int>(rows[1])));
  const __m128i bytes = _mm_unpacklo_epi64(low, _mm_cvtsi32_si128(static_cast<int>(rows[2])));
  return static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, _mm_setzero_si128())));
#else
  unsigned bits = 0;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 4; ++c) {
      bits |= static_cast<unsigned>(((rows[r] >> (8 * c)) & 0xffu) == 0) << (4 * r + c);
    }
  }
  return bits;
#endif
}

/// Where a search is in the grid, and how to find a cell's free neighbours.
class Neighbourhood {
 public:
  Neighbourhood(const GridView& grid, std::uint32_t goal)
      : blocked_(grid.blocked),
        width_(grid.width),
        height_(grid.height),
        stride_(static_cast<std::uint64_t>(grid.width)),
        cells_(stride_ * static_cast<std::uint64_t>(grid.height)),
        // index * ceil(2^64 / width), high half, is index / width for 32-bit
        // indices (Lemire, Kaser and Kurz, "Faster remainder by direct
        // computation", 2019). 0 for width 1, where it would not fit.
        magic_(std::numeric_limits<std::uint64_t>::max() / stride_ + 1),
        gx_(static_cast<int>(goal % stride_)),
        gy_(static_cast<int>(goal / stride_)) {
    for (int bit = 0; bit < 11; ++bit) {
      offset_[bit] = static_cast<std::int64_t>(window_dy(bit)) * grid.width + window_dx(bit);
    }
  }

  int row(std::uint32_t index) const {
#if defined(__SIZEOF_INT128__)
    __extension__ using Wide = unsigned __int128;
    if (magic_ == 0) return static_cast<int>(index);
    return static_cast<int>((static_cast<Wide>(magic_) * index) >> 64);
#else
    return static_cast<int>(index / stride_);
#endif
  }
  int column(std::uint32_t index, int row) const {
    return static_cast<int>(index - static_cast<std::uint32_t>(static_cast<std::uint64_t>(row) * stride_));
  }
  int goal_x() const { return gx_; }
  int goal_y() const { return gy_; }
  /// The neighbour at window bit `bit`.
  std::uint32_t neighbour(std::uint32_t index, int bit) const {
    return static_cast<std::uint32_t>(static_cast<std::int64_t>(index) + offset_[bit]);
  }

  /// Whether cell (x, y) = `index` has all eight neighbours, and its
  /// window's 4-byte row reads stay inside the grid.
  bool interior(std::uint32_t index, int x, int y) const {
    return static_cast<unsigned>(x - 1) < static_cast<unsigned>(width_ - 2) &&
           static_cast<unsigned>(y - 1) < static_cast<unsigned>(height_ - 2) && index + stride_ + 2 < cells_;
  }
  /// Window bits of the free neighbours of an interior cell (and junk bits
  /// outside kWindowNeighbours).
  unsigned free_window_at(std::uint32_t index) const { return free_window(blocked_ + (index - stride_ - 1), stride_); }

  /// Window bits of the free neighbours of cell (x, y) = `index`.
  unsigned free_neighbours(std::uint32_t index, int x, int y) const {
    if (interior(index, x, y)) return free_window_at(index) & kWindowNeighbours;
    unsigned bits = 0;
    for (int bit = 0; bit < 11; ++bit) {
      const int nx = x + window_dx(bit);
      const int ny = y + window_dy(bit);
      if (((kWindowNeighbours >> bit) & 1u) == 0 || nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      bits |= static_cast<unsigned>(blocked_[neighbour(index, bit)] == 0) << bit;
    }
    return bits;
  }

 private:
  const std::uint8_t* blocked_;
  int width_;
  int height_;
  std::uint64_t stride_;
  std::uint64_t cells_;
  std::uint64_t magic_;
  int gx_;
  int gy_;
  std::int64_t offset_[11] = {};
};

/// A unit-step bucket key: (larger g, smaller index) as one ascending
/// number. unsigned long long, not std::uint64_t (unsigned long here), so
/// that the compiler knows key stores leave std::size_t counters alone.
using BucketKey = unsigned long long;

BucketKey bucket_key(std::uint32_t g, std::uint32_t index) {
  return (static_cast<BucketKey>(~g) << 32) | index;
}

/// Sorts keys[0, n) into decreasing order: short runs (the common case) by
/// insertion, longer ones by a least-significant-digit radix sort over the
/// bytes in which the keys differ, through `scratch`.
void sort_descending(BucketKey* keys, std::size_t n, std::vector<BucketKey>& scratch) {
  if (n <= 32) {
    for (std::size_t i = 1; i < n; ++i) {
      const BucketKey key = keys[i];
      std::size_t at = i;
      for (; at > 0 && keys[at - 1] < key; --at) keys[at] = keys[at - 1];
      keys[at] = key;
    }
    return;
  }
  BucketKey differ = 0;
  for (std::size_t i = 1; i < n; ++i) differ |= keys[i] ^ keys[0];
  if (scratch.size() < n) scratch.resize(2 * n);
  BucketKey* from = keys;
  BucketKey* to = scratch.data();
  for (unsigned shift = 0; shift < 64; shift += 8) {
    if (((differ >> shift) & 0xffu) == 0) continue;
    // Stable counting sort on this byte, larger digits first.
    std::size_t at[256] = {};
    for (std::size_t i = 0; i < n; ++i) ++at[255 - ((from[i] >> shift) & 0xffu)];
    std::size_t sum = 0;
    for (std::size_t& a : at) {
      const std::size_t count = a;
      a = sum;
      sum += count;
    }
    for (std::size_t i = 0; i < n; ++i) to[at[255 - ((from[i] >> shift) & 0xffu)]++] = from[i];
    std::swap(from, to);
  }
  if (from != keys) std::memcpy(keys, from, n * sizeof(BucketKey));
}

/// Grows `v` to exactly `n` elements if it is shorter (a plain resize may
/// double the capacity); the old contents are dropped.
template <typename T>
void grow_exactly(std::vector<T>& v, std::uint64_t n) {
  if (v.size() >= n) return;
  v.clear();
  v.shrink_to_fit();
  v.resize(static_cast<std::size_t>(n));
}

}  // namespace

// ---------------------------------------------------------------------------
// The search state behind GridAstar.

class GridAstar::Search {
 public:
  GridPath find_path(const GridView& grid, GridCell start, GridCell goal, const AstarOptions& options);
  bool reached(GridCell cell) const;

 private:
  /// Two searches share the interface. Both keep, per cell, a mark whose
  /// tag tells whether the cell belongs to the current search: `tag` (seen,
  /// pushed: the rest of the mark is valid) or `tag + 1` (closed); any other
  /// tag means "not seen", so nothing is cleared between searches.
  ///  - General diagonal cost: a 4-ary heap, and per cell a 32-bit mark
  ///    (tag << 3 | step code) with g, the best known cost (16 bytes).
  ///  - Diagonal cost 1 (unit steps; grids up to 2^30 cells): a bucket
  ///    queue, one bucket per f value, and per cell a 16-bit mark
  ///    (tag << 5 | (f mod 4) << 3 | step code): every open f lies in
  ///    [f_min, f_min + 2], so f mod 4 gives an open cell's f (its g comes
  ///    with its open-list entry). The tag has 11 bits: the marks are
  ///    cleared once every 1023 searches.
  /// The step code is the step that led to the cell (see grid_astar.cpp).
  struct CellState {
    std::uint32_t mark = 0;
    double g = 0.0;
  };
  /// An entry of the general open list, ordered as the 128-bit number
  /// (f, tie) so that it compares without branches. Entries are never
  /// updated: a cell pushed again with a lower g leaves a stale entry behind,
  /// skipped when popped (the cell is closed by then).
  struct HeapEntry {
    std::uint64_t f = 0;    ///< Bits of f = g + h as a double (f >= 0, so they order like f).
    std::uint64_t tie = 0;  ///< (~bits of float(g)) << 32 | cell index: larger g, then smaller index first.
  };
  class HeapQueue;  // defined in grid_astar.cpp

  /// Both return whether they reached the goal; then `goal_g` is its g.
  bool search_general(const GridView& grid, std::uint32_t start, std::uint32_t goal, double diagonal, double weight,
                      std::size_t max_expansions, std::size_t& expansions, double& goal_g);
  bool search_unit(const GridView& grid, std::uint32_t start, std::uint32_t goal, std::size_t max_expansions,
                   std::size_t& expansions, double& goal_g);
  /// Step code of a cell reached by the most recent search.
  unsigned step_code(std::size_t index) const;

  std::vector<CellState> cells_;                 ///< General search, grown when first needed.
  std::vector<std::uint16_t> unit_marks_;        ///< Unit-step search, grown when first needed.
  std::vector<HeapEntry> heap_;                  ///< General open list, reused between searches.
  std::vector<HeapEntry> hot_;
  std::vector<unsigned long long> buckets_[3];   ///< Unit-step open list, reused between searches.
  std::vector<unsigned long long> sort_scratch_;
  std::uint32_t general_tag_ = 0;  ///< Even, below 2^29; 0 only before the first general search.
  std::uint32_t unit_tag_ = 0;     ///< Even, below 2^11; 0 only before the first unit-step search.
  bool last_unit_ = false;         ///< Which search ran most recently.
  int width_ = 0;                  ///< Grid of the most recent search (0 when it did not run).
  int height_ = 0;
};

// ---------------------------------------------------------------------------
// General diagonal cost.

class GridAstar::Search::HeapQueue {
 public:
  HeapQueue(std::vector<HeapEntry>& heap, std::vector<HeapEntry>& hot) : heap_(heap), hot_(hot) {
    heap_.clear();
    hot_.clear();
    if (hot_.capacity() < kHotCapacity) hot_.reserve(kHotCapacity);
  }

  void push(double g, double h, std::uint32_t index) {
    const auto g_bits = std::bit_cast<std::uint32_t>(static_cast<float>(g));
    const HeapEntry entry{std::bit_cast<std::uint64_t>(g + h), (static_cast<std::uint64_t>(~g_bits) << 32) | index};
    // Into the hot list if it would come out before the heap's top and fits
    // near the hot list's end; into the heap otherwise.
    std::size_t size = hot_.size();
    if (size < kHotCapacity && (heap_.empty() || before(entry, heap_[0]))) {
      HeapEntry* const hot = hot_.data();
      const std::size_t limit = size > kHotDepth ? size - kHotDepth : 0;
      std::size_t at = size;
      while (at > limit && before(hot[at - 1], entry)) --at;
      if (at == limit && at > 0 && before(hot[at - 1], entry)) {
        heap_push(entry);
        return;
      }
      hot_.emplace_back();  // within the reserved capacity: `hot` stays valid
      for (; size > at; --size) hot[size] = hot[size - 1];
      hot[at] = entry;
      return;
    }
    heap_push(entry);
  }

  bool pop(std::uint32_t& index) {
    if (!hot_.empty() && (heap_.empty() || !before(heap_[0], hot_.back()))) {
      index = static_cast<std::uint32_t>(hot_.back().tie);
      hot_.pop_back();
      return true;
    }
    if (heap_.empty()) return false;
    index = static_cast<std::uint32_t>(heap_pop().tie);
    return true;
  }

 private:
  static constexpr std::size_t kArity = 4;
  static constexpr std::size_t kHotCapacity = 256;
  static constexpr std::size_t kHotDepth = 16;  ///< Longest insertion scan into the hot list.

  /// True if `a` comes out before `b`: (f, tie) compared as one 128-bit
  /// number, without branches.
  static bool before(const HeapEntry& a, const HeapEntry& b) {
    return static_cast<bool>(static_cast<unsigned>(a.f < b.f) |
                             (static_cast<unsigned>(a.f == b.f) & static_cast<unsigned>(a.tie < b.tie)));
  }

  /// Puts `entry` at `hole` or above it: moves parents down into the hole
  /// until the entry fits.
  void sift_up(const HeapEntry& entry, std::size_t hole) {
    HeapEntry* const heap = heap_.data();
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / kArity;
      if (!before(entry, heap[parent])) break;
      heap[hole] = heap[parent];
      hole = parent;
    }
    heap[hole] = entry;
  }

  void heap_push(const HeapEntry& entry) {
    heap_.emplace_back();
    sift_up(entry, heap_.size() - 1);
  }

  HeapEntry heap_pop() {
    HeapEntry* const heap = heap_.data();
    const HeapEntry top = heap[0];
    const std::size_t size = heap_.size() - 1;
    const HeapEntry last = heap[size];
    heap_.pop_back();
    if (size == 0) return top;
    // Bottom-up: move the hole from the root to a leaf along the smallest
    // children (found without branches), then sift the former last entry up
    // from there; it usually belongs near the bottom.
    std::size_t hole = 0;
    for (;;) {
      const std::size_t first = kArity * hole + 1;
      std::size_t child = first;
      if (first + kArity <= size) {
        const std::size_t a = first + static_cast<std::size_t>(before(heap[first + 1], heap[first]));
        const std::size_t b = first + 2 + static_cast<std::size_t>(before(heap[first + 3], heap[first + 2]));
        child = before(heap[b], heap[a]) ? b : a;
      } else {
        if (first >= size) break;
        for (std::size_t k = first + 1; k < size; ++k) {
          if (before(heap[k], heap[child])) child = k;
        }
      }
      heap[hole] = heap[child];
      hole = child;
    }
    sift_up(last, hole);
    return top;
  }

  std::vector<HeapEntry>& heap_;
  std::vector<HeapEntry>& hot_;
};

/// One straight step, in the general search's whole cost units.
constexpr double kCostUnits = 65536.0;

bool GridAstar::Search::search_general(const GridView& grid, std::uint32_t start, std::uint32_t goal, double diagonal,
                               double weight, std::size_t max_expansions, std::size_t& expansions_out,
                               double& goal_g) {
  const Neighbourhood around(grid, goal);
  CellState* const cells = cells_.data();
  const std::uint32_t open_tag = general_tag_;
  const std::uint32_t closed_tag = open_tag + 1;
  const std::uint32_t open_mark = open_tag << kGeneralTagShift;
  // Costs in whole units of 2^-16 straight steps: sums of whole numbers stay
  // exact in a double (below 2^53), so paths of equal cost get exactly equal
  // f, and the tie break towards the larger g keeps the search on one of
  // them instead of widening over every near-equal f. The rounded diagonal
  // is off by at most 2^-17 step; the reported cost is exact.
  const double straight = kCostUnits;
  const double diagonal_units = std::round(diagonal * kCostUnits);
  double window_cost[11];
  for (int bit = 0; bit < 11; ++bit) {
    window_cost[bit] = window_dx(bit) != 0 && window_dy(bit) != 0 ? diagonal_units : straight;
  }
  // A weight above 1 rounds the heuristic to whole units, so that f stays
  // a sum of whole numbers.
  const auto octile = [straight, diagonal_units, weight](int adx, int ady) {
    const int dmin = adx < ady ? adx : ady;
    const int dmax = adx < ady ? ady : adx;
    const double h = straight * static_cast<double>(dmax - dmin) + diagonal_units * static_cast<double>(dmin);
    return weight == 1.0 ? h : std::round(weight * h);
  };

  HeapQueue open(heap_, hot_);
  {
    const int y = around.row(start);
    const int x = around.column(start, y);
    cells[start] = {open_mark, 0.0};  // step code 0: the path walk stops at the start anyway
    open.push(0.0, octile(abs_diff(x, around.goal_x()), abs_diff(y, around.goal_y())), start);
  }

  std::size_t expansions = 0;  // local: the compiler need not reload it after every store
  bool found = false;
  std::uint32_t index = 0;
  while (open.pop(index)) {
    CellState& current = cells[index];
    if ((current.mark >> kGeneralTagShift) == closed_tag) continue;  // stale entry
    current.mark |= 1u << kGeneralTagShift;
    ++expansions;
    if (index == goal) {
      found = true;
      goal_g = current.g / kCostUnits;
      break;
    }
    if (max_expansions != 0 && expansions >= max_expansions) break;

    // The stored g, not the entry's: a stale entry can tie with the fresh
    // one when f rounds to the same double, and then come out first.
    const double g = current.g;
    const int y = around.row(index);
    const int x = around.column(index, y);
    // |dx| and |dy| to the goal of the window's columns and rows.
    const int adx[3] = {std::abs(x - 1 - around.goal_x()), std::abs(x - around.goal_x()),
                        std::abs(x + 1 - around.goal_x())};
    const int ady[3] = {std::abs(y - 1 - around.goal_y()), std::abs(y - around.goal_y()),
                        std::abs(y + 1 - around.goal_y())};
    // The parent is closed: no need to look at it.
    const unsigned parent = index == start ? 0u : kParentBit[current.mark & kStepBits];
    const unsigned free = around.free_neighbours(index, x, y) & ~parent;
    // Which free neighbours to update (not closed; unseen or improved),
    // without branches; then those.
    unsigned update = 0;
    for (unsigned rest = free; rest != 0; rest &= rest - 1) {
      const int bit = std::countr_zero(rest);
      const CellState state = cells[around.neighbour(index, bit)];
      const std::uint32_t tag = state.mark >> kGeneralTagShift;
      const bool improves = (tag != open_tag) | (g + window_cost[bit] < state.g);
      update |= static_cast<unsigned>((tag != closed_tag) & improves) << bit;
    }
    for (; update != 0; update &= update - 1) {
      const int bit = std::countr_zero(update);
      const std::uint32_t n = around.neighbour(index, bit);
      const double ng = g + window_cost[bit];
      cells[n] = {open_mark | static_cast<std::uint32_t>(kWindowCode[bit]), ng};
      open.push(ng, octile(adx[bit & 3], ady[bit >> 2]), n);
    }
  }
  expansions_out = expansions;
  return found;
}

// ---------------------------------------------------------------------------
// Unit steps (diagonal cost 1).

bool GridAstar::Search::search_unit(const GridView& grid, std::uint32_t start, std::uint32_t goal,
                            std::size_t max_expansions, std::size_t& expansions_out, double& goal_g) {
  const Neighbourhood around(grid, goal);
  std::uint16_t* const marks = unit_marks_.data();
  const std::uint32_t open_tag = unit_tag_;
  const std::uint32_t closed_tag = open_tag + 1;
  const std::uint32_t open_mark = open_tag << kUnitTagShift;
  const auto set_mark = [marks, open_mark](std::uint32_t n, std::uint32_t f, unsigned code) {
    marks[n] = static_cast<std::uint16_t>(open_mark | (f & 3u) << 3 | code);
  };

  // Buckets for f, f + 1 and f + 2, in rotation; `current` holds f.
  constexpr std::size_t kBuckets = 3;
  constexpr std::size_t kMinCapacity = 64;
  BucketKey* keys[kBuckets];
  std::size_t used[kBuckets] = {};
  std::size_t capacity[kBuckets];
  for (std::size_t b = 0; b < kBuckets; ++b) {
    if (buckets_[b].size() < kMinCapacity) buckets_[b].resize(kMinCapacity);
    keys[b] = buckets_[b].data();
    capacity[b] = buckets_[b].size();
  }
  const auto push = [&](std::size_t b, BucketKey key) {
    if (used[b] == capacity[b]) {
      buckets_[b].resize(2 * capacity[b]);
      keys[b] = buckets_[b].data();
      capacity[b] = buckets_[b].size();
    }
    keys[b][used[b]++] = key;
  };
  std::size_t current = 0;
  std::size_t pending = 0;  ///< Entries in all buckets, stale ones included.

  std::uint32_t f = 0;
  {
    const int y = around.row(start);
    const int x = around.column(start, y);
    f = static_cast<std::uint32_t>(std::max(abs_diff(x, around.goal_x()), abs_diff(y, around.goal_y())));
    set_mark(start, f, 0);  // step code 0: the path walk stops at the start anyway
    push(current, bucket_key(0, start));
    pending = 1;
  }

  std::size_t expansions = 0;  // local: the compiler need not reload it after every store
  // The child that would go on the end of the current bucket last, and so
  // come out next, is held here instead, with its mark (not yet closed).
  bool holding = false;
  BucketKey held_key = 0;
  std::uint32_t held_mark = 0;
  for (;;) {
    BucketKey key = held_key;
    std::uint32_t mark = held_mark;
    if (holding) {
      holding = false;
    } else {
      while (used[current] == 0) {
        if (pending == 0) {
          expansions_out = expansions;
          return false;
        }
        // The next f value becomes current: best (smallest key) to the back.
        current = current + 1 == kBuckets ? 0 : current + 1;
        ++f;
        sort_descending(keys[current], used[current], sort_scratch_);
      }
      key = keys[current][--used[current]];
      --pending;
      mark = marks[static_cast<std::uint32_t>(key)];
      if ((mark >> kUnitTagShift) == closed_tag) continue;  // stale entry
    }
    const auto index = static_cast<std::uint32_t>(key);
    marks[index] = static_cast<std::uint16_t>(mark | 1u << kUnitTagShift);
    ++expansions;
    // A fresh entry carries the cell's g; every child has g + 1, and an f
    // of f + (the bucket offset) with offset = 1 + h(child) - h(cell).
    const std::uint32_t g = ~static_cast<std::uint32_t>(key >> 32);
    if (index == goal || (max_expansions != 0 && expansions >= max_expansions)) {
      expansions_out = expansions;
      goal_g = g;
      return index == goal;
    }
    const int h = static_cast<int>(f - g);
    const int y = around.row(index);
    const int x = around.column(index, y);
    const int adx[3] = {std::abs(x - 1 - around.goal_x()), std::abs(x - around.goal_x()),
                        std::abs(x + 1 - around.goal_x())};
    const int ady[3] = {std::abs(y - 1 - around.goal_y()), std::abs(y - around.goal_y()),
                        std::abs(y + 1 - around.goal_y())};
    // Which free neighbours to update (not closed; unseen, or open with a
    // larger f, known from the f mod 4 in its mark), without branches; their
    // bucket offsets, two bits each; and which stay in the current bucket.
    unsigned update = 0;
    unsigned same_f = 0;
    std::uint32_t offsets = 0;
    const auto consider = [&](int bit, std::uint32_t state, bool free_cell) {
      const std::uint32_t tag = state >> kUnitTagShift;
      const int h_child = std::max(adx[bit & 3], ady[bit >> 2]);
      const auto offset = static_cast<std::uint32_t>(1 + h_child - h);
      const std::uint32_t old_offset = ((state >> 3) - f) & 3u;
      const bool improves = (tag != open_tag) | (offset < old_offset);
      update |= static_cast<unsigned>(free_cell & (tag != closed_tag) & improves) << bit;
      same_f |= static_cast<unsigned>(offset == 0) << bit;
      offsets |= offset << (2 * bit);
    };
    const bool interior = around.interior(index, x, y);
    // The parent is closed: no need to look at it.
    const unsigned parent = index == start ? 0u : kParentBit[mark & kStepBits];
    const unsigned free = interior ? around.free_window_at(index) & kWindowNeighbours & ~parent : 0;
    if (interior && kBitCount[free >> 4] + kBitCount[free & 15] >= kUnrollFrom) {
      // Many free neighbours: all eight marks are loaded at once, and the
      // blocked ones masked out afterwards.
#pragma GCC unroll 8
      for (int k = 0; k < 8; ++k) {
        const int bit = kWindowBits[k];
        consider(bit, marks[around.neighbour(index, bit)], ((free >> bit) & 1u) != 0);
      }
    } else {
      for (unsigned rest = interior ? free : around.free_neighbours(index, x, y) & ~parent; rest != 0;
           rest &= rest - 1) {
        const int bit = std::countr_zero(rest);
        consider(bit, marks[around.neighbour(index, bit)], true);
      }
    }
    // The lowest same-f child would be pushed last: hold it.
    const unsigned held = update & same_f & (0u - (update & same_f));
    const BucketKey child_key = bucket_key(g + 1, 0);
    if (held != 0) {
      const int bit = std::countr_zero(held);
      const std::uint32_t n = around.neighbour(index, bit);
      holding = true;
      held_key = child_key | n;
      held_mark = open_mark | (f & 3u) << 3 | static_cast<unsigned>(kWindowCode[bit]);
      marks[n] = static_cast<std::uint16_t>(held_mark);
      update ^= held;
    }
    // The others, highest bit first: decreasing cell index, so decreasing
    // keys.
    while (update != 0) {
      const int bit = std::bit_width(update) - 1;
      update ^= 1u << bit;
      const std::uint32_t n = around.neighbour(index, bit);
      const std::uint32_t offset = (offsets >> (2 * bit)) & 3u;
      set_mark(n, f + offset, static_cast<unsigned>(kWindowCode[bit]));
      std::size_t b = current + offset;
      b -= b >= kBuckets ? kBuckets : 0;
      push(b, child_key | n);
      ++pending;
    }
  }
}

// ---------------------------------------------------------------------------

GridPath GridAstar::Search::find_path(const GridView& grid, GridCell start, GridCell goal, const AstarOptions& options) {
  if (grid.width <= 0 || grid.height <= 0) {
    throw std::invalid_argument("GridAstar: grid size must be positive, got " + std::to_string(grid.width) + " x " +
                                std::to_string(grid.height));
  }
  if (grid.blocked == nullptr) {
    throw std::invalid_argument("GridAstar: grid.blocked is null for a " + std::to_string(grid.width) + " x " +
                                std::to_string(grid.height) + " grid");
  }
  const std::uint64_t cells = static_cast<std::uint64_t>(grid.width) * static_cast<std::uint64_t>(grid.height);
  if (cells > kMaxCells) {
    throw std::invalid_argument("GridAstar: a grid of " + std::to_string(grid.width) + " x " +
                                std::to_string(grid.height) + " cells is too large (at most 2^32 - 1 cells)");
  }
  const double diagonal = options.diagonal_cost;
  if (!(diagonal >= 1.0 && diagonal <= 2.0)) {
    throw std::invalid_argument("GridAstar: diagonal_cost must be in [1, 2], got " + std::to_string(diagonal));
  }
  const double weight = options.heuristic_weight;
  if (!(weight >= 1.0 && weight <= 10.0)) {
    throw std::invalid_argument("GridAstar: heuristic_weight must be in [1, 10], got " + std::to_string(weight));
  }

  // Unit steps, when g and f (below 2^31 + 2^17) fit 32 bits, and the
  // heuristic is the plain distance.
  const bool unit = diagonal == 1.0 && weight == 1.0 && cells <= (std::uint64_t{1} << 30);
  // A new generation: every mark of earlier searches becomes "not seen".
  if (unit) {
    if (unit_tag_ + 2 >= kUnitTagLimit) {
      std::fill(unit_marks_.begin(), unit_marks_.end(), std::uint16_t{0});
      unit_tag_ = 0;
    }
    unit_tag_ += 2;
  } else {
    if (general_tag_ + 2 >= kGeneralTagLimit) {
      for (CellState& c : cells_) c.mark = 0;
      general_tag_ = 0;
    }
    general_tag_ += 2;
  }
  last_unit_ = unit;
  width_ = 0;
  height_ = 0;

  GridPath result;
  const int width = grid.width;
  const int height = grid.height;
  const auto inside = [&](GridCell c) { return c.x >= 0 && c.x < width && c.y >= 0 && c.y < height; };
  const std::uint64_t stride = static_cast<std::uint64_t>(width);
  const auto index_of = [stride](GridCell c) {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(c.y) * stride + static_cast<std::uint64_t>(c.x));
  };
  if (!inside(start) || !inside(goal) || grid.blocked[index_of(start)] != 0 || grid.blocked[index_of(goal)] != 0) {
    return result;
  }
  width_ = width;
  height_ = height;

  bool found = false;
  double goal_g = 0.0;
  if (unit) {
    grow_exactly(unit_marks_, cells);
    found = search_unit(grid, index_of(start), index_of(goal), options.max_expansions, result.expansions, goal_g);
  } else {
    grow_exactly(cells_, cells);
    found = search_general(grid, index_of(start), index_of(goal), diagonal, weight, options.max_expansions,
                           result.expansions, goal_g);
  }
  if (!found) return result;
  // Every step costs at least 1 (exactly 1 with unit steps).
  result.cells.reserve(static_cast<std::size_t>(goal_g) + 1);

  // Walk the steps back from the goal, then put the cells in order.
  std::size_t straight = 0;
  std::size_t diagonals = 0;
  for (GridCell c = goal;;) {
    result.cells.push_back(c);
    if (c == start) break;
    const unsigned d = step_code(index_of(c));
    (d < 4 ? straight : diagonals) += 1;
    c = {c.x - kStepX[d], c.y - kStepY[d]};
  }
  std::reverse(result.cells.begin(), result.cells.end());
  result.found = true;
  result.cost = static_cast<double>(straight) + diagonal * static_cast<double>(diagonals);
  return result;
}

unsigned GridAstar::Search::step_code(std::size_t index) const {
  return (last_unit_ ? unit_marks_[index] : cells_[index].mark) & kStepBits;
}

bool GridAstar::Search::reached(GridCell cell) const {
  if (cell.x < 0 || cell.y < 0 || cell.x >= width_ || cell.y >= height_) return false;
  const std::size_t index = static_cast<std::size_t>(cell.y) * static_cast<std::size_t>(width_) +
                            static_cast<std::size_t>(cell.x);
  if (last_unit_) return (unit_marks_[index] >> kUnitTagShift) == unit_tag_ + 1;
  return (cells_[index].mark >> kGeneralTagShift) == general_tag_ + 1;
}

// ---------------------------------------------------------------------------

GridAstar::GridAstar() = default;
GridAstar::~GridAstar() = default;
GridAstar::GridAstar(const GridAstar& other)
    : search_(other.search_ ? std::make_unique<Search>(*other.search_) : nullptr) {}
GridAstar& GridAstar::operator=(const GridAstar& other) {
  if (this != &other) {
    search_ = other.search_ ? std::make_unique<Search>(*other.search_) : nullptr;
  }
  return *this;
}
GridAstar::GridAstar(GridAstar&&) noexcept = default;
GridAstar& GridAstar::operator=(GridAstar&&) noexcept = default;

GridPath GridAstar::find_path(const GridView& grid, GridCell start, GridCell goal, const AstarOptions& options) {
  if (!search_) {
    search_ = std::make_unique<Search>();
  }
  return search_->find_path(grid, start, goal, options);
}

bool GridAstar::reached(GridCell cell) const { return search_ && search_->reached(cell); }

}  // namespace terraclean::planning
