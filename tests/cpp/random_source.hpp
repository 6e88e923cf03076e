#pragma once
// A deterministic random source for property tests, with its own uniform
// conversion (the standard distributions differ between library
// implementations), and the special numbers the tests feed in.

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "terraclean/geometry/types.hpp"

namespace terraclean::test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

class RandomSource {
 public:
  using Vec2 = geometry::Vec2;

  explicit RandomSource(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform in {0, ..., n - 1}.
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(uniform() * static_cast<double>(n)); }
  /// Uniform in the box [lo, hi] x [lo, hi].
  Vec2 in_box(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi)}; }
  /// Uniform in the box with corners lo and hi.
  Vec2 in_box(const Vec2& lo, const Vec2& hi) { return {uniform(lo.x(), hi.x()), uniform(lo.y(), hi.y())}; }
  /// A random strictly convex polygon, counter-clockwise: points on a rotated
  /// ellipse at increasing angles, no gap smaller than 2 pi / (5 n).
  std::vector<Vec2> convex_polygon(std::size_t n) {
    std::vector<double> gaps(n);
    double total = 0.0;
    for (double& gap : gaps) {
      gap = uniform(0.2, 1.0);
      total += gap;
    }
    const double semi_x = uniform(0.3, 3.0);
    const double semi_y = uniform(0.3, 3.0);
    const Vec2 u = direction();
    const Vec2 center(uniform(-5.0, 5.0), uniform(-5.0, 5.0));
    const Vec2 v(-u.y(), u.x());
    std::vector<Vec2> vertices;
    double angle = uniform(0.0, 2.0 * kPi);
    for (const double gap : gaps) {
      vertices.push_back(center + semi_x * std::cos(angle) * u + semi_y * std::sin(angle) * v);
      angle += 2.0 * kPi * gap / total;
    }
    return vertices;
  }

  /// A unit vector in a uniformly random direction.
  Vec2 direction() {
    const double angle = uniform(0.0, 2.0 * kPi);
    return {std::cos(angle), std::sin(angle)};
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace terraclean::test
