// Corridors and start places (docs/model.md, Definitions 3, 4, 6).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "terraclean/planning/corridor.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;
constexpr double kPi = std::numbers::pi;

TEST(Corridor, RunsFromTheCentreToTheBoundary) {
  const auto territory = ConvexRegion::circle({0, 0}, 0.5);
  const auto corridor = corridor_along(territory, {{0.1, 0.0}, 0.035}, kPi / 2, 0.11);
  ASSERT_TRUE(corridor);
  EXPECT_NEAR(corridor->length, std::sqrt(0.25 - 0.01), 1e-12);
  EXPECT_NEAR(corridor->end().norm(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(corridor->width, 0.22);
  const auto rectangle = corridor->rectangle();
  EXPECT_TRUE(rectangle.contains({0.1 + 0.109, 0.2}));
  EXPECT_FALSE(rectangle.contains({0.1, -0.01}));
}

TEST(Corridor, WidthIsTheLargerOfObjectAndManoeuvreDiameters) {
  EXPECT_DOUBLE_EQ(corridor_width(0.035, 0.11), 0.22);
  EXPECT_DOUBLE_EQ(corridor_width(0.25, 0.11), 0.5);
}

TEST(Corridor, NoCorridorFromOutside) {
  EXPECT_FALSE(corridor_along(ConvexRegion::circle({0, 0}, 0.5), {{0.6, 0.0}, 0.035}, 0.0, 0.11));
}

TEST(Corridor, MinimalHeadsForTheNearestBoundaryPoint) {
  const auto square = ConvexRegion::square({0, 0}, 1.0);
  EXPECT_NEAR(minimal_corridor_heading(square, {0.3, 0.1}), 0.0, 1e-12);
  EXPECT_NEAR(minimal_corridor_heading(square, {0.1, -0.4}), -kPi / 2, 1e-12);
  const auto circle = ConvexRegion::circle({1, 1}, 0.5);
  EXPECT_NEAR(minimal_corridor_heading(circle, {0.8, 1.2}), 3 * kPi / 4, 1e-12);
  // At a circle's centre every heading is minimal; the choice is finite.
  EXPECT_TRUE(std::isfinite(minimal_corridor_heading(circle, {1, 1})));
  // On the boundary: along the outward normal.
  EXPECT_NEAR(minimal_corridor_heading(square, {0.5, 0.0}), 0.0, 1e-9);
  EXPECT_NEAR(minimal_corridor_heading(square, {0.5, 0.3}), 0.0, 1e-9);
  EXPECT_NEAR(minimal_corridor_heading(circle, {1.0, 1.5}), kPi / 2, 1e-9);
}

TEST(Corridor, StartPlaceIsBehindTheObjectTouchingIt) {
  const Vec2 start = start_place({{0.2, 0.1}, 0.035}, {0.0, 1.0}, 0.11);
  EXPECT_NEAR(start.x(), 0.2, 1e-15);
  EXPECT_NEAR(start.y(), 0.1 - 0.145, 1e-15);
}

TEST(Corridor, WrapAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-5 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(wrap_angle(0.25), 0.25);
}

}  // namespace
}  // namespace terraclean::planning
