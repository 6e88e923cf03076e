#include "terraclean/planning/object_index.hpp"

#include <algorithm>
#include <cmath>

#include "terraclean/geometry/sweep.hpp"

namespace terraclean::planning {

void ObjectIndex::reset(std::span<const Disc> discs, double cell_size) {
  discs_.assign(discs.begin(), discs.end());
  alive_.assign(discs_.size(), 1);
  seen_.assign(discs_.size(), 0);
  moved_.assign(discs_.size(), 0);
  wanderers_.clear();
  stamp_ = 0;
  max_radius_ = 0.0;
  Vec2 low(0.0, 0.0);
  Vec2 high(0.0, 0.0);
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    const Vec2& c = discs_[i].center;
    low = i == 0 ? c : low.cwiseMin(c);
    high = i == 0 ? c : high.cwiseMax(c);
    max_radius_ = std::max(max_radius_, discs_[i].radius);
  }
  origin_ = low;
  cell_ = cell_size > 0.0 && std::isfinite(cell_size) ? cell_size : 1.0;
  // Keep the number of buckets within a small multiple of the disc count.
  const Vec2 span = high - low;
  const double budget = 4.0 * static_cast<double>(discs_.size()) + 16.0;
  while ((span.x() / cell_ + 1.0) * (span.y() / cell_ + 1.0) > budget) {
    cell_ *= 2.0;
  }
  columns_ = static_cast<int>(span.x() / cell_) + 1;
  rows_ = static_cast<int>(span.y() / cell_) + 1;

  const std::size_t buckets = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  bucket_start_.assign(buckets + 1, 0);
  const auto bucket_of = [&](const Vec2& p) {
    return static_cast<std::size_t>(row(p.y())) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(column(p.x()));
  };
  for (const Disc& disc : discs_) {
    ++bucket_start_[bucket_of(disc.center) + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    bucket_start_[b + 1] += bucket_start_[b];
  }
  members_.assign(discs_.size(), 0);
  std::vector<std::size_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    members_[fill[bucket_of(discs_[i].center)]++] = i;
  }
}

void ObjectIndex::move(std::size_t index, const Vec2& center) {
  discs_[index].center = center;
  if (moved_[index] == 0) {
    moved_[index] = 1;
    wanderers_.push_back(index);
  }
}

int ObjectIndex::column(double x) const {
  const double cell = std::floor((x - origin_.x()) / cell_);
  return static_cast<int>(std::clamp(cell, 0.0, static_cast<double>(columns_ - 1)));
}

int ObjectIndex::row(double y) const {
  const double cell = std::floor((y - origin_.y()) / cell_);
  return static_cast<int>(std::clamp(cell, 0.0, static_cast<double>(rows_ - 1)));
}

template <typename Test>
std::optional<std::size_t> ObjectIndex::first_along(const Vec2& a, const Vec2& b, double pad,
                                                    std::optional<std::size_t> except, const Test& meets) {
  std::optional<std::size_t> found;
  visit_along(a, b, pad, except, [&](std::size_t i) {
    if (meets(discs_[i])) {
      found = i;
      return true;
    }
    return false;
  });
  return found;
}

template <typename Visit>
void ObjectIndex::visit_along(const Vec2& a, const Vec2& b, double pad, std::optional<std::size_t> except,
                              const Visit& visit) {
  if (discs_.empty()) {
    return;
  }
  if (++stamp_ == 0) {  // wrapped: forget every old stamp
    std::fill(seen_.begin(), seen_.end(), 0);
    stamp_ = 1;
  }
  // Walk the segment in pieces about one bucket long, looking in the buckets
  // around each piece, so a long corridor visits O(length / cell) buckets.
  const double reach = pad + max_radius_;
  const double length = (b - a).norm();
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / cell_)));
  for (int piece = 0; piece < pieces; ++piece) {
    const Vec2 p = a + (b - a) * (static_cast<double>(piece) / pieces);
    const Vec2 q = a + (b - a) * (static_cast<double>(piece + 1) / pieces);
    const int x0 = column(std::min(p.x(), q.x()) - reach);
    const int x1 = column(std::max(p.x(), q.x()) + reach);
    const int y0 = row(std::min(p.y(), q.y()) - reach);
    const int y1 = row(std::max(p.y(), q.y()) + reach);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const std::size_t bucket = static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) +
                                   static_cast<std::size_t>(x);
        for (std::size_t m = bucket_start_[bucket]; m < bucket_start_[bucket + 1]; ++m) {
          const std::size_t i = members_[m];
          if (seen_[i] == stamp_ || alive_[i] == 0 || moved_[i] != 0 || (except && *except == i)) {
            continue;
          }
          seen_[i] = stamp_;
          if (visit(i)) {
            return;
          }
        }
      }
    }
  }
  for (const std::size_t i : wanderers_) {
    if (seen_[i] != stamp_ && alive_[i] != 0 && !(except && *except == i)) {
      seen_[i] = stamp_;
      if (visit(i)) {
        return;
      }
    }
  }
}

std::optional<std::size_t> ObjectIndex::disc_meets(const Disc& query, std::optional<std::size_t> except) {
  return first_along(query.center, query.center, query.radius, except, [&](const Disc& other) {
    const double reach = query.radius + other.radius;
    return (other.center - query.center).squaredNorm() < reach * reach;
  });
}

std::optional<std::size_t> ObjectIndex::rectangle_meets(const geometry::OrientedRect& rectangle,
                                                        std::optional<std::size_t> except) {
  const Vec2 half_axis = rectangle.axis() * (0.5 * rectangle.length());
  return first_along(rectangle.center() - half_axis, rectangle.center() + half_axis, 0.5 * rectangle.width(), except,
                     [&](const Disc& other) { return rectangle.intersects(other); });
}

std::optional<std::size_t> ObjectIndex::sweep_meets(const Vec2& a, const Vec2& b, double radius,
                                                    std::optional<std::size_t> except) {
  return first_along(a, b, radius, except,
                     [&](const Disc& other) { return !geometry::swept_disc_clear(a, b, radius, other); });
}


void ObjectIndex::visit_meeting(const geometry::OrientedRect& rectangle, std::optional<std::size_t> except,
                                const std::function<bool(std::size_t)>& visit) {
  const Vec2 half_axis = rectangle.axis() * (0.5 * rectangle.length());
  visit_along(rectangle.center() - half_axis, rectangle.center() + half_axis, 0.5 * rectangle.width(), except,
              [&](std::size_t i) { return rectangle.intersects(discs_[i]) && visit(i); });
}

void ObjectIndex::rectangle_all(const geometry::OrientedRect& rectangle, std::optional<std::size_t> except,
                                std::vector<std::size_t>& out) {
  const Vec2 half_axis = rectangle.axis() * (0.5 * rectangle.length());
  visit_along(rectangle.center() - half_axis, rectangle.center() + half_axis, 0.5 * rectangle.width(), except,
              [&](std::size_t i) {
                if (rectangle.intersects(discs_[i])) {
                  out.push_back(i);
                }
                return false;
              });
}

void ObjectIndex::disc_all(const Disc& query, std::optional<std::size_t> except, std::vector<std::size_t>& out) {
  visit_along(query.center, query.center, query.radius, except, [&](std::size_t i) {
    const double reach = query.radius + discs_[i].radius;
    if ((discs_[i].center - query.center).squaredNorm() < reach * reach) {
      out.push_back(i);
    }
    return false;
  });
}

}  // namespace terraclean::planning
