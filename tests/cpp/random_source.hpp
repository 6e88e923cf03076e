#pragma once
// A deterministic random source for property tests, with its own uniform
// conversion (the standard distributions differ between library
// implementations), and the special numbers the tests feed in.

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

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
  /// A unit vector in a uniformly random direction.
  Vec2 direction() {
    const double angle = uniform(0.0, 2.0 * kPi);
    return {std::cos(angle), std::sin(angle)};
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace terraclean::test
