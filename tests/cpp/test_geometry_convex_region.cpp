#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "eigen_near.hpp"
#include "random_source.hpp"
#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/polygon.hpp"

namespace {

using terraclean::geometry::Bounds;
using terraclean::geometry::ConvexRegion;
using terraclean::geometry::describe;
using terraclean::geometry::Disc;
using terraclean::geometry::PolygonDefect;
using terraclean::geometry::RayExit;
using terraclean::geometry::signed_area;
using terraclean::geometry::Vec2;

using terraclean::test::kPi;
using terraclean::test::kNaN;
using terraclean::test::kInf;

using Rng = terraclean::test::RandomSource;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A random convex polygon, in either orientation (clockwise input is allowed).
std::vector<Vec2> random_convex_polygon(Rng& rng, std::size_t n) {
  std::vector<Vec2> vertices = rng.convex_polygon(n);
  if (rng.uniform() < 0.5) {
    std::reverse(vertices.begin(), vertices.end());
  }
  return vertices;
}

ConvexRegion random_region(Rng& rng) {
  if (rng.uniform() < 0.3) {
    return ConvexRegion::circle(Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5)), rng.uniform(0.3, 3.0));
  }
  return ConvexRegion::polygon(random_convex_polygon(rng, 3 + rng.index(10)));
}

/// Points along the boundary, no two neighbours further apart than `spacing`.
std::vector<Vec2> sample_boundary(const ConvexRegion& region, double spacing) {
  std::vector<Vec2> samples;
  if (region.is_circle()) {
    const double circumference = 2.0 * kPi * region.radius();
    const auto count = static_cast<std::size_t>(std::ceil(circumference / spacing));
    for (std::size_t k = 0; k < count; ++k) {
      const double angle = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(count);
      samples.push_back(region.center() + region.radius() * Vec2(std::cos(angle), std::sin(angle)));
    }
    return samples;
  }
  const std::vector<Vec2>& v = region.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const auto count = static_cast<std::size_t>(std::ceil((b - a).norm() / spacing));
    for (std::size_t k = 0; k < count; ++k) {
      samples.push_back(a + (static_cast<double>(k) / static_cast<double>(count)) * (b - a));
    }
  }
  return samples;
}

double distance_to_samples(const std::vector<Vec2>& samples, const Vec2& p) {
  double best = kInf;
  for (const Vec2& s : samples) {
    best = std::min(best, (s - p).norm());
  }
  return best;
}

/// Inside test independent of the library's: for a polygon, the triangles
/// from `p` to the edges add up to the area only if `p` is inside.
bool inside_brute(const ConvexRegion& region, const Vec2& p) {
  if (region.is_circle()) {
    return (p - region.center()).squaredNorm() <= region.radius() * region.radius();
  }
  const std::vector<Vec2>& v = region.vertices();
  double fan = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    fan += 0.5 * std::abs(cross2(v[i] - p, v[(i + 1) % v.size()] - p));
  }
  return fan <= region.area() * (1.0 + 1e-9);
}

const std::vector<Vec2> kUnitSquare{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
const std::vector<Vec2> kTriangle{Vec2(0, 0), Vec2(4, 0), Vec2(0, 3)};

// --- construction ------------------------------------------------------------

TEST(ConvexRegionBuild, UnitSquare) {
  const ConvexRegion square = ConvexRegion::polygon(kUnitSquare);
  EXPECT_FALSE(square.is_circle());
  EXPECT_EQ(square.radius(), 0.0);
  EXPECT_EQ(square.vertices(), kUnitSquare);
  EXPECT_EIGEN_NEAR(square.center(), Vec2(0.5, 0.5), 1e-15);
  EXPECT_DOUBLE_EQ(square.area(), 1.0);
  const Bounds box = square.bounds();
  EXPECT_EIGEN_NEAR(box.min, Vec2(0, 0), 0.0);
  EXPECT_EIGEN_NEAR(box.max, Vec2(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(square.extent(), 1.0);
}

TEST(ConvexRegionBuild, ClockwiseInputIsStoredCounterClockwise) {
  const std::vector<Vec2> clockwise{Vec2(0, 0), Vec2(0, 3), Vec2(4, 0)};
  const ConvexRegion triangle = ConvexRegion::polygon(clockwise);
  EXPECT_GT(signed_area(triangle.vertices()), 0.0);
  EXPECT_DOUBLE_EQ(triangle.area(), 6.0);
  ASSERT_EQ(triangle.vertices().size(), 3u);
  for (const Vec2& v : clockwise) {
    EXPECT_NE(std::find(triangle.vertices().begin(), triangle.vertices().end(), v), triangle.vertices().end());
  }
  EXPECT_EIGEN_NEAR(triangle.center(), Vec2(4.0 / 3.0, 1.0), 1e-15);
  EXPECT_DOUBLE_EQ(triangle.extent(), 4.0);
}

TEST(ConvexRegionBuild, Circle) {
  const ConvexRegion circle = ConvexRegion::circle(Vec2(1.5, -0.5), 0.5);
  EXPECT_TRUE(circle.is_circle());
  EXPECT_TRUE(circle.vertices().empty());
  EXPECT_EIGEN_NEAR(circle.center(), Vec2(1.5, -0.5), 0.0);
  EXPECT_EQ(circle.radius(), 0.5);
  EXPECT_DOUBLE_EQ(circle.area(), kPi / 4.0);
  const Bounds box = circle.bounds();
  EXPECT_EIGEN_NEAR(box.min, Vec2(1.0, -1.0), 0.0);
  EXPECT_EIGEN_NEAR(box.max, Vec2(2.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(circle.extent(), 1.0);
}

TEST(ConvexRegionBuild, Square) {
  const ConvexRegion square = ConvexRegion::square(Vec2(2, -1), 3.0);
  EXPECT_FALSE(square.is_circle());
  EXPECT_DOUBLE_EQ(square.area(), 9.0);
  EXPECT_EIGEN_NEAR(square.center(), Vec2(2, -1), 1e-15);
  EXPECT_EIGEN_NEAR(square.bounds().min, Vec2(0.5, -2.5), 0.0);
  EXPECT_EIGEN_NEAR(square.bounds().max, Vec2(3.5, 0.5), 0.0);
  EXPECT_GT(signed_area(square.vertices()), 0.0);
  EXPECT_EQ(square.vertices().size(), 4u);
  EXPECT_THROW(ConvexRegion::square(Vec2(0, 0), 0.0), std::invalid_argument);
  EXPECT_THROW(ConvexRegion::square(Vec2(0, 0), -1.0), std::invalid_argument);
  EXPECT_THROW(ConvexRegion::square(Vec2(0, 0), kNaN), std::invalid_argument);
  EXPECT_THROW(ConvexRegion::square(Vec2(kNaN, 0), 1.0), std::invalid_argument);
}

TEST(ConvexRegionBuild, CircleRejectsBadArguments) {
  EXPECT_THROW(ConvexRegion::circle(Vec2(0, 0), 0.0), std::invalid_argument);
  EXPECT_THROW(ConvexRegion::circle(Vec2(0, 0), -1.0), std::invalid_argument);
  EXPECT_THROW(ConvexRegion::circle(Vec2(0, 0), kNaN), std::invalid_argument);
  EXPECT_THROW(ConvexRegion::circle(Vec2(0, 0), kInf), std::invalid_argument);
  EXPECT_THROW(ConvexRegion::circle(Vec2(kNaN, 0), 1.0), std::invalid_argument);
  EXPECT_THROW(ConvexRegion::circle(Vec2(0, -kInf), 1.0), std::invalid_argument);
  EXPECT_NO_THROW(ConvexRegion::circle(Vec2(0, 0), 1e-9));
}

/// The message of the std::invalid_argument that polygon() throws, or "".
std::string polygon_error(const std::vector<Vec2>& vertices) {
  try {
    (void)ConvexRegion::polygon(vertices);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(ConvexRegionBuild, PolygonErrorsNameTheDefect) {
  const struct {
    std::vector<Vec2> vertices;
    PolygonDefect defect;
  } cases[] = {
      {{Vec2(0, 0), Vec2(1, 0)}, PolygonDefect::too_few_vertices},
      {{Vec2(0, 0), Vec2(1, 0), Vec2(kNaN, 1)}, PolygonDefect::non_finite},
      {{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0, 0)}, PolygonDefect::duplicate_vertex},
      {{Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(1, 1)}, PolygonDefect::degenerate},
      {{Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)}, PolygonDefect::self_intersecting},
      {{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)}, PolygonDefect::non_convex},
  };
  for (const auto& c : cases) {
    const std::string message = polygon_error(c.vertices);
    EXPECT_NE(message.find(describe(c.defect)), std::string::npos)
        << "message \"" << message << "\" should contain \"" << describe(c.defect) << "\"";
  }
}

// --- contains / signed_distance -------------------------------------------------

TEST(ConvexRegionDistance, UnitSquare) {
  const ConvexRegion square = ConvexRegion::polygon(kUnitSquare);
  EXPECT_TRUE(square.contains(Vec2(0.5, 0.5)));
  EXPECT_TRUE(square.contains(Vec2(0, 0)));
  EXPECT_TRUE(square.contains(Vec2(1, 0.3)));
  EXPECT_FALSE(square.contains(Vec2(1.0 + 1e-12, 0.3)));
  EXPECT_FALSE(square.contains(Vec2(-0.1, -0.1)));
  EXPECT_FALSE(square.contains(Vec2(kNaN, 0.5)));
  EXPECT_DOUBLE_EQ(square.signed_distance(Vec2(0.5, 0.5)), -0.5);
  EXPECT_DOUBLE_EQ(square.signed_distance(Vec2(0.25, 0.5)), -0.25);
  EXPECT_DOUBLE_EQ(square.signed_distance(Vec2(0.9, 0.8)), -0.1);
  EXPECT_EQ(square.signed_distance(Vec2(1.0, 0.5)), 0.0);
  EXPECT_DOUBLE_EQ(square.signed_distance(Vec2(2.0, 0.5)), 1.0);
  EXPECT_DOUBLE_EQ(square.signed_distance(Vec2(0.5, -3.0)), 3.0);
  EXPECT_DOUBLE_EQ(square.signed_distance(Vec2(2.0, 2.0)), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(square.signed_distance(Vec2(-3.0, 5.0)), 5.0);
}

TEST(ConvexRegionDistance, Triangle) {
  const ConvexRegion triangle = ConvexRegion::polygon(kTriangle);
  // (1, 1) is the incentre; the inradius of the 3-4-5 triangle is 1.
  EXPECT_DOUBLE_EQ(triangle.signed_distance(Vec2(1, 1)), -1.0);
  // Beyond the hypotenuse 3x + 4y = 12, foot (2.56, 1.08) on the edge.
  EXPECT_DOUBLE_EQ(triangle.signed_distance(Vec2(4, 3)), 2.4);
  // Beyond the corner (0, 0).
  EXPECT_DOUBLE_EQ(triangle.signed_distance(Vec2(-1, -1)), std::sqrt(2.0));
  // Beyond the corner (4, 0), outside both adjacent edges' slabs.
  EXPECT_DOUBLE_EQ(triangle.signed_distance(Vec2(5, -1)), std::sqrt(2.0));
  EXPECT_TRUE(triangle.contains(Vec2(2, 1.5)));  // On the hypotenuse.
  EXPECT_FALSE(triangle.contains(Vec2(2, 1.6)));
}

TEST(ConvexRegionDistance, CircleOffTheOrigin) {
  const ConvexRegion circle = ConvexRegion::circle(Vec2(1.5, -0.5), 0.5);
  EXPECT_DOUBLE_EQ(circle.signed_distance(Vec2(1.5, -0.5)), -0.5);
  EXPECT_DOUBLE_EQ(circle.signed_distance(Vec2(1.5, -0.25)), -0.25);
  EXPECT_DOUBLE_EQ(circle.signed_distance(Vec2(3.0, -0.5)), 1.0);
  EXPECT_DOUBLE_EQ(circle.signed_distance(Vec2(1.5 + 3.0, -0.5 + 4.0)), 4.5);
  EXPECT_TRUE(circle.contains(Vec2(2.0, -0.5)));
  EXPECT_TRUE(circle.contains(Vec2(1.5, -0.5)));
  EXPECT_FALSE(circle.contains(Vec2(1.9, -0.1)));  // Distance 0.566 > 0.5.
  EXPECT_FALSE(circle.contains(Vec2(kNaN, 0)));
}

// --- nearest_boundary_point ---------------------------------------------------

TEST(ConvexRegionNearest, UnitSquare) {
  const ConvexRegion square = ConvexRegion::polygon(kUnitSquare);
  EXPECT_EIGEN_NEAR(square.nearest_boundary_point(Vec2(0.2, 0.5)), Vec2(0, 0.5), 1e-15);
  EXPECT_EIGEN_NEAR(square.nearest_boundary_point(Vec2(0.5, 0.9)), Vec2(0.5, 1), 1e-15);
  EXPECT_EIGEN_NEAR(square.nearest_boundary_point(Vec2(2, 2)), Vec2(1, 1), 1e-15);
  EXPECT_EIGEN_NEAR(square.nearest_boundary_point(Vec2(3, 0.25)), Vec2(1, 0.25), 1e-15);
  EXPECT_EIGEN_NEAR(square.nearest_boundary_point(Vec2(1, 0.25)), Vec2(1, 0.25), 1e-15);
  // The centre is equally near all four edges: the first edge wins.
  EXPECT_EIGEN_NEAR(square.nearest_boundary_point(Vec2(0.5, 0.5)), Vec2(0.5, 0), 1e-15);
}

TEST(ConvexRegionNearest, TriangleHypotenuse) {
  const ConvexRegion triangle = ConvexRegion::polygon(kTriangle);
  EXPECT_EIGEN_NEAR(triangle.nearest_boundary_point(Vec2(4, 3)), Vec2(2.56, 1.08), 1e-14);
}

TEST(ConvexRegionNearest, CircleIncludingItsCentre) {
  const ConvexRegion circle = ConvexRegion::circle(Vec2(1.5, -0.5), 0.5);
  EXPECT_EIGEN_NEAR(circle.nearest_boundary_point(Vec2(1.5, 1.0)), Vec2(1.5, 0.0), 1e-15);
  EXPECT_EIGEN_NEAR(circle.nearest_boundary_point(Vec2(1.5, -0.6)), Vec2(1.5, -1.0), 1e-15);
  EXPECT_EIGEN_NEAR(circle.nearest_boundary_point(Vec2(1.5 + 0.3, -0.5 + 0.4)), Vec2(1.8, -0.1), 1e-15);
  const Vec2 at_centre = circle.nearest_boundary_point(Vec2(1.5, -0.5));
  EXPECT_TRUE(at_centre.allFinite());
  EXPECT_EIGEN_NEAR(at_centre, Vec2(2.0, -0.5), 0.0);
}

// --- ray_exit -------------------------------------------------------------------

TEST(ConvexRegionRay, UnitSquareFromInside) {
  const ConvexRegion square = ConvexRegion::polygon(kUnitSquare);
  std::optional<RayExit> exit = square.ray_exit(Vec2(0.5, 0.5), Vec2(1, 0));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(1, 0.5), 1e-15);
  EXPECT_DOUBLE_EQ(exit->distance, 0.5);
  // The direction need not be a unit vector; the distance is in metres.
  exit = square.ray_exit(Vec2(0.5, 0.5), Vec2(2, 2));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(1, 1), 1e-15);
  EXPECT_NEAR(exit->distance, std::sqrt(0.5), 1e-15);
  exit = square.ray_exit(Vec2(0.25, 0.5), Vec2(0, -1e-3));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(0.25, 0), 1e-15);
  EXPECT_DOUBLE_EQ(exit->distance, 0.5);
}

TEST(ConvexRegionRay, UnitSquareFromOutsideAndMisses) {
  const ConvexRegion square = ConvexRegion::polygon(kUnitSquare);
  // From outside: the far crossing.
  std::optional<RayExit> exit = square.ray_exit(Vec2(-1, 0.5), Vec2(3, 0));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(1, 0.5), 1e-15);
  EXPECT_DOUBLE_EQ(exit->distance, 2.0);
  // Grazing along the bottom edge still meets the closed square.
  exit = square.ray_exit(Vec2(-1, 0), Vec2(1, 0));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(1, 0), 1e-15);
  EXPECT_DOUBLE_EQ(exit->distance, 2.0);
  // On the boundary, heading out: exits at once.
  exit = square.ray_exit(Vec2(1, 0.5), Vec2(1, 0));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(1, 0.5), 0.0);
  EXPECT_EQ(exit->distance, 0.0);
  // Misses: passing above, pointing away, parallel outside.
  EXPECT_FALSE(square.ray_exit(Vec2(-1, 2), Vec2(1, 0)).has_value());
  EXPECT_FALSE(square.ray_exit(Vec2(2, 0.5), Vec2(1, 0)).has_value());
  EXPECT_FALSE(square.ray_exit(Vec2(-1, 0.5), Vec2(-1, 0.1)).has_value());
  EXPECT_FALSE(square.ray_exit(Vec2(-1, 1.5), Vec2(1, -0.2)).has_value());  // Above the square: y = 1.3 to 1.1.
  // A degenerate direction gives no ray.
  EXPECT_FALSE(square.ray_exit(Vec2(0.5, 0.5), Vec2(0, 0)).has_value());
  EXPECT_FALSE(square.ray_exit(Vec2(0.5, 0.5), Vec2(kNaN, 1)).has_value());
}

TEST(ConvexRegionRay, Triangle) {
  const ConvexRegion triangle = ConvexRegion::polygon(kTriangle);
  const std::optional<RayExit> exit = triangle.ray_exit(Vec2(1, 1), Vec2(1, 1));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(12.0 / 7.0, 12.0 / 7.0), 1e-15);
  EXPECT_NEAR(exit->distance, 5.0 / 7.0 * std::sqrt(2.0), 1e-15);
}

TEST(ConvexRegionRay, CircleOffTheOrigin) {
  const ConvexRegion circle = ConvexRegion::circle(Vec2(1.5, -0.5), 0.5);
  std::optional<RayExit> exit = circle.ray_exit(Vec2(1.5, -0.5), Vec2(0, 3));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(1.5, 0.0), 1e-15);
  EXPECT_DOUBLE_EQ(exit->distance, 0.5);
  // From inside, off-centre, backwards relative to the offset.
  exit = circle.ray_exit(Vec2(1.8, -0.5), Vec2(-1, 0));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(1.0, -0.5), 1e-15);
  EXPECT_DOUBLE_EQ(exit->distance, 0.8);
  // From outside: the far crossing.
  exit = circle.ray_exit(Vec2(0, -0.5), Vec2(0.1, 0));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(2.0, -0.5), 1e-15);
  EXPECT_DOUBLE_EQ(exit->distance, 2.0);
  // Tangent at (1.5, 0).
  exit = circle.ray_exit(Vec2(0, 0), Vec2(1, 0));
  ASSERT_TRUE(exit.has_value());
  EXPECT_EIGEN_NEAR(exit->point, Vec2(1.5, 0.0), 1e-15);
  // Misses.
  EXPECT_FALSE(circle.ray_exit(Vec2(0, 0.5), Vec2(1, 0)).has_value());
  EXPECT_FALSE(circle.ray_exit(Vec2(3, -0.5), Vec2(1, 0)).has_value());
  EXPECT_FALSE(circle.ray_exit(Vec2(1.5, -0.5), Vec2(0, 0)).has_value());
}

// --- discs -----------------------------------------------------------------------

TEST(ConvexRegionDisc, UnitSquare) {
  const ConvexRegion square = ConvexRegion::polygon(kUnitSquare);
  EXPECT_TRUE(square.contains_disc({Vec2(0.5, 0.5), 0.5}));  // Touching all four sides.
  EXPECT_FALSE(square.contains_disc({Vec2(0.5, 0.5), 0.51}));
  EXPECT_TRUE(square.contains_disc({Vec2(0.2, 0.7), 0.0}));
  EXPECT_FALSE(square.contains_disc({Vec2(2, 2), 0.1}));
  EXPECT_TRUE(square.disc_outside({Vec2(1.5, 0.5), 0.5}));  // Touching.
  EXPECT_FALSE(square.disc_outside({Vec2(1.5, 0.5), 0.6}));
  // Beyond the corner: the disc overlaps both edges' lines but not the square.
  EXPECT_TRUE(square.disc_outside({Vec2(1.3, 1.3), 0.4}));
  EXPECT_FALSE(square.disc_outside({Vec2(1.3, 1.3), 0.43}));
  // A disc that swallows the square is not outside it.
  EXPECT_FALSE(square.disc_outside({Vec2(0.5, 0.5), 10.0}));
  EXPECT_FALSE(square.contains_disc({Vec2(0.5, 0.5), 10.0}));
}

TEST(ConvexRegionDisc, CircleOffTheOrigin) {
  const ConvexRegion circle = ConvexRegion::circle(Vec2(1.5, -0.5), 0.5);
  EXPECT_TRUE(circle.contains_disc({Vec2(1.7, -0.5), 0.3}));  // Touching inside.
  EXPECT_FALSE(circle.contains_disc({Vec2(1.7, -0.5), 0.31}));
  EXPECT_TRUE(circle.disc_outside({Vec2(1.5, 0.5), 0.5}));  // Touching outside.
  EXPECT_FALSE(circle.disc_outside({Vec2(1.5, 0.5), 0.51}));
}

// --- properties --------------------------------------------------------------------

TEST(ConvexRegionProperty, PolygonIsStoredCounterClockwiseWithTheSameVertices) {
  Rng rng(0xc0ffee01);
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<Vec2> input = random_convex_polygon(rng, 3 + rng.index(10));
    const ConvexRegion region = ConvexRegion::polygon(input);
    EXPECT_GT(signed_area(region.vertices()), 0.0);
    EXPECT_NEAR(region.area(), std::abs(signed_area(input)), 1e-12 * region.area());
    ASSERT_EQ(region.vertices().size(), input.size());
    Vec2 centroid(0, 0);
    for (const Vec2& v : input) {
      EXPECT_NE(std::find(region.vertices().begin(), region.vertices().end(), v), region.vertices().end());
      centroid += v;
    }
    EXPECT_EIGEN_NEAR(region.center(), centroid / static_cast<double>(input.size()), 1e-12);
    EXPECT_TRUE(region.contains(region.center()));
  }
}

TEST(ConvexRegionProperty, BoundsAreTightAroundTheBoundary) {
  Rng rng(0xc0ffee02);
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexRegion region = random_region(rng);
    const Bounds box = region.bounds();
    const double spacing = 1e-3;
    Vec2 lo(kInf, kInf);
    Vec2 hi(-kInf, -kInf);
    for (const Vec2& s : sample_boundary(region, spacing)) {
      lo = lo.cwiseMin(s);
      hi = hi.cwiseMax(s);
    }
    EXPECT_TRUE((lo.array() >= box.min.array() - 1e-12).all());
    EXPECT_TRUE((hi.array() <= box.max.array() + 1e-12).all());
    EXPECT_EIGEN_NEAR(lo, box.min, spacing);
    EXPECT_EIGEN_NEAR(hi, box.max, spacing);
    EXPECT_DOUBLE_EQ(region.extent(), std::max(box.max.x() - box.min.x(), box.max.y() - box.min.y()));
  }
}

TEST(ConvexRegionProperty, SignedDistanceMatchesDenseBoundarySampling) {
  Rng rng(0xc0ffee03);
  int inside = 0;
  int outside = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const ConvexRegion region = random_region(rng);
    const double spacing = 1e-3 * region.extent();
    const std::vector<Vec2> samples = sample_boundary(region, spacing);
    const Bounds box = region.bounds();
    const Vec2 pad(region.extent(), region.extent());
    for (int k = 0; k < 40; ++k) {
      // Half near the region, half in its bounding box.
      const Vec2 p = k < 20 ? rng.in_box(box.min - pad, box.max + pad) : rng.in_box(box.min, box.max);
      const double sd = region.signed_distance(p);
      const double brute = distance_to_samples(samples, p);
      // Samples lie on the boundary, at most spacing / 2 from any boundary point.
      EXPECT_LE(std::abs(sd), brute + 1e-12) << "p = " << p.transpose();
      EXPECT_GE(std::abs(sd), brute - spacing) << "p = " << p.transpose();
      if (brute > spacing) {
        const bool in = inside_brute(region, p);
        EXPECT_EQ(sd < 0.0, in) << "p = " << p.transpose();
        EXPECT_EQ(region.contains(p), in) << "p = " << p.transpose();
        (in ? inside : outside) += 1;
      }
    }
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(outside, 2000);
}

TEST(ConvexRegionProperty, NearestBoundaryPointIsOnTheBoundaryAtTheSignedDistance) {
  Rng rng(0xc0ffee04);
  for (int trial = 0; trial < 300; ++trial) {
    const ConvexRegion region = random_region(rng);
    const Bounds box = region.bounds();
    const Vec2 pad(region.extent(), region.extent());
    for (int k = 0; k < 30; ++k) {
      const Vec2 p = rng.in_box(box.min - pad, box.max + pad);
      const Vec2 q = region.nearest_boundary_point(p);
      ASSERT_TRUE(q.allFinite());
      EXPECT_LT(std::abs(region.signed_distance(q)), 1e-12) << "p = " << p.transpose() << ", q = " << q.transpose();
      EXPECT_NEAR((p - q).norm(), std::abs(region.signed_distance(p)), 1e-12) << "p = " << p.transpose();
    }
  }
}

TEST(ConvexRegionProperty, RayFromInsideExitsOnTheBoundaryGoingOut) {
  Rng rng(0xc0ffee05);
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexRegion region = random_region(rng);
    const Bounds box = region.bounds();
    const double scale = region.extent();
    for (int k = 0; k < 20; ++k) {
      Vec2 origin = rng.in_box(box.min, box.max);
      if (!region.contains(origin)) {
        origin = region.center() + 0.5 * (origin - region.center());
      }
      if (!region.contains(origin)) {
        continue;
      }
      const Vec2 unit = rng.direction();
      const Vec2 direction = std::pow(10.0, rng.uniform(-3, 3)) * unit;
      const std::optional<RayExit> exit = region.ray_exit(origin, direction);
      ASSERT_TRUE(exit.has_value()) << "origin " << origin.transpose() << ", direction " << direction.transpose();
      EXPECT_LT(std::abs(region.signed_distance(exit->point)), 1e-12 * (1.0 + scale));
      EXPECT_GE(exit->distance, 0.0);
      EXPECT_EIGEN_NEAR(exit->point, (origin + exit->distance * unit).eval(), 1e-12 * (1.0 + scale));
      EXPECT_NEAR((exit->point - origin).norm(), exit->distance, 1e-12 * (1.0 + scale));
      // Inside just before the exit, outside just after.
      const double step = 1e-6 * scale;
      EXPECT_GT(region.signed_distance(exit->point + step * unit), 0.0);
      if (exit->distance > step) {
        EXPECT_LT(region.signed_distance(exit->point - step * unit), 0.0);
      }
      // Brute force: march along the ray.
      const double march = 1e-3 * scale;
      double last_inside = 0.0;
      for (double t = 0.0; t < 3.0 * scale; t += march) {
        if (inside_brute(region, origin + t * unit)) {
          last_inside = t;
        }
      }
      EXPECT_GE(exit->distance, last_inside - 1e-9);
      EXPECT_LE(exit->distance, last_inside + march + 1e-9);
    }
  }
}

TEST(ConvexRegionProperty, RayFromOutsideTowardsTheRegionExitsAtTheFarCrossing) {
  Rng rng(0xc0ffee06);
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexRegion region = random_region(rng);
    const Bounds box = region.bounds();
    const double scale = region.extent();
    const Vec2 pad(2.0 * scale, 2.0 * scale);
    for (int k = 0; k < 20; ++k) {
      const Vec2 origin = rng.in_box(box.min - pad, box.max + pad);
      if (region.signed_distance(origin) < 0.01 * scale) {
        continue;
      }
      const Vec2 target = region.center() + rng.uniform(0.0, 0.9) * (region.nearest_boundary_point(origin) - region.center());
      ASSERT_TRUE(region.contains(target));
      const Vec2 unit = (target - origin).normalized();
      const std::optional<RayExit> exit = region.ray_exit(origin, target - origin);
      ASSERT_TRUE(exit.has_value());
      EXPECT_LT(std::abs(region.signed_distance(exit->point)), 1e-12 * (1.0 + scale));
      EXPECT_GT(exit->distance, (target - origin).norm());
      EXPECT_EIGEN_NEAR(exit->point, (origin + exit->distance * unit).eval(), 1e-12 * (1.0 + scale));
      const double step = 1e-6 * scale;
      EXPECT_GT(region.signed_distance(exit->point + step * unit), 0.0);
      EXPECT_LT(region.signed_distance(exit->point - step * unit), 0.0);
    }
  }
}

TEST(ConvexRegionProperty, RayPointingAwayFromASupportingLineMisses) {
  // The region lies in n . x <= h; a ray starting beyond that line and not
  // heading back towards it never meets the region.
  Rng rng(0xc0ffee07);
  for (int trial = 0; trial < 2000; ++trial) {
    const ConvexRegion region = random_region(rng);
    const Vec2 n = rng.direction();
    double support = -kInf;
    if (region.is_circle()) {
      support = n.dot(region.center()) + region.radius();
    } else {
      for (const Vec2& v : region.vertices()) {
        support = std::max(support, n.dot(v));
      }
    }
    const Vec2 tangent(-n.y(), n.x());
    const Vec2 origin = (support + rng.uniform(1e-6, 2.0)) * n + rng.uniform(-10, 10) * tangent;
    Vec2 direction = rng.direction();
    if (direction.dot(n) < 0.0) {
      direction -= 2.0 * direction.dot(n) * n;  // Mirror it away from the region.
    }
    EXPECT_FALSE(region.ray_exit(origin, rng.uniform(0.01, 10.0) * direction).has_value())
        << "origin " << origin.transpose() << ", direction " << direction.transpose();
  }
}

TEST(ConvexRegionProperty, DiscTestsAgreeWithSampling) {
  Rng rng(0xc0ffee08);
  int checked_contains[2] = {0, 0};
  int checked_outside[2] = {0, 0};
  for (int trial = 0; trial < 150; ++trial) {
    const ConvexRegion region = random_region(rng);
    const double scale = region.extent();
    const double spacing = 1e-3 * scale;
    const double margin = 2e-3 * scale;
    const std::vector<Vec2> boundary = sample_boundary(region, spacing);
    const Bounds box = region.bounds();
    const Vec2 pad(0.5 * scale, 0.5 * scale);
    for (int k = 0; k < 30; ++k) {
      const Disc disc{rng.in_box(box.min - pad, box.max + pad), rng.uniform(0.0, 0.5 * scale)};
      // Sufficient conditions, each checked by sampling without the library.
      auto ring_inside = [&](double radius) {
        for (int j = 0; j < 256; ++j) {
          const double angle = 2.0 * kPi * j / 256.0;
          if (!inside_brute(region, disc.center + radius * Vec2(std::cos(angle), std::sin(angle)))) {
            return false;
          }
        }
        return true;
      };
      auto area_meets = [&](double radius) {
        for (int ring = 0; ring <= 16; ++ring) {
          for (int j = 0; j < 64; ++j) {
            const double angle = 2.0 * kPi * j / 64.0;
            const Vec2 p = disc.center + (radius * ring / 16.0) * Vec2(std::cos(angle), std::sin(angle));
            if (inside_brute(region, p)) {
              return true;
            }
          }
        }
        return false;
      };
      if (ring_inside(disc.radius + margin)) {
        EXPECT_TRUE(region.contains_disc(disc));
        ++checked_contains[1];
      } else if (!inside_brute(region, disc.center) ||
                 (disc.radius > margin && !ring_inside(disc.radius - margin))) {
        EXPECT_FALSE(region.contains_disc(disc));
        ++checked_contains[0];
      }
      if (!inside_brute(region, disc.center) && distance_to_samples(boundary, disc.center) > disc.radius + margin) {
        EXPECT_TRUE(region.disc_outside(disc));
        ++checked_outside[1];
      } else if (disc.radius > margin && area_meets(disc.radius - margin)) {
        EXPECT_FALSE(region.disc_outside(disc));
        ++checked_outside[0];
      }
      // The definitions in terms of the signed distance.
      EXPECT_EQ(region.contains_disc(disc), region.signed_distance(disc.center) <= -disc.radius);
      EXPECT_EQ(region.disc_outside(disc), region.signed_distance(disc.center) >= disc.radius);
    }
  }
  EXPECT_GT(checked_contains[0], 500);
  EXPECT_GT(checked_contains[1], 100);
  EXPECT_GT(checked_outside[0], 500);
  EXPECT_GT(checked_outside[1], 500);
}

}  // namespace
