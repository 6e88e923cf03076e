#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "eigen_near.hpp"
#include "random_source.hpp"
#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/geometry/polygon.hpp"

namespace {

using terraclean::geometry::ConvexRegion;
using terraclean::geometry::Disc;
using terraclean::geometry::OrientedRect;
using terraclean::geometry::signed_area;
using terraclean::geometry::unit_vector;
using terraclean::geometry::Vec2;

using terraclean::test::kPi;
using terraclean::test::kNaN;
using terraclean::test::kInf;

using Rng = terraclean::test::RandomSource;

OrientedRect random_rect(Rng& rng, double spread) {
  return OrientedRect(rng.in_box(-spread, spread), rng.uniform(0.1, 2.0), rng.uniform(0.1, 2.0),
                      rng.uniform(-kPi, kPi));
}

/// Points of the closed rectangle on a (steps + 1)^2 grid, boundary included.
std::vector<Vec2> sample_rect(const OrientedRect& rect, int steps) {
  const Vec2 u = rect.axis();
  const Vec2 v(-u.y(), u.x());
  std::vector<Vec2> samples;
  for (int i = 0; i <= steps; ++i) {
    for (int j = 0; j <= steps; ++j) {
      const double s = -0.5 + static_cast<double>(i) / steps;
      const double t = -0.5 + static_cast<double>(j) / steps;
      samples.push_back(rect.center() + s * rect.length() * u + t * rect.width() * v);
    }
  }
  return samples;
}

/// How deep `p` lies inside `rect` [m], computed from its frame by hand:
/// positive inside, negative outside.
double depth_in(const OrientedRect& rect, const Vec2& p) {
  const double c = std::cos(rect.angle());
  const double s = std::sin(rect.angle());
  const Vec2 d = p - rect.center();
  const double along = c * d.x() + s * d.y();
  const double across = -s * d.x() + c * d.y();
  return std::min(0.5 * rect.length() - std::abs(along), 0.5 * rect.width() - std::abs(across));
}

// --- construction ------------------------------------------------------------

TEST(OrientedRectBuild, AxisAlignedCornersAndSize) {
  const OrientedRect rect(Vec2(0, 0), 2.0, 1.0, 0.0);
  EXPECT_EIGEN_NEAR(rect.center(), Vec2(0, 0), 0.0);
  EXPECT_EQ(rect.length(), 2.0);
  EXPECT_EQ(rect.width(), 1.0);
  EXPECT_EQ(rect.angle(), 0.0);
  EXPECT_EIGEN_NEAR(rect.axis(), Vec2(1, 0), 0.0);
  const std::array<Vec2, 4> corners = rect.corners();
  EXPECT_EIGEN_NEAR(corners[0], Vec2(-1, -0.5), 0.0);
  EXPECT_EIGEN_NEAR(corners[1], Vec2(1, -0.5), 0.0);
  EXPECT_EIGEN_NEAR(corners[2], Vec2(1, 0.5), 0.0);
  EXPECT_EIGEN_NEAR(corners[3], Vec2(-1, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(rect.circumradius(), std::sqrt(5.0) / 2.0);
}

TEST(OrientedRectBuild, ThirtyDegrees) {
  const OrientedRect rect(Vec2(1, 2), 2.0, 1.0, kPi / 6.0);
  const double r3 = std::sqrt(3.0);
  EXPECT_EIGEN_NEAR(rect.axis(), Vec2(r3 / 2.0, 0.5), 1e-15);
  const std::array<Vec2, 4> corners = rect.corners();
  EXPECT_EIGEN_NEAR(corners[0], Vec2(1.0 - r3 / 2.0 + 0.25, 1.5 - r3 / 4.0), 1e-15);
  EXPECT_EIGEN_NEAR(corners[1], Vec2(1.0 + r3 / 2.0 + 0.25, 2.5 - r3 / 4.0), 1e-15);
  EXPECT_EIGEN_NEAR(corners[2], Vec2(1.0 + r3 / 2.0 - 0.25, 2.5 + r3 / 4.0), 1e-15);
  EXPECT_EIGEN_NEAR(corners[3], Vec2(1.0 - r3 / 2.0 - 0.25, 1.5 + r3 / 4.0), 1e-15);
}

TEST(OrientedRectBuild, FortyFiveDegreesIsADiamond) {
  const OrientedRect diamond(Vec2(0, 0), std::sqrt(2.0), std::sqrt(2.0), kPi / 4.0);
  const std::array<Vec2, 4> corners = diamond.corners();
  EXPECT_EIGEN_NEAR(corners[0], Vec2(0, -1), 1e-15);
  EXPECT_EIGEN_NEAR(corners[1], Vec2(1, 0), 1e-15);
  EXPECT_EIGEN_NEAR(corners[2], Vec2(0, 1), 1e-15);
  EXPECT_EIGEN_NEAR(corners[3], Vec2(-1, 0), 1e-15);
  EXPECT_DOUBLE_EQ(diamond.circumradius(), 1.0);
}

TEST(OrientedRectBuild, FromAxis) {
  const OrientedRect rect = OrientedRect::from_axis(Vec2(1, 1), Vec2(4, 5), 0.5);
  EXPECT_EIGEN_NEAR(rect.center(), Vec2(2.5, 3), 0.0);
  EXPECT_DOUBLE_EQ(rect.length(), 5.0);
  EXPECT_EQ(rect.width(), 0.5);
  EXPECT_DOUBLE_EQ(rect.angle(), std::atan2(4.0, 3.0));
  EXPECT_EIGEN_NEAR(rect.axis(), Vec2(0.6, 0.8), 1e-15);
  const std::array<Vec2, 4> corners = rect.corners();
  EXPECT_EIGEN_NEAR(corners[0], Vec2(1.2, 0.85), 1e-15);  // start - 0.25 * (-0.8, 0.6)
  EXPECT_EIGEN_NEAR(corners[3], Vec2(0.8, 1.15), 1e-15);
}

TEST(OrientedRectBuild, FromAxisOfZeroLength) {
  const OrientedRect rect = OrientedRect::from_axis(Vec2(1.5, -0.5), Vec2(1.5, -0.5), 0.4);
  EXPECT_EIGEN_NEAR(rect.center(), Vec2(1.5, -0.5), 0.0);
  EXPECT_EQ(rect.length(), 0.0);
  EXPECT_EQ(rect.angle(), 0.0);
  EXPECT_EIGEN_NEAR(rect.axis(), Vec2(1, 0), 0.0);
  EXPECT_TRUE(rect.contains(Vec2(1.5, -0.3)));
  EXPECT_FALSE(rect.contains(Vec2(1.51, -0.5)));
  EXPECT_DOUBLE_EQ(rect.distance_to(Vec2(2.5, -0.5)), 1.0);
}

TEST(OrientedRectBuild, RejectsNegativeOrNonFiniteSizes) {
  EXPECT_THROW(OrientedRect(Vec2(0, 0), -1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(OrientedRect(Vec2(0, 0), 1.0, -1e-9, 0.0), std::invalid_argument);
  EXPECT_THROW(OrientedRect(Vec2(0, 0), kNaN, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(OrientedRect(Vec2(0, 0), 1.0, kInf, 0.0), std::invalid_argument);
  EXPECT_THROW(OrientedRect(Vec2(kNaN, 0), 1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(OrientedRect(Vec2(0, 0), 1.0, 1.0, kNaN), std::invalid_argument);
  EXPECT_NO_THROW(OrientedRect(Vec2(0, 0), 0.0, 0.0, 0.0));
}

TEST(UnitVector, IsCosineAndSine) {
  EXPECT_EIGEN_NEAR(unit_vector(0.0), Vec2(1, 0), 0.0);
  EXPECT_EIGEN_NEAR(unit_vector(kPi / 2.0), Vec2(0, 1), 1e-15);
  EXPECT_EIGEN_NEAR(unit_vector(kPi / 6.0), Vec2(std::sqrt(3.0) / 2.0, 0.5), 1e-15);
  EXPECT_EIGEN_NEAR(unit_vector(-3.0 * kPi / 4.0), Vec2(-std::sqrt(0.5), -std::sqrt(0.5)), 1e-15);
}

// --- contains / distance_to --------------------------------------------------------

TEST(OrientedRectDistance, ThirtyDegrees) {
  const OrientedRect rect(Vec2(1, 2), 2.0, 1.0, kPi / 6.0);
  const Vec2 u = rect.axis();
  const Vec2 v(-u.y(), u.x());
  const Vec2 c = rect.center();
  EXPECT_TRUE(rect.contains(c));
  EXPECT_TRUE(rect.contains(c + 0.9 * u + 0.4 * v));
  EXPECT_FALSE(rect.contains(c + 1.1 * u));
  EXPECT_FALSE(rect.contains(c - 0.6 * v));
  EXPECT_EQ(rect.distance_to(c + 0.5 * u - 0.2 * v), 0.0);
  EXPECT_NEAR(rect.distance_to(c + 1.1 * u), 0.1, 1e-15);
  EXPECT_NEAR(rect.distance_to(c - 0.6 * v), 0.1, 1e-15);
  EXPECT_NEAR(rect.distance_to(c - 1.3 * u + 0.8 * v), std::hypot(0.3, 0.3), 1e-15);
}

TEST(OrientedRectDistance, FortyFiveDegrees) {
  const OrientedRect diamond(Vec2(0, 0), std::sqrt(2.0), std::sqrt(2.0), kPi / 4.0);
  EXPECT_TRUE(diamond.contains(Vec2(0.9, 0)));
  EXPECT_TRUE(diamond.contains(Vec2(0.49, 0.49)));
  EXPECT_FALSE(diamond.contains(Vec2(0.51, 0.51)));
  EXPECT_FALSE(diamond.contains(Vec2(1.01, 0)));
  EXPECT_NEAR(diamond.distance_to(Vec2(1, 1)), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(diamond.distance_to(Vec2(2, 0)), 1.0, 1e-15);  // Beyond the corner (1, 0).
  EXPECT_NEAR(diamond.distance_to(Vec2(-1, -1)), std::sqrt(0.5), 1e-15);
}

// --- intersects(Disc) -----------------------------------------------------------------

TEST(OrientedRectDisc, TouchingIsNotIntersecting) {
  const OrientedRect rect(Vec2(0, 0), 2.0, 1.0, 0.0);
  EXPECT_FALSE(rect.intersects(Disc{Vec2(2, 0), 1.0}));
  EXPECT_TRUE(rect.intersects(Disc{Vec2(2, 0), 1.0 + 1e-12}));
  EXPECT_FALSE(rect.intersects(Disc{Vec2(0, 1.5), 1.0}));
  EXPECT_TRUE(rect.intersects(Disc{Vec2(0, 0), 0.01}));
  EXPECT_FALSE(rect.intersects(Disc{Vec2(0, 0), 0.0}));  // A point has no interior.
  EXPECT_TRUE(rect.intersects(Disc{Vec2(0.3, 0.2), 10.0}));  // Swallowing the rectangle.
}

TEST(OrientedRectDisc, RotatedRectangles) {
  const OrientedRect diamond(Vec2(0, 0), std::sqrt(2.0), std::sqrt(2.0), kPi / 4.0);
  EXPECT_FALSE(diamond.intersects(Disc{Vec2(1, 1), 0.70}));
  EXPECT_TRUE(diamond.intersects(Disc{Vec2(1, 1), 0.72}));
  const OrientedRect rect(Vec2(1, 2), 2.0, 1.0, kPi / 6.0);
  const Vec2 beyond_end = rect.center() + 1.1 * rect.axis();
  EXPECT_FALSE(rect.intersects(Disc{beyond_end, 0.09}));
  EXPECT_TRUE(rect.intersects(Disc{beyond_end, 0.11}));
}

// --- intersects(OrientedRect) -----------------------------------------------------------

TEST(OrientedRectOverlap, AxisAlignedTouchingIsNotIntersecting) {
  const OrientedRect a(Vec2(0, 0), 2.0, 1.0, 0.0);
  EXPECT_FALSE(a.intersects(OrientedRect(Vec2(2, 0), 2.0, 1.0, 0.0)));  // Shared edge x = 1.
  EXPECT_FALSE(a.intersects(OrientedRect(Vec2(0, 1), 2.0, 1.0, 0.0)));  // Shared edge y = 0.5.
  EXPECT_FALSE(a.intersects(OrientedRect(Vec2(2, 1), 2.0, 1.0, 0.0)));  // Shared corner.
  EXPECT_TRUE(a.intersects(OrientedRect(Vec2(1.9, 0), 2.0, 1.0, 0.0)));
  EXPECT_TRUE(a.intersects(OrientedRect(Vec2(0.1, -0.2), 0.1, 0.1, 0.3)));  // Contained.
  EXPECT_TRUE(a.intersects(a));
  EXPECT_FALSE(a.intersects(OrientedRect(Vec2(5, 5), 2.0, 1.0, 1.0)));
}

TEST(OrientedRectOverlap, DiamondAgainstASquareNearItsCorner) {
  const OrientedRect diamond(Vec2(0, 0), std::sqrt(2.0), std::sqrt(2.0), kPi / 4.0);
  EXPECT_FALSE(diamond.intersects(OrientedRect(Vec2(1.5 + 1e-9, 0), 1.0, 1.0, 0.0)));
  EXPECT_TRUE(diamond.intersects(OrientedRect(Vec2(1.5 - 1e-9, 0), 1.0, 1.0, 0.0)));
}

TEST(OrientedRectOverlap, SeparatedOnlyAlongTheOtherRectanglesNormal) {
  // The bounding-box axes of the square overlap, but the tilted thin
  // rectangle's own normal separates them.
  const OrientedRect square(Vec2(0, 0), 2.0, 2.0, 0.0);
  const OrientedRect far(Vec2(1.2, 1.2), 2.0, 0.2, -kPi / 4.0);
  const OrientedRect near(Vec2(1.05, 1.05), 2.0, 0.2, -kPi / 4.0);
  EXPECT_FALSE(square.intersects(far));
  EXPECT_FALSE(far.intersects(square));
  EXPECT_TRUE(square.intersects(near));
  EXPECT_TRUE(near.intersects(square));
  // The rotated rectangles at 30 degrees: one axis separates.
  const OrientedRect a(Vec2(0, 0), 2.0, 1.0, kPi / 6.0);
  EXPECT_FALSE(a.intersects(OrientedRect(a.center() + 1.01 * Vec2(-a.axis().y(), a.axis().x()), 2.0, 1.0, kPi / 6.0)));
  EXPECT_TRUE(a.intersects(OrientedRect(a.center() + 0.99 * Vec2(-a.axis().y(), a.axis().x()), 2.0, 1.0, kPi / 6.0)));
}

TEST(OrientedRectOverlap, CrossWithNoCornerInsideTheOther) {
  const OrientedRect a(Vec2(0, 0), 4.0, 0.5, 0.0);
  const OrientedRect b(Vec2(0.3, 0.1), 4.0, 0.5, kPi / 2.0);
  for (const Vec2& corner : a.corners()) {
    EXPECT_FALSE(b.contains(corner));
  }
  for (const Vec2& corner : b.corners()) {
    EXPECT_FALSE(a.contains(corner));
  }
  EXPECT_TRUE(a.intersects(b));
  EXPECT_TRUE(b.intersects(a));
}

// --- properties -------------------------------------------------------------------------

TEST(OrientedRectProperty, CornersAreCounterClockwiseAndOnTheCircumcircle) {
  Rng rng(0xabcd0001);
  for (int trial = 0; trial < 1000; ++trial) {
    const OrientedRect rect = random_rect(rng, 5.0);
    const std::array<Vec2, 4> corners = rect.corners();
    const std::vector<Vec2> polygon(corners.begin(), corners.end());
    EXPECT_NEAR(signed_area(polygon), rect.length() * rect.width(), 1e-12);
    EXPECT_NEAR((corners[1] - corners[0]).norm(), rect.length(), 1e-12);
    EXPECT_NEAR((corners[2] - corners[1]).norm(), rect.width(), 1e-12);
    EXPECT_NEAR(rect.axis().norm(), 1.0, 1e-15);
    EXPECT_NEAR((corners[1] - corners[0]).normalized().dot(rect.axis()), 1.0, 1e-12);
    for (const Vec2& corner : corners) {
      EXPECT_NEAR((corner - rect.center()).norm(), rect.circumradius(), 1e-12);
    }
  }
}

TEST(OrientedRectProperty, ContainsAndDistanceAgreeWithThePolygonOfItsCorners) {
  Rng rng(0xabcd0002);
  for (int trial = 0; trial < 300; ++trial) {
    const OrientedRect rect = random_rect(rng, 3.0);
    const std::array<Vec2, 4> corners = rect.corners();
    const ConvexRegion polygon = ConvexRegion::polygon({corners.begin(), corners.end()});
    for (int k = 0; k < 30; ++k) {
      const Vec2 p = rng.in_box(-6.0, 6.0);
      const double sd = polygon.signed_distance(p);
      EXPECT_NEAR(rect.distance_to(p), std::max(sd, 0.0), 1e-12) << "p = " << p.transpose();
      if (std::abs(sd) > 1e-9) {
        EXPECT_EQ(rect.contains(p), sd < 0.0) << "p = " << p.transpose();
      }
    }
  }
}

TEST(OrientedRectProperty, FromAxisRunsFromStartToEnd) {
  Rng rng(0xabcd0003);
  for (int trial = 0; trial < 500; ++trial) {
    const Vec2 start = rng.in_box(-5, 5);
    const Vec2 end = rng.in_box(-5, 5);
    const double width = rng.uniform(0.0, 1.0);
    const OrientedRect rect = OrientedRect::from_axis(start, end, width);
    EXPECT_NEAR(rect.length(), (end - start).norm(), 1e-12);
    EXPECT_EQ(rect.width(), width);
    EXPECT_EIGEN_NEAR(rect.center(), (0.5 * (start + end)).eval(), 1e-12);
    EXPECT_NEAR(rect.axis().dot(end - start), (end - start).norm(), 1e-12);
    const std::array<Vec2, 4> corners = rect.corners();
    EXPECT_EIGEN_NEAR((0.5 * (corners[0] + corners[3])).eval(), start, 1e-12);
    EXPECT_EIGEN_NEAR((0.5 * (corners[1] + corners[2])).eval(), end, 1e-12);
  }
}

TEST(OrientedRectProperty, DiscIntersectionAgreesWithSampling) {
  Rng rng(0xabcd0004);
  int checked[2] = {0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    const OrientedRect rect = random_rect(rng, 1.0);
    const std::vector<Vec2> samples = sample_rect(rect, 40);
    const double spacing = std::hypot(rect.length(), rect.width()) / 40.0;
    for (int k = 0; k < 20; ++k) {
      const Disc disc{rng.in_box(-3, 3), rng.uniform(0.0, 1.5)};
      double nearest = kInf;
      for (const Vec2& s : samples) {
        nearest = std::min(nearest, (s - disc.center).norm());
      }
      EXPECT_EQ(rect.intersects(disc), rect.distance_to(disc.center) < disc.radius);
      if (nearest < disc.radius - 1e-9) {  // A sample of the rectangle lies in the open disc.
        EXPECT_TRUE(rect.intersects(disc)) << "trial " << trial;
        ++checked[1];
      } else if (nearest > disc.radius + spacing) {  // Every rectangle point is further.
        EXPECT_FALSE(rect.intersects(disc)) << "trial " << trial;
        ++checked[0];
      }
    }
  }
  EXPECT_GT(checked[0], 1000);
  EXPECT_GT(checked[1], 1000);
}

TEST(OrientedRectProperty, SeparatingAxisTestAgreesWithBruteForce) {
  Rng rng(0xabcd0005);
  int checked[2] = {0, 0};
  int corner_hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const OrientedRect a = random_rect(rng, 1.5);
    const OrientedRect b = random_rect(rng, 1.5);
    const bool sat = a.intersects(b);
    EXPECT_EQ(sat, b.intersects(a)) << "trial " << trial;
    // Corner containment: a corner strictly inside the other rectangle.
    bool corner_inside = false;
    for (const Vec2& corner : a.corners()) {
      corner_inside = corner_inside || depth_in(b, corner) > 1e-9;
    }
    for (const Vec2& corner : b.corners()) {
      corner_inside = corner_inside || depth_in(a, corner) > 1e-9;
    }
    if (corner_inside) {
      EXPECT_TRUE(sat) << "trial " << trial;
      ++corner_hits;
    }
    // Sampled points of a: the deepest inside b, and the nearest to b.
    double deepest = -kInf;
    double nearest = kInf;
    for (const Vec2& s : sample_rect(a, 40)) {
      deepest = std::max(deepest, depth_in(b, s));
      nearest = std::min(nearest, b.distance_to(s));
    }
    const double spacing = std::hypot(a.length(), a.width()) / 40.0;
    if (deepest > 1e-9) {
      EXPECT_TRUE(sat) << "trial " << trial;
      ++checked[1];
    } else if (nearest > spacing) {
      EXPECT_FALSE(sat) << "trial " << trial;
      ++checked[0];
    }
  }
  EXPECT_GT(checked[0], 500);
  EXPECT_GT(checked[1], 500);
  EXPECT_GT(corner_hits, 300);
}

}  // namespace
