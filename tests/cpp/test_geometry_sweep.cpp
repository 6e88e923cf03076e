#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "random_source.hpp"
#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/sweep.hpp"

namespace {

using terraclean::geometry::ConvexRegion;
using terraclean::geometry::Disc;
using terraclean::geometry::distance_to_segment;
using terraclean::geometry::swept_disc_clear;
using terraclean::geometry::swept_disc_clearance;
using terraclean::geometry::swept_disc_inside;
using terraclean::geometry::Vec2;

using terraclean::test::kPi;
using terraclean::test::kInf;

using Rng = terraclean::test::RandomSource;

ConvexRegion random_region(Rng& rng) {
  if (rng.uniform() < 0.3) {
    return ConvexRegion::circle(rng.in_box(-1, 1), rng.uniform(0.5, 3.0));
  }
  // Points on a rotated ellipse at increasing angles.
  const std::size_t n = 3 + rng.index(10);
  std::vector<double> gaps(n);
  double total = 0.0;
  for (double& gap : gaps) {
    gap = rng.uniform(0.2, 1.0);
    total += gap;
  }
  const double semi_x = rng.uniform(0.5, 3.0);
  const double semi_y = rng.uniform(0.5, 3.0);
  const double tilt = rng.uniform(0.0, 2.0 * kPi);
  const Vec2 u(std::cos(tilt), std::sin(tilt));
  const Vec2 v(-u.y(), u.x());
  const Vec2 center = rng.in_box(-1, 1);
  std::vector<Vec2> vertices;
  double angle = rng.uniform(0.0, 2.0 * kPi);
  for (const double gap : gaps) {
    vertices.push_back(center + semi_x * std::cos(angle) * u + semi_y * std::sin(angle) * v);
    angle += 2.0 * kPi * gap / total;
  }
  return ConvexRegion::polygon(vertices);
}

/// Inside test that does not use the library: for a polygon, the triangles
/// from `p` to the edges add up to the area only if `p` is inside.
bool inside_brute(const ConvexRegion& region, const Vec2& p) {
  if (region.is_circle()) {
    return (p - region.center()).squaredNorm() <= region.radius() * region.radius();
  }
  const std::vector<Vec2>& v = region.vertices();
  double fan = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i] - p;
    const Vec2 b = v[(i + 1) % v.size()] - p;
    fan += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
  }
  return fan <= region.area() * (1.0 + 1e-9);
}

// --- distance_to_segment --------------------------------------------------------

TEST(SweepDistanceToSegment, HandComputed) {
  const Vec2 a(-1, 0);
  const Vec2 b(1, 0);
  EXPECT_DOUBLE_EQ(distance_to_segment(Vec2(0, 1), a, b), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_segment(Vec2(0.5, -2), a, b), 2.0);
  EXPECT_DOUBLE_EQ(distance_to_segment(Vec2(2, 1), a, b), std::sqrt(2.0));  // Beyond b.
  EXPECT_DOUBLE_EQ(distance_to_segment(Vec2(-3, 0), a, b), 2.0);            // Beyond a, on the line.
  EXPECT_EQ(distance_to_segment(Vec2(0.25, 0), a, b), 0.0);
  EXPECT_EQ(distance_to_segment(a, a, b), 0.0);
  // Along 30 degrees from the origin, length 2.
  const Vec2 u(std::cos(kPi / 6.0), std::sin(kPi / 6.0));
  const Vec2 n(-u.y(), u.x());
  EXPECT_NEAR(distance_to_segment(1.2 * u + 0.7 * n, Vec2(0, 0), 2.0 * u), 0.7, 1e-15);
  EXPECT_NEAR(distance_to_segment(2.3 * u + 0.4 * n, Vec2(0, 0), 2.0 * u), 0.5, 1e-15);
}

TEST(SweepDistanceToSegment, DegenerateSegmentIsAPoint) {
  EXPECT_DOUBLE_EQ(distance_to_segment(Vec2(3, 4), Vec2(0, 0), Vec2(0, 0)), 5.0);
  EXPECT_EQ(distance_to_segment(Vec2(1, 1), Vec2(1, 1), Vec2(1, 1)), 0.0);
  // So short that its squared length underflows.
  const double d = distance_to_segment(Vec2(3, 4), Vec2(0, 0), Vec2(1e-200, 0));
  EXPECT_TRUE(std::isfinite(d));
  EXPECT_DOUBLE_EQ(d, 5.0);
}

TEST(SweepDistanceToSegment, PropertyAgreesWithSamplingAndIsSymmetric) {
  Rng rng(0x51ee0001);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 a = rng.in_box(-3, 3);
    const Vec2 b = rng.uniform() < 0.05 ? a : rng.in_box(-3, 3);
    const Vec2 p = rng.in_box(-5, 5);
    const double d = distance_to_segment(p, a, b);
    constexpr int kSamples = 2000;
    double brute = kInf;
    for (int k = 0; k <= kSamples; ++k) {
      brute = std::min(brute, (p - (a + (static_cast<double>(k) / kSamples) * (b - a))).norm());
    }
    EXPECT_LE(d, brute + 1e-12);
    EXPECT_GE(d, brute - 0.5 * (b - a).norm() / kSamples - 1e-12);
    EXPECT_NEAR(d, distance_to_segment(p, b, a), 1e-12);
    EXPECT_LE(d, std::min((p - a).norm(), (p - b).norm()) + 1e-15);
  }
}

// --- swept_disc_clearance / swept_disc_clear ------------------------------------------

TEST(SweepClearance, HandComputed) {
  const Vec2 a(0, 0);
  const Vec2 b(2, 0);
  EXPECT_DOUBLE_EQ(swept_disc_clearance(a, b, 0.5, Disc{Vec2(1, 1), 0.25}), 0.25);
  EXPECT_TRUE(swept_disc_clear(a, b, 0.5, Disc{Vec2(1, 1), 0.25}));
  // Touching counts as clear.
  EXPECT_DOUBLE_EQ(swept_disc_clearance(a, b, 0.5, Disc{Vec2(1, 0.75), 0.25}), 0.0);
  EXPECT_TRUE(swept_disc_clear(a, b, 0.5, Disc{Vec2(1, 0.75), 0.25}));
  EXPECT_NEAR(swept_disc_clearance(a, b, 0.5, Disc{Vec2(1, 0.75), 0.3}), -0.05, 1e-15);
  EXPECT_FALSE(swept_disc_clear(a, b, 0.5, Disc{Vec2(1, 0.75), 0.3}));
  // Behind the start and beyond the end.
  EXPECT_DOUBLE_EQ(swept_disc_clearance(a, b, 0.5, Disc{Vec2(-1, 0), 0.25}), 0.25);
  EXPECT_DOUBLE_EQ(swept_disc_clearance(a, b, 0.5, Disc{Vec2(5, 4), 1.0}), 3.5);
  // An obstacle on the path overlaps by both radii.
  EXPECT_DOUBLE_EQ(swept_disc_clearance(a, b, 0.5, Disc{Vec2(1.5, 0), 0.25}), -0.75);
  EXPECT_FALSE(swept_disc_clear(a, b, 0.5, Disc{Vec2(1.5, 0), 0.25}));
  // A standing disc.
  EXPECT_DOUBLE_EQ(swept_disc_clearance(a, a, 1.0, Disc{Vec2(3, 4), 1.0}), 3.0);
}

TEST(SweepClearance, PropertyAgreesWithSampledDiscPositions) {
  Rng rng(0x51ee0002);
  int clear = 0;
  int blocked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 a = rng.in_box(-3, 3);
    const Vec2 b = rng.in_box(-3, 3);
    const double radius = rng.uniform(0.0, 0.5);
    const Disc obstacle{rng.in_box(-4, 4), rng.uniform(0.0, 1.0)};
    constexpr int kSamples = 1000;
    double brute = kInf;
    for (int k = 0; k <= kSamples; ++k) {
      const Vec2 c = a + (static_cast<double>(k) / kSamples) * (b - a);
      brute = std::min(brute, (c - obstacle.center).norm() - radius - obstacle.radius);
    }
    const double clearance = swept_disc_clearance(a, b, radius, obstacle);
    EXPECT_LE(clearance, brute + 1e-12);
    EXPECT_GE(clearance, brute - 0.5 * (b - a).norm() / kSamples - 1e-12);
    const double slack = (b - a).norm() / kSamples;
    if (brute > slack) {
      EXPECT_TRUE(swept_disc_clear(a, b, radius, obstacle));
      ++clear;
    } else if (brute < 0.0) {
      EXPECT_FALSE(swept_disc_clear(a, b, radius, obstacle));
      ++blocked;
    }
  }
  EXPECT_GT(clear, 500);
  EXPECT_GT(blocked, 150);
}

// --- swept_disc_inside ------------------------------------------------------------------

TEST(SweepInside, UnitSquare) {
  const ConvexRegion square = ConvexRegion::polygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)});
  EXPECT_TRUE(swept_disc_inside(square, Vec2(0.3, 0.3), Vec2(0.7, 0.7), 0.3));  // Touching at both ends.
  EXPECT_FALSE(swept_disc_inside(square, Vec2(0.3, 0.3), Vec2(0.7, 0.7), 0.31));
  EXPECT_FALSE(swept_disc_inside(square, Vec2(0.5, 0.5), Vec2(1.5, 0.5), 0.1));  // Leaves the square.
  EXPECT_FALSE(swept_disc_inside(square, Vec2(-0.5, 0.5), Vec2(0.5, 0.5), 0.1));  // Starts outside.
  EXPECT_TRUE(swept_disc_inside(square, Vec2(0.5, 0.5), Vec2(0.5, 0.5), 0.5));   // Standing still.
  EXPECT_TRUE(swept_disc_inside(square, Vec2(0, 0), Vec2(1, 1), 0.0));           // A point along the diagonal.
  EXPECT_FALSE(swept_disc_inside(square, Vec2(0, 0), Vec2(1, 1), 1e-9));
}

TEST(SweepInside, CircleOffTheOrigin) {
  const ConvexRegion circle = ConvexRegion::circle(Vec2(1.5, -0.5), 0.5);
  EXPECT_TRUE(swept_disc_inside(circle, Vec2(1.5, -0.5), Vec2(1.5, -0.5), 0.5));
  // Both ends 0.2 from the centre: room for a radius of 0.3.
  EXPECT_TRUE(swept_disc_inside(circle, Vec2(1.3, -0.5), Vec2(1.7, -0.5), 0.3));
  EXPECT_FALSE(swept_disc_inside(circle, Vec2(1.3, -0.5), Vec2(1.7, -0.5), 0.31));
  // Ends 0.3 from the centre (a radius of 0.2 would touch).
  EXPECT_TRUE(swept_disc_inside(circle, Vec2(1.5, -0.8), Vec2(1.5, -0.2), 0.19));
  EXPECT_FALSE(swept_disc_inside(circle, Vec2(1.5, -0.8), Vec2(1.5, -0.2), 0.21));
  EXPECT_FALSE(swept_disc_inside(circle, Vec2(1.5, -0.5), Vec2(2.5, -0.5), 0.1));
}

TEST(SweepInside, PropertyAgreesWithSampledDiscsAlongTheSegment) {
  Rng rng(0x51ee0003);
  int checked[2] = {0, 0};
  for (int trial = 0; trial < 1500; ++trial) {
    const ConvexRegion region = random_region(rng);
    const Vec2 a = region.center() + rng.in_box(-1.0, 1.0);
    const Vec2 b = region.center() + rng.in_box(-2.0, 2.0);
    const double radius = rng.uniform(0.0, 0.8);
    const double margin = 2e-3;
    // True if every sampled point of discs of `r` centred along [a, b] is
    // in the region (and for r == 0, the centres).
    auto all_inside = [&](double r) {
      for (int k = 0; k <= 32; ++k) {
        const Vec2 c = a + (k / 32.0) * (b - a);
        if (!inside_brute(region, c)) {
          return false;
        }
        for (int j = 0; j < 128; ++j) {
          const double angle = 2.0 * kPi * j / 128.0;
          if (!inside_brute(region, c + r * Vec2(std::cos(angle), std::sin(angle)))) {
            return false;
          }
        }
      }
      return true;
    };
    const bool inside = swept_disc_inside(region, a, b, radius);
    if (all_inside(radius + margin)) {
      EXPECT_TRUE(inside) << "trial " << trial;
      ++checked[1];
    } else if (!all_inside(std::max(radius - margin, 0.0))) {
      EXPECT_FALSE(inside) << "trial " << trial;
      ++checked[0];
    }
    // Exactness: inside means every intermediate disc is contained.
    if (inside) {
      for (int k = 0; k <= 16; ++k) {
        const Vec2 c = a + (k / 16.0) * (b - a);
        EXPECT_LE(region.signed_distance(c), -radius + 1e-12) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(checked[0], 300);
  EXPECT_GT(checked[1], 300);
}

}  // namespace
