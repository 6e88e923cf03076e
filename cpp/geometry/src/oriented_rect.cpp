#include "terraclean/geometry/oriented_rect.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace terraclean::geometry {

namespace {

/// The unit normal: the axis turned by +90 degrees.
Vec2 normal_of(const Vec2& axis) { return {-axis.y(), axis.x()}; }

/// Half of the rectangle's extent along the unit vector `n`.
double half_projection(const OrientedRect& rect, const Vec2& n) {
  return 0.5 * rect.length() * std::abs(rect.axis().dot(n)) +
         0.5 * rect.width() * std::abs(normal_of(rect.axis()).dot(n));
}

}  // namespace

OrientedRect::OrientedRect(const Vec2& center, double length, double width, double angle)
    : center_(center), length_(length), width_(width), angle_(angle), axis_(unit_vector(angle)) {
  if (!center.allFinite() || !std::isfinite(angle)) {
    throw std::invalid_argument("OrientedRect: the centre and the angle must be finite");
  }
  if (!std::isfinite(length) || !(length >= 0.0) || !std::isfinite(width) || !(width >= 0.0)) {
    throw std::invalid_argument("OrientedRect: the length and the width must be finite and >= 0, got " +
                                std::to_string(length) + " and " + std::to_string(width));
  }
}

OrientedRect OrientedRect::from_axis(const Vec2& start, const Vec2& end, double width) {
  const Vec2 along = end - start;
  const double length = along.norm();
  const double angle = length > 0.0 ? std::atan2(along.y(), along.x()) : 0.0;
  return {0.5 * (start + end), length, width, angle};
}

std::array<Vec2, 4> OrientedRect::corners() const {
  const Vec2 u = (0.5 * length_) * axis_;
  const Vec2 v = (0.5 * width_) * normal_of(axis_);
  return {center_ - u - v, center_ + u - v, center_ + u + v, center_ - u + v};
}

double OrientedRect::circumradius() const { return 0.5 * std::hypot(length_, width_); }

bool OrientedRect::contains(const Vec2& p) const {
  const Vec2 offset = p - center_;
  return std::abs(offset.dot(axis_)) <= 0.5 * length_ && std::abs(offset.dot(normal_of(axis_))) <= 0.5 * width_;
}

double OrientedRect::distance_to(const Vec2& p) const {
  const Vec2 offset = p - center_;
  const double dx = std::max(std::abs(offset.dot(axis_)) - 0.5 * length_, 0.0);
  const double dy = std::max(std::abs(offset.dot(normal_of(axis_))) - 0.5 * width_, 0.0);
  return std::hypot(dx, dy);
}

bool OrientedRect::intersects(const Disc& disc) const { return distance_to(disc.center) < disc.radius; }

bool OrientedRect::intersects(const OrientedRect& other) const {
  const Vec2 offset = other.center_ - center_;
  const Vec2 axes[4] = {axis_, normal_of(axis_), other.axis_, normal_of(other.axis_)};
  for (const Vec2& n : axes) {
    const double separation = std::abs(offset.dot(n)) - half_projection(*this, n) - half_projection(other, n);
    if (separation >= 0.0) {
      return false;
    }
  }
  return true;
}

}  // namespace terraclean::geometry
