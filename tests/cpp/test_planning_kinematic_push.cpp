// The kinematic push model: where the object and the robot end up.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/kinematic_push.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;

TEST(KinematicPush, ObjectEndsJustOutside) {
  for (const auto& territory : {ConvexRegion::circle({0, 0}, 0.5), ConvexRegion::square({0, 0}, 1.0)}) {
    const Disc can{{0.2, 0.1}, 0.035};
    const Vec2 u = Vec2(1.0, 0.3).normalized();
    const double t = exit_distance(territory, can, u);
    const geometry::Disc moved{can.center + u * t, can.radius};
    EXPECT_TRUE(territory.disc_outside(moved));
    EXPECT_NEAR(territory.signed_distance(moved.center), can.radius, 2 * kPushMargin);
  }
}

TEST(KinematicPush, RobotEndsOnTheAxisInside) {
  const auto territory = ConvexRegion::circle({0, 0}, 0.5);
  const Disc can{{0.3, 0.0}, 0.035};
  const Vec2 u(1.0, 0.0);
  const Vec2 start = start_place(can, u, 0.11);
  const auto result = kinematic_push(territory, can, u, start, {0.0992, 0.075});
  ASSERT_TRUE(result);
  EXPECT_NEAR(result->object_final.x(), 0.535, 1e-5);
  EXPECT_EQ(result->robot_final.y(), 0.0);
  EXPECT_TRUE(territory.contains_disc({result->robot_final, 0.0992}));
  // It backed up until its circle was inside: it touches the boundary.
  EXPECT_NEAR(territory.signed_distance(result->robot_final), -0.0992, 1e-8);
}

TEST(KinematicPush, RobotStaysAtThePushPointWhenItFitsInside) {
  // A robot of no width: no backing up needed, it stops with its nose on
  // the object.
  const auto territory = ConvexRegion::square({0, 0}, 1.0);
  const Disc can{{0.3, 0.0}, 0.035};
  const Vec2 u(1.0, 0.0);
  const auto result = kinematic_push(territory, can, u, start_place(can, u, 0.11), {0.0, 0.075});
  ASSERT_TRUE(result);
  EXPECT_NEAR(result->robot_final.x(), result->object_final.x() - 0.035 - 0.075, 1e-12);
}

TEST(KinematicPush, VeryObliquePushIsInvalid) {
  // Crossing the top edge at 10 degrees, the can's centre must go
  // r / sin(10 deg) = 0.2 m past the line before the can is out: further
  // than the robot's nose and the can's radius reach, so the robot's centre
  // would have to leave the territory.
  const auto territory = ConvexRegion::square({0, 0}, 1.0);
  const Disc can{{0.0, 0.46}, 0.035};
  const Vec2 u = geometry::unit_vector(10.0 * std::numbers::pi / 180.0);
  EXPECT_FALSE(kinematic_push(territory, can, u, start_place(can, u, 0.11), {0.0992, 0.075}));
}

TEST(KinematicPush, AdvanceInsideIsExact) {
  const auto circle = ConvexRegion::circle({0, 0}, 0.5);
  EXPECT_NEAR(advance_inside(circle, {0.0, 0.0}, {1.0, 0.0}, 0.1), 0.4, 1e-15);
  const auto square = ConvexRegion::square({0, 0}, 1.0);
  EXPECT_NEAR(advance_inside(square, {0.0, 0.0}, Vec2(1.0, 1.0).normalized(), 0.1), 0.4 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(advance_inside(square, {0.45, 0.0}, {1.0, 0.0}, 0.1), 0.0);
}

}  // namespace
}  // namespace terraclean::planning
