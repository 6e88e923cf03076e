#pragma once
// Patterns of the synthetic camera's floor plane, evaluated at floor points
// [m]: anti-aliased coverage of shapes, the floor's value-noise texture and
// the ArUco marker as a function of marker coordinates. Private to
// camera_renderer.cpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/aruco.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/types.hpp"

namespace terraclean::vision::floor_patterns {

using geometry::Vec2;

/// Fraction of a pixel of side `metres_per_pixel` covered by a shape whose
/// signed distance at the pixel centre is `signed_distance` [m] (negative
/// inside): a one-pixel linear ramp across the edge.
inline double coverage(double signed_distance, double metres_per_pixel) {
  return std::clamp(0.5 - signed_distance / metres_per_pixel, 0.0, 1.0);
}

/// Signed distance [m] from (a, b) to the rectangle |a| <= half_a, |b| <= half_b.
inline double box_distance(double a, double b, double half_a, double half_b) {
  const double qa = std::abs(a) - half_a;
  const double qb = std::abs(b) - half_b;
  const double oa = std::max(qa, 0.0);
  const double ob = std::max(qb, 0.0);
  const double outside = oa > 0.0 && ob > 0.0 ? std::sqrt(oa * oa + ob * ob) : oa + ob;
  return outside + std::min(std::max(qa, qb), 0.0);
}

/// floor(x) for |x| < 2^62, inline (std::floor is a library call on baseline x86-64).
inline double floor_small(double x) {
  const auto t = static_cast<double>(static_cast<std::int64_t>(x));
  return t > x ? t - 1.0 : t;
}

inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Smooth value noise in [-1, 1] on a square lattice of `cell` [m], seeded:
/// a random value at each lattice point, smoothstep-interpolated. Values
/// over `bounds` are tabulated once; beyond, they are hashed as needed (the
/// same values either way).
class ValueNoise {
 public:
  ValueNoise(double cell, std::uint64_t seed, const geometry::Bounds& bounds) : cell_(cell), seed_(seed) {
    constexpr double kMaxTable = 4e6;  // lattice points
    const double nx = std::floor(bounds.max.x() / cell) - std::floor(bounds.min.x() / cell) + 2.0;
    const double ny = std::floor(bounds.max.y() / cell) - std::floor(bounds.min.y() / cell) + 2.0;
    if (!(nx > 0.0 && ny > 0.0 && nx * ny <= kMaxTable)) {
      return;
    }
    x0_ = static_cast<std::int64_t>(std::floor(bounds.min.x() / cell));
    y0_ = static_cast<std::int64_t>(std::floor(bounds.min.y() / cell));
    nx_ = static_cast<std::int64_t>(nx);
    ny_ = static_cast<std::int64_t>(ny);
    table_.resize(static_cast<std::size_t>(nx_ * ny_));
    for (std::int64_t j = 0; j < ny_; ++j) {
      for (std::int64_t i = 0; i < nx_; ++i) {
        table_[static_cast<std::size_t>(j * nx_ + i)] = hashed(x0_ + i, y0_ + j);
      }
    }
  }

  double at(const Vec2& p) const {
    constexpr double kFar = 0x1.0p60;  // lattice cells; a pixel this far sees no texture anyway
    const double x = std::clamp(p.x() / cell_, -kFar, kFar);
    const double y = std::clamp(p.y() / cell_, -kFar, kFar);
    const double fx = floor_small(x);
    const double fy = floor_small(y);
    const auto ix = static_cast<std::int64_t>(fx);
    const auto iy = static_cast<std::int64_t>(fy);
    const double tx = x - fx;
    const double ty = y - fy;
    const double sx = tx * tx * (3.0 - 2.0 * tx);
    const double sy = ty * ty * (3.0 - 2.0 * ty);
    const double v00 = lattice(ix, iy);
    const double v01 = lattice(ix, iy + 1);
    const double bottom = v00 + sx * (lattice(ix + 1, iy) - v00);
    const double top = v01 + sx * (lattice(ix + 1, iy + 1) - v01);
    return bottom + sy * (top - bottom);
  }

 private:
  double hashed(std::int64_t i, std::int64_t j) const {
    const std::uint64_t h = mix64(seed_ ^ (static_cast<std::uint64_t>(i) * 0xD6E8FEB86659FD93ULL) ^
                                  (static_cast<std::uint64_t>(j) * 0x9FB21C651E98DF25ULL));
    return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
  }

  double lattice(std::int64_t i, std::int64_t j) const {
    const std::int64_t ti = i - x0_;
    const std::int64_t tj = j - y0_;
    if (ti >= 0 && ti < nx_ && tj >= 0 && tj < ny_) {
      return table_[static_cast<std::size_t>(tj * nx_ + ti)];
    }
    return hashed(i, j);
  }

  double cell_;
  std::uint64_t seed_;
  std::int64_t x0_ = 0;
  std::int64_t y0_ = 0;
  std::int64_t nx_ = 0;
  std::int64_t ny_ = 0;
  std::vector<double> table_;
};

/// The floor's mottling, in [-1, 1]: blotches of ~9 cm with a finer ~2.5 cm grain.
class FloorTexture {
 public:
  FloorTexture(std::uint64_t seed, const geometry::Bounds& bounds)
      : blotches_(0.09, seed, bounds), grain_(0.025, seed ^ 0x5851F42D4C957F2DULL, bounds) {}
  double at(const Vec2& p) const { return 0.65 * blotches_.at(p) + 0.35 * grain_.at(p); }

 private:
  ValueNoise blotches_;
  ValueNoise grain_;
};

/// An ArUco marker of DICT_4X4_50 as a function of floor coordinates: `a`
/// along its top edge (corner 0 to corner 1) and `b` down its left edge
/// (corner 0 to corner 3), from its centre [m]. Outside the 6 x 6 cells
/// (border included) it is white.
class MarkerPattern {
 public:
  MarkerPattern(int id, double size) : cell_(size / 6.0) {
    const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    if (id < 0 || id >= dictionary->bytesList.rows) {
      throw std::invalid_argument("ArUco DICT_4X4_50 marker id must be in [0, " +
                                  std::to_string(dictionary->bytesList.rows) + "), got " + std::to_string(id));
    }
    if (!(size > 0.0)) {
      throw std::invalid_argument("marker size must be > 0, got " + std::to_string(size));
    }
    cv::Mat image;
    dictionary->drawMarker(id, 6, image, 1);  // one pixel per cell
    for (int row = 0; row < 6; ++row) {
      for (int column = 0; column < 6; ++column) {
        white_[static_cast<std::size_t>(row * 6 + column)] = image.at<std::uint8_t>(row, column) > 127 ? 1.0 : 0.0;
      }
    }
  }

  double cell() const { return cell_; }

  /// The white fraction of a pixel of side `metres_per_pixel` centred on
  /// (a, b) [m]: the cells box-filtered over the pixel's footprint.
  double white(double a, double b, double metres_per_pixel) const {
    const double half = std::clamp(0.5 * metres_per_pixel / cell_, 1e-6, 0.5);  // [cells]
    const auto weights = [half](double x, int& index, std::array<double, 3>& w) {
      const double fx = floor_small(std::clamp(x, -1e6, 1e6));
      index = static_cast<int>(fx);
      const double t = x - fx;
      w[0] = std::max(0.0, half - t) / (2.0 * half);
      w[2] = std::max(0.0, t - (1.0 - half)) / (2.0 * half);
      w[1] = 1.0 - w[0] - w[2];
    };
    int column = 0;
    int row = 0;
    std::array<double, 3> wa{};
    std::array<double, 3> wb{};
    weights(a / cell_ + 3.0, column, wa);
    weights(b / cell_ + 3.0, row, wb);
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (wb[static_cast<std::size_t>(i)] == 0.0) {
        continue;
      }
      for (int j = 0; j < 3; ++j) {
        const double w = wb[static_cast<std::size_t>(i)] * wa[static_cast<std::size_t>(j)];
        if (w != 0.0) {
          sum += w * cell_white(row + i - 1, column + j - 1);
        }
      }
    }
    return sum;
  }

 private:
  double cell_white(int row, int column) const {
    if (row < 0 || row >= 6 || column < 0 || column >= 6) {
      return 1.0;
    }
    return white_[static_cast<std::size_t>(row * 6 + column)];
  }

  double cell_;
  std::array<double, 36> white_{};
};

/// A frame on the floor at `center` [m] turned by `heading` [rad]: a along
/// the heading, b across it to the right. For a marker, a runs from corner 0
/// to corner 1 and b from corner 0 to corner 3, so that it reads unmirrored
/// from above.
struct OrientedFrame {
  Vec2 center;
  double cos_h;
  double sin_h;

  OrientedFrame(const Vec2& c, double heading) : center(c), cos_h(std::cos(heading)), sin_h(std::sin(heading)) {}
  double a(const Vec2& p) const { return (p.x() - center.x()) * cos_h + (p.y() - center.y()) * sin_h; }
  double b(const Vec2& p) const { return (p.x() - center.x()) * sin_h - (p.y() - center.y()) * cos_h; }
};

}  // namespace terraclean::vision::floor_patterns
