#pragma once
/// The plan checker's own plane geometry (see plan_checker.hpp): points,
/// segments, rectangles along an axis, and the territory, a disc or a convex
/// polygon. A second implementation, deliberately sharing no code with the
/// project's geometry library.
///
/// All lengths are in metres and all angles in radians.

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace terraclean::test::checker {

constexpr double kPi = 3.14159265358979323846;

/// Two boundary distances closer than this count as a tie: the nearest
/// boundary point, and so the minimal heading, is then not unique [m].
constexpr double kTieTolerance = 1e-6;

/// A point or vector of the plane [m].
struct Point {
  double x = 0.0;
  double y = 0.0;
};

inline Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
inline Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double norm(Point a) { return std::hypot(a.x, a.y); }
inline double distance(Point a, Point b) { return norm(a - b); }

/// The unit vector of heading `angle` [rad].
inline Point heading_vector(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// `u` turned a quarter turn counter-clockwise.
inline Point left_normal(Point u) { return {-u.y, u.x}; }

/// `angle` wrapped to [-pi, pi] [rad].
inline double wrap_angle(double angle) { return std::remainder(angle, 2.0 * kPi); }

/// Coordinate of `p` along the axis through `c` with unit direction `u`:
/// positive ahead of `c` [m].
inline double along_axis(Point p, Point c, Point u) { return dot(p - c, u); }

/// Distance of `p` from the axis through `c` along `u` [m].
inline double axis_offset(Point p, Point c, Point u) { return std::abs(dot(p - c, left_normal(u))); }

/// Distance from `p` to the segment from `a` to `b` [m].
double distance_to_segment(Point p, Point a, Point b);

/// Distance from `p` to the rectangle that runs `length` from `origin` along
/// the unit vector `u`, `half_width` to each side of its axis; 0 inside [m].
double distance_to_corridor(Point p, Point origin, Point u, double length, double half_width);

/// One edge of a counter-clockwise convex polygon, with its outward unit normal.
struct Edge {
  Point from;
  Point to;
  Point outward;
};

/// The territory A: a disc or a convex polygon.
class Territory {
 public:
  static Territory circle(Point center, double radius);

  /// `vertices` in either orientation; they are put counter-clockwise.
  /// Zero-length edges are dropped. Requires a non-degenerate convex polygon.
  static Territory polygon(std::vector<Point> vertices);

  /// Signed area of the polygon: positive for counter-clockwise vertices [m^2].
  static double signed_area(const std::vector<Point>& vertices);

  /// Negative inside (minus the distance to the boundary), positive outside
  /// (the distance to the territory) [m].
  double signed_distance(Point p) const;

  /// Distance from `origin`, inside, along the unit vector `u` to where the
  /// ray leaves the territory [m].
  double exit_distance(Point origin, Point u) const;

  /// The heading from `p`, inside, to its nearest boundary point [rad], or
  /// nothing when that point is not unique (within kTieTolerance).
  std::optional<double> nearest_boundary_heading(Point p) const;

 private:
  bool is_circle_ = false;
  Point center_;
  double radius_ = 0.0;
  std::vector<Edge> edges_;
};

}  // namespace terraclean::test::checker
