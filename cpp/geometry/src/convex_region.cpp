#include "terraclean/geometry/convex_region.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "terraclean/geometry/polygon.hpp"

namespace terraclean::geometry {

namespace {

/// The point of the closed segment [a, b] nearest to `p`; a == b is allowed.
Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_squared = ab.squaredNorm();
  if (!(length_squared > 0.0)) {
    return a;
  }
  const double t = (p - a).dot(ab) / length_squared;
  if (t <= 0.0) {
    return a;
  }
  if (t >= 1.0) {
    return b;
  }
  return a + t * ab;
}

}  // namespace

ConvexRegion ConvexRegion::circle(const Vec2& center, double radius) {
  if (!center.allFinite()) {
    throw std::invalid_argument("ConvexRegion::circle: the centre must have finite coordinates");
  }
  if (!std::isfinite(radius) || !(radius > 0.0)) {
    throw std::invalid_argument("ConvexRegion::circle: the radius must be positive and finite, got " +
                                std::to_string(radius));
  }
  ConvexRegion region;
  region.is_circle_ = true;
  region.center_ = center;
  region.radius_ = radius;
  return region;
}

ConvexRegion ConvexRegion::polygon(std::vector<Vec2> vertices) {
  const PolygonDefect defect = check_convex_polygon(vertices);
  if (defect != PolygonDefect::none) {
    throw std::invalid_argument("ConvexRegion::polygon: the polygon " + std::string(describe(defect)));
  }
  ConvexRegion region;
  region.vertices_ = to_counter_clockwise(std::move(vertices));
  Vec2 sum{0.0, 0.0};
  for (const Vec2& v : region.vertices_) {
    sum += v;
  }
  region.center_ = sum / static_cast<double>(region.vertices_.size());
  return region;
}

ConvexRegion ConvexRegion::square(const Vec2& center, double side) {
  if (!std::isfinite(side) || !(side > 0.0)) {
    throw std::invalid_argument("ConvexRegion::square: the side must be positive and finite, got " +
                                std::to_string(side));
  }
  const double h = 0.5 * side;
  return polygon({center + Vec2(-h, -h), center + Vec2(h, -h), center + Vec2(h, h), center + Vec2(-h, h)});
}

double ConvexRegion::area() const {
  if (is_circle_) {
    return std::numbers::pi * radius_ * radius_;
  }
  return signed_area(vertices_);
}

Bounds ConvexRegion::bounds() const {
  if (is_circle_) {
    const Vec2 r{radius_, radius_};
    return {center_ - r, center_ + r};
  }
  Bounds box{vertices_.front(), vertices_.front()};
  for (const Vec2& v : vertices_) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

double ConvexRegion::extent() const {
  const Bounds box = bounds();
  const Vec2 size = box.max - box.min;
  return std::max(size.x(), size.y());
}

bool ConvexRegion::operator==(const ConvexRegion& other) const {
  if (is_circle_ != other.is_circle_ || center_ != other.center_ || radius_ != other.radius_ ||
      vertices_.size() != other.vertices_.size()) {
    return false;
  }
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    if (vertices_[i] != other.vertices_[i]) {
      return false;
    }
  }
  return true;
}

bool ConvexRegion::contains(const Vec2& p) const {
  if (is_circle_) {
    return (p - center_).norm() <= radius_;
  }
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices_[i];
    const Vec2& b = vertices_[(i + 1) % n];
    if (!(cross(b - a, p - a) >= 0.0)) {  // Also false for NaN.
      return false;
    }
  }
  return true;
}

double ConvexRegion::signed_distance(const Vec2& p) const {
  if (is_circle_) {
    return (p - center_).norm() - radius_;
  }
  // Inside a convex polygon the nearest boundary point is the nearest point
  // of the nearest edge; outside, the nearest point of the polygon is on an
  // edge as well.
  const std::size_t n = vertices_.size();
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices_[i];
    const Vec2& b = vertices_[(i + 1) % n];
    nearest = std::min(nearest, (p - closest_point_on_segment(p, a, b)).norm());
  }
  return contains(p) ? -nearest : nearest;
}

Vec2 ConvexRegion::nearest_boundary_point(const Vec2& p) const {
  if (is_circle_) {
    const Vec2 offset = p - center_;
    const double length = offset.norm();
    if (!(length > 0.0)) {
      return center_ + Vec2(radius_, 0.0);
    }
    return center_ + (radius_ / length) * offset;
  }
  const std::size_t n = vertices_.size();
  Vec2 best = vertices_.front();
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 q = closest_point_on_segment(p, vertices_[i], vertices_[(i + 1) % n]);
    const double distance = (p - q).norm();
    if (distance < best_distance) {  // Strict: ties go to the first edge.
      best_distance = distance;
      best = q;
    }
  }
  return best;
}

std::optional<RayExit> ConvexRegion::ray_exit(const Vec2& origin, const Vec2& direction) const {
  const double length = direction.norm();
  if (!origin.allFinite() || !std::isfinite(length) || !(length > 0.0)) {
    return std::nullopt;
  }
  const Vec2 d = direction / length;

  if (is_circle_) {
    // |m + t d|^2 = r^2 with m = origin - centre and |d| = 1:
    // t^2 + 2 b t + c = 0.
    const Vec2 m = origin - center_;
    const double b = m.dot(d);
    const double c = m.squaredNorm() - radius_ * radius_;
    const double discriminant = b * b - c;
    if (discriminant < 0.0) {
      return std::nullopt;
    }
    const double root = std::sqrt(discriminant);
    // The larger root -b + root, computed without cancellation.
    const double t = b > 0.0 ? -c / (b + root) : root - b;
    if (t < 0.0) {
      return std::nullopt;
    }
    return RayExit{origin + t * d, t};
  }

  // Cyrus-Beck: the ray parameter interval inside every edge's half-plane.
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices_[i];
    const Vec2& b = vertices_[(i + 1) % n];
    const Vec2 edge = b - a;
    const Vec2 outward{edge.y(), -edge.x()};
    // Inside the half-plane iff outward . (origin + t d - a) <= 0.
    const double offset = outward.dot(origin - a);
    const double rate = outward.dot(d);
    if (rate == 0.0) {
      if (offset > 0.0) {
        return std::nullopt;  // Parallel to the edge and outside it.
      }
    } else if (rate > 0.0) {
      t_exit = std::min(t_exit, -offset / rate);
    } else {
      t_enter = std::max(t_enter, -offset / rate);
    }
  }
  if (t_enter > t_exit || t_exit < 0.0 || !std::isfinite(t_exit)) {
    return std::nullopt;
  }
  return RayExit{origin + t_exit * d, t_exit};
}

bool ConvexRegion::contains_disc(const Disc& disc) const { return signed_distance(disc.center) <= -disc.radius; }

bool ConvexRegion::disc_outside(const Disc& disc) const { return signed_distance(disc.center) >= disc.radius; }

}  // namespace terraclean::geometry
