// rect_outside: a rectangle has left a disc or a convex polygon only when no
// interior point is shared; touching counts as outside.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "terraclean/geometry/separation.hpp"

namespace terraclean::geometry {
namespace {

TEST(GeometrySeparation, RectAgainstADisc) {
  const ConvexRegion disc = ConvexRegion::circle({0.0, 0.0}, 0.5);
  EXPECT_FALSE(rect_outside(disc, OrientedRect({0.0, 0.0}, 0.15, 0.13, 0.3)));
  // Straddling the edge.
  EXPECT_FALSE(rect_outside(disc, OrientedRect({0.55, 0.0}, 0.15, 0.13, 0.0)));
  // Its near side is just beyond the circle: outside.
  EXPECT_TRUE(rect_outside(disc, OrientedRect({0.576, 0.0}, 0.15, 0.13, 0.0)));
  // A corner still pokes in, although the centre is far out.
  const double d = 0.5 + std::hypot(0.075, 0.065) - 0.01;
  EXPECT_FALSE(rect_outside(disc, OrientedRect({d / std::sqrt(2.0), d / std::sqrt(2.0)}, 0.15, 0.13,
                                               std::numbers::pi / 4.0 + std::atan2(0.065, 0.075))));
}

TEST(GeometrySeparation, RectAgainstAPolygon) {
  const ConvexRegion square = ConvexRegion::square({0.0, 0.0}, 1.0);
  EXPECT_FALSE(rect_outside(square, OrientedRect({0.45, 0.45}, 0.2, 0.2, 0.0)));
  EXPECT_TRUE(rect_outside(square, OrientedRect({0.6, 0.0}, 0.2, 0.2, 0.0)));
  // Beyond the corner but within both axis slabs' reach: only the rotated
  // rectangle's own axes separate it.
  EXPECT_TRUE(rect_outside(square, OrientedRect({0.62, 0.62}, 0.2, 0.02, std::numbers::pi / 4.0 + std::numbers::pi / 2.0)));
  EXPECT_FALSE(rect_outside(square, OrientedRect({0.55, 0.55}, 0.3, 0.02, std::numbers::pi / 4.0)));
}

}  // namespace
}  // namespace terraclean::geometry
