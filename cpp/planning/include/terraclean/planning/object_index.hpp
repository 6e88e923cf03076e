#pragma once
/// A spatial index over the objects still on the territory, so that the
/// corridor, manoeuvre-disc and path tests look only at nearby objects
/// instead of testing all pairs.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/geometry/types.hpp"

namespace terraclean::planning {

using geometry::Disc;
using geometry::Vec2;

/// A uniform bucket grid over disc centres. Discs are removed as objects are
/// pushed out, and moved as they are relocated; queries ignore removed discs. "Meets" means the two shapes
/// share an interior point: touching does not count. Queries reuse internal
/// buffers, so one index must not be queried from two threads at once.
class ObjectIndex {
 public:
  /// Indexes `discs` (all alive) in buckets about `cell_size` [m] wide. The
  /// cell grows where needed to keep the bucket count near the disc count.
  void reset(std::span<const Disc> discs, double cell_size);

  std::size_t size() const { return discs_.size(); }
  const Disc& disc(std::size_t index) const { return discs_[index]; }
  bool alive(std::size_t index) const { return alive_[index] != 0; }
  void remove(std::size_t index) { alive_[index] = 0; }
  /// Undoes remove().
  void restore(std::size_t index) { alive_[index] = 1; }
  /// Moves disc `index` to `center` [m]. Moved discs leave their buckets for
  /// a short list that every query also looks at, so moving is O(1) and
  /// meant for a few discs (relocated objects), not for all of them.
  void move(std::size_t index, const Vec2& center);

  /// An alive disc other than `except` that meets `query`, if any.
  std::optional<std::size_t> disc_meets(const Disc& query, std::optional<std::size_t> except = std::nullopt);
  /// An alive disc other than `except` that meets the rectangle, if any.
  std::optional<std::size_t> rectangle_meets(const geometry::OrientedRect& rectangle,
                                             std::optional<std::size_t> except = std::nullopt);
  /// Calls visit(i) for each alive disc i other than `except` that meets the
  /// rectangle, roughly from its axis' start to its end, until it returns
  /// true.
  void visit_meeting(const geometry::OrientedRect& rectangle, std::optional<std::size_t> except,
                     const std::function<bool(std::size_t)>& visit);
  /// Appends every alive disc other than `except` that meets the rectangle
  /// to `out`, in no particular order.
  void rectangle_all(const geometry::OrientedRect& rectangle, std::optional<std::size_t> except,
                     std::vector<std::size_t>& out);
  /// Appends every alive disc other than `except` that meets `query` to `out`.
  void disc_all(const Disc& query, std::optional<std::size_t> except, std::vector<std::size_t>& out);
  /// An alive disc other than `except` that meets a disc of `radius` [m]
  /// swept from `a` to `b`, if any.
  std::optional<std::size_t> sweep_meets(const Vec2& a, const Vec2& b, double radius,
                                         std::optional<std::size_t> except = std::nullopt);

 private:
  /// Calls visit(i) once for each alive disc other than `except` whose
  /// bucket lies near the segment from `a` to `b` padded by `pad` [m],
  /// until it returns true.
  template <typename Visit>
  void visit_along(const Vec2& a, const Vec2& b, double pad, std::optional<std::size_t> except, const Visit& visit);
  template <typename Test>
  std::optional<std::size_t> first_along(const Vec2& a, const Vec2& b, double pad, std::optional<std::size_t> except,
                                         const Test& meets);
  int column(double x) const;
  int row(double y) const;

  std::vector<Disc> discs_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint32_t> seen_;  // query stamp per disc, to test each disc once per query
  std::uint32_t stamp_ = 0;
  std::vector<std::size_t> bucket_start_;  // bucket b holds members_[bucket_start_[b] .. bucket_start_[b + 1])
  std::vector<std::size_t> members_;
  std::vector<std::uint8_t> moved_;     // 1 for a disc that left its bucket
  std::vector<std::size_t> wanderers_;  // the moved discs
  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  int columns_ = 1;
  int rows_ = 1;
  double max_radius_ = 0.0;
};

}  // namespace terraclean::planning
