#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "eigen_near.hpp"
#include "random_source.hpp"
#include "terraclean/geometry/polygon.hpp"

namespace {

using terraclean::geometry::check_convex_polygon;
using terraclean::geometry::describe;
using terraclean::geometry::PolygonDefect;
using terraclean::geometry::signed_area;
using terraclean::geometry::to_counter_clockwise;
using terraclean::geometry::Vec2;

using terraclean::test::kPi;
using terraclean::test::kNaN;
using terraclean::test::kInf;

using Rng = terraclean::test::RandomSource;

std::vector<Vec2> regular_polygon(std::size_t n, double radius, const Vec2& center) {
  std::vector<Vec2> vertices;
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n);
    vertices.push_back(center + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
  return vertices;
}

std::vector<Vec2> reversed(std::vector<Vec2> vertices) {
  std::reverse(vertices.begin(), vertices.end());
  return vertices;
}

const std::vector<Vec2> kUnitSquare{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
const std::vector<Vec2> kTriangle{Vec2(0, 0), Vec2(4, 0), Vec2(0, 3)};

// --- describe --------------------------------------------------------------

TEST(PolygonDescribe, NamesEachRule) {
  EXPECT_EQ(describe(PolygonDefect::too_few_vertices), "must have at least 3 vertices");
  EXPECT_EQ(describe(PolygonDefect::non_finite), "must have finite coordinates");
  EXPECT_EQ(describe(PolygonDefect::duplicate_vertex), "must not repeat a vertex");
  EXPECT_EQ(describe(PolygonDefect::degenerate), "must not be degenerate (zero area or collinear vertices)");
  EXPECT_EQ(describe(PolygonDefect::self_intersecting), "must not intersect itself");
  EXPECT_EQ(describe(PolygonDefect::non_convex), "must be convex");
  EXPECT_FALSE(describe(PolygonDefect::none).empty());
}

// --- signed_area -----------------------------------------------------------

TEST(PolygonSignedArea, UnitSquareIsPositiveCounterClockwiseNegativeClockwise) {
  EXPECT_DOUBLE_EQ(signed_area(kUnitSquare), 1.0);
  EXPECT_DOUBLE_EQ(signed_area(reversed(kUnitSquare)), -1.0);
}

TEST(PolygonSignedArea, RightTriangle) {
  EXPECT_DOUBLE_EQ(signed_area(kTriangle), 6.0);
  EXPECT_DOUBLE_EQ(signed_area(reversed(kTriangle)), -6.0);
}

TEST(PolygonSignedArea, FewerThanThreeVerticesHaveZeroArea) {
  EXPECT_EQ(signed_area({}), 0.0);
  EXPECT_EQ(signed_area({Vec2(1, 2)}), 0.0);
  EXPECT_EQ(signed_area({Vec2(1, 2), Vec2(3, 4)}), 0.0);
}

TEST(PolygonSignedArea, FarFromTheOriginStaysAccurate) {
  std::vector<Vec2> square = kUnitSquare;
  for (Vec2& v : square) {
    v += Vec2(1e7, -3e7);
  }
  EXPECT_NEAR(signed_area(square), 1.0, 1e-8);
}

TEST(PolygonSignedArea, RegularPolygonsMatchTheClosedForm) {
  for (std::size_t n = 3; n <= 64; ++n) {
    const double radius = 0.5 + 0.1 * static_cast<double>(n);
    const double expected = 0.5 * static_cast<double>(n) * radius * radius * std::sin(2.0 * kPi / static_cast<double>(n));
    EXPECT_NEAR(signed_area(regular_polygon(n, radius, Vec2(1.5, -0.5))), expected, 1e-12 * expected) << "n = " << n;
  }
}

TEST(PolygonSignedArea, PropertyInvariantUnderRotationOfTheStartAndTranslation) {
  Rng rng(0x5eed0001);
  for (int trial = 0; trial < 500; ++trial) {
    const std::vector<Vec2> polygon = rng.convex_polygon(3 + rng.index(10));
    const double area = signed_area(polygon);
    ASSERT_GT(area, 0.0);
    std::vector<Vec2> rotated = polygon;
    std::rotate(rotated.begin(), rotated.begin() + static_cast<std::ptrdiff_t>(rng.index(polygon.size())), rotated.end());
    EXPECT_NEAR(signed_area(rotated), area, 1e-12 * (1.0 + area));
    const Vec2 shift(rng.uniform(-100, 100), rng.uniform(-100, 100));
    std::vector<Vec2> shifted = polygon;
    for (Vec2& p : shifted) {
      p += shift;
    }
    EXPECT_NEAR(signed_area(shifted), area, 1e-10 * (1.0 + area));
    EXPECT_NEAR(signed_area(reversed(polygon)), -area, 1e-12 * (1.0 + area));
  }
}

TEST(PolygonSignedArea, PropertyEqualsTheSumOfFanTrianglesFromAnInteriorPoint) {
  Rng rng(0x5eed0002);
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<Vec2> polygon = rng.convex_polygon(3 + rng.index(10));
    Vec2 centroid(0, 0);
    for (const Vec2& p : polygon) {
      centroid += p;
    }
    centroid /= static_cast<double>(polygon.size());
    double fan = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec2 a = polygon[i] - centroid;
      const Vec2 b = polygon[(i + 1) % polygon.size()] - centroid;
      fan += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
    }
    EXPECT_NEAR(signed_area(polygon), fan, 1e-12 * fan);
  }
}

// --- check_convex_polygon: valid polygons ------------------------------------

TEST(PolygonCheck, ValidConvexPolygonsInBothOrientations) {
  EXPECT_EQ(check_convex_polygon(kUnitSquare), PolygonDefect::none);
  EXPECT_EQ(check_convex_polygon(reversed(kUnitSquare)), PolygonDefect::none);
  EXPECT_EQ(check_convex_polygon(kTriangle), PolygonDefect::none);
  EXPECT_EQ(check_convex_polygon(reversed(kTriangle)), PolygonDefect::none);
  EXPECT_EQ(check_convex_polygon(regular_polygon(100, 2.0, Vec2(3, 4))), PolygonDefect::none);
}

TEST(PolygonCheck, ScaleDoesNotMatter) {
  for (const double scale : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
    std::vector<Vec2> triangle = kTriangle;
    for (Vec2& v : triangle) {
      v *= scale;
    }
    EXPECT_EQ(check_convex_polygon(triangle), PolygonDefect::none) << "scale " << scale;
  }
}

// --- check_convex_polygon: each defect ---------------------------------------

TEST(PolygonCheck, TooFewVertices) {
  EXPECT_EQ(check_convex_polygon({}), PolygonDefect::too_few_vertices);
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0)}), PolygonDefect::too_few_vertices);
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1, 0)}), PolygonDefect::too_few_vertices);
  // The vertex count is checked first.
  EXPECT_EQ(check_convex_polygon({Vec2(kNaN, 0), Vec2(kNaN, 0)}), PolygonDefect::too_few_vertices);
}

TEST(PolygonCheck, NonFiniteCoordinates) {
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1, 0), Vec2(kNaN, 1)}), PolygonDefect::non_finite);
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, kInf)}), PolygonDefect::non_finite);
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(-kInf, 0), Vec2(1, 1)}), PolygonDefect::non_finite);
  // Checked before duplicates.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(0, 0), Vec2(kNaN, 1)}), PolygonDefect::non_finite);
}

TEST(PolygonCheck, DuplicateConsecutiveVertices) {
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(0, 1)}), PolygonDefect::duplicate_vertex);
  // The closing vertex repeated, as in a closed polyline.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)}),
            PolygonDefect::duplicate_vertex);
  // Checked before degeneracy: all three vertices equal.
  EXPECT_EQ(check_convex_polygon({Vec2(2, 2), Vec2(2, 2), Vec2(2, 2)}), PolygonDefect::duplicate_vertex);
}

TEST(PolygonCheck, DegenerateZeroAreaOrCollinear) {
  // All on a line.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1, 1), Vec2(3, 3)}), PolygonDefect::degenerate);
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(2, 0), Vec2(1, 0)}), PolygonDefect::degenerate);
  // A vertex in the middle of an edge.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(0.5, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}),
            PolygonDefect::degenerate);
  // A spike: the boundary goes out and straight back.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(1, 2), Vec2(1, 1.5), Vec2(0, 1)}),
            PolygonDefect::degenerate);
  // A sliver whose area is negligible against its size.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1e6, 0), Vec2(2e6, 1e-9)}), PolygonDefect::degenerate);
}

TEST(PolygonCheck, SelfIntersecting) {
  // Bow ties, symmetric (zero signed area) and not.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)}), PolygonDefect::self_intersecting);
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(3, 2), Vec2(3, 0), Vec2(0, 1)}), PolygonDefect::self_intersecting);
  // Pentagram: turns the same way at every vertex, but winds twice.
  std::vector<Vec2> star;
  for (int i = 0; i < 5; ++i) {
    const double angle = kPi / 2 + 4.0 * kPi * i / 5.0;
    star.emplace_back(std::cos(angle), std::sin(angle));
  }
  EXPECT_EQ(check_convex_polygon(star), PolygonDefect::self_intersecting);
  EXPECT_EQ(check_convex_polygon(reversed(star)), PolygonDefect::self_intersecting);
  // A vertex touching a non-adjacent edge.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(2, 0), Vec2(0, 4)}),
            PolygonDefect::self_intersecting);
  // A convex square traversed twice.
  std::vector<Vec2> twice = kUnitSquare;
  for (const Vec2& v : kUnitSquare) {
    twice.push_back(v + Vec2(1e-3, 2e-3));
  }
  EXPECT_EQ(check_convex_polygon(twice), PolygonDefect::self_intersecting);
}

TEST(PolygonCheck, NonConvex) {
  // Arrow (a dart): one reflex vertex.
  EXPECT_EQ(check_convex_polygon({Vec2(0, 0), Vec2(2, 1), Vec2(0, 2), Vec2(0.5, 1)}), PolygonDefect::non_convex);
  // L shape.
  const std::vector<Vec2> l_shape{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)};
  EXPECT_EQ(check_convex_polygon(l_shape), PolygonDefect::non_convex);
  EXPECT_EQ(check_convex_polygon(reversed(l_shape)), PolygonDefect::non_convex);
}

// --- to_counter_clockwise -------------------------------------------------------

TEST(PolygonToCounterClockwise, ReversesClockwiseKeepingTheFirstVertex) {
  const std::vector<Vec2> clockwise{Vec2(0, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, 0)};
  const std::vector<Vec2> result = to_counter_clockwise(clockwise);
  ASSERT_EQ(result.size(), 4u);
  EXPECT_EIGEN_NEAR(result[0], Vec2(0, 0), 0.0);
  EXPECT_EIGEN_NEAR(result[1], Vec2(1, 0), 0.0);
  EXPECT_EIGEN_NEAR(result[2], Vec2(1, 1), 0.0);
  EXPECT_EIGEN_NEAR(result[3], Vec2(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(signed_area(result), 1.0);
}

TEST(PolygonToCounterClockwise, LeavesCounterClockwiseUnchanged) {
  EXPECT_EQ(to_counter_clockwise(kTriangle), kTriangle);
  EXPECT_TRUE(to_counter_clockwise({}).empty());
}

// --- properties ----------------------------------------------------------------

TEST(PolygonCheck, PropertyRandomConvexPolygonsAreValidInBothOrientations) {
  Rng rng(0x5eed0003);
  for (int trial = 0; trial < 1000; ++trial) {
    const std::vector<Vec2> polygon = rng.convex_polygon(3 + rng.index(14));
    ASSERT_EQ(check_convex_polygon(polygon), PolygonDefect::none) << "trial " << trial;
    const std::vector<Vec2> clockwise = reversed(polygon);
    ASSERT_EQ(check_convex_polygon(clockwise), PolygonDefect::none) << "trial " << trial;
    const std::vector<Vec2> fixed = to_counter_clockwise(clockwise);
    EXPECT_GT(signed_area(fixed), 0.0);
    EXPECT_NEAR(signed_area(fixed), signed_area(polygon), 1e-12 * signed_area(polygon));
    ASSERT_EQ(fixed.size(), polygon.size());
    EXPECT_EQ(fixed.front(), clockwise.front());
  }
}

TEST(PolygonCheck, PropertyScrambledConvexPolygonsAreSelfIntersecting) {
  // Points in convex position form a simple polygon only in their cyclic
  // order (or its reverse); any other order crosses itself.
  Rng rng(0x5eed0004);
  int scrambled = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const std::size_t n = 4 + rng.index(9);
    const std::vector<Vec2> polygon = rng.convex_polygon(n);
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) {
      order[i] = i;
    }
    for (std::size_t i = n - 1; i > 0; --i) {  // Fisher-Yates.
      std::swap(order[i], order[rng.index(i + 1)]);
    }
    // Skip cyclic shifts of the original order or of its reverse.
    const std::size_t step = (order[1] + n - order[0]) % n;
    bool cyclic = step == 1 || step == n - 1;
    for (std::size_t i = 1; cyclic && i < n; ++i) {
      cyclic = (order[(i + 1) % n] + n - order[i]) % n == step;
    }
    if (cyclic) {
      continue;
    }
    std::vector<Vec2> shuffled;
    for (const std::size_t i : order) {
      shuffled.push_back(polygon[i]);
    }
    const PolygonDefect defect = check_convex_polygon(shuffled);
    // A scrambled order may also line three vertices up by chance; that
    // cannot happen for points on an ellipse, so expect a crossing.
    EXPECT_EQ(defect, PolygonDefect::self_intersecting) << "trial " << trial;
    ++scrambled;
  }
  EXPECT_GT(scrambled, 900);
}

TEST(PolygonCheck, PropertyAnEdgeMidpointMakesThePolygonDegenerate) {
  Rng rng(0x5eed0005);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Vec2> polygon = rng.convex_polygon(3 + rng.index(10));
    const std::size_t i = rng.index(polygon.size());
    const Vec2 midpoint = 0.5 * (polygon[i] + polygon[(i + 1) % polygon.size()]);
    polygon.insert(polygon.begin() + static_cast<std::ptrdiff_t>(i + 1), midpoint);
    EXPECT_EQ(check_convex_polygon(polygon), PolygonDefect::degenerate) << "trial " << trial;
  }
}

TEST(PolygonCheck, PropertyAVertexPushedInsideItsNeighboursChordIsNonConvex) {
  // The new vertex lies in the triangle (centroid, previous, next), so the
  // polygon stays star-shaped about its centroid (simple) but turns back.
  Rng rng(0x5eed0006);
  int pushed = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Vec2> polygon = rng.convex_polygon(4 + rng.index(10));
    const std::size_t n = polygon.size();
    Vec2 centroid(0, 0);
    for (const Vec2& p : polygon) {
      centroid += p;
    }
    centroid /= static_cast<double>(n);
    const std::size_t i = rng.index(n);
    const Vec2 previous = polygon[(i + n - 1) % n];
    const Vec2 next = polygon[(i + 1) % n];
    const Vec2 chord = next - previous;
    const Vec2 to_centroid = centroid - previous;
    if (!(chord.x() * to_centroid.y() - chord.y() * to_centroid.x() > 0.01 * chord.squaredNorm())) {
      continue;  // The centroid must lie clearly on the inner side of the chord.
    }
    ++pushed;
    const Vec2 chord_midpoint = 0.5 * (previous + next);
    polygon[i] = centroid + rng.uniform(0.3, 0.9) * (chord_midpoint - centroid);
    EXPECT_EQ(check_convex_polygon(polygon), PolygonDefect::non_convex) << "trial " << trial;
    EXPECT_EQ(check_convex_polygon(reversed(polygon)), PolygonDefect::non_convex) << "trial " << trial;
  }
  EXPECT_GT(pushed, 300);
}

TEST(PolygonCheck, PropertyRepeatingAVertexIsADuplicate) {
  Rng rng(0x5eed0007);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec2> polygon = rng.convex_polygon(3 + rng.index(10));
    const std::size_t i = rng.index(polygon.size());
    polygon.insert(polygon.begin() + static_cast<std::ptrdiff_t>(i), polygon[i]);
    EXPECT_EQ(check_convex_polygon(polygon), PolygonDefect::duplicate_vertex) << "trial " << trial;
  }
}

}  // namespace
