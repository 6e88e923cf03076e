// Wheel odometry of a differential drive: straight lines, turns on the
// spot, circles, and wrapping encoder counters.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "terraclean/firmware/odometry.hpp"

namespace {

using namespace terraclean::firmware;

constexpr float kPi = 3.14159265358979f;

TEST(WheelOdometry, FirstUpdateOnlySetsTheReference) {
  WheelOdometry odometry(1000.0f, 0.1f);
  odometry.update(123456, -98765);
  EXPECT_EQ(odometry.pose().x, 0.0f);
  EXPECT_EQ(odometry.left_distance(), 0.0f);
}

TEST(WheelOdometry, StraightLineOfOneMetre) {
  WheelOdometry odometry(4000.0f, 0.12f);
  odometry.update(0, 0);
  for (std::int32_t ticks = 40; ticks <= 4000; ticks += 40) {
    odometry.update(ticks, ticks);
  }
  EXPECT_NEAR(odometry.pose().x, 1.0f, 1e-5f);
  EXPECT_NEAR(odometry.pose().y, 0.0f, 1e-6f);
  EXPECT_NEAR(odometry.pose().theta, 0.0f, 1e-6f);
  EXPECT_NEAR(odometry.left_distance(), 1.0f, 1e-5f);
}

TEST(WheelOdometry, TurnOnTheSpotByAQuarterTurn) {
  const float wheel_base = 0.12f;
  const float ticks_per_metre = 4000.0f;
  WheelOdometry odometry(ticks_per_metre, wheel_base);
  odometry.update(0, 0);
  // Each wheel travels a quarter of the circle of radius wheel_base / 2.
  const float arc = 0.5f * kPi * (0.5f * wheel_base);
  const auto ticks = static_cast<std::int32_t>(std::lround(arc * ticks_per_metre));
  for (std::int32_t t = 1; t <= ticks; ++t) {
    odometry.update(-t, t);
  }
  EXPECT_NEAR(odometry.pose().theta, 0.5f * kPi, 0.01f);
  EXPECT_NEAR(odometry.pose().x, 0.0f, 1e-6f);
  EXPECT_NEAR(odometry.pose().y, 0.0f, 1e-6f);
}

TEST(WheelOdometry, ArcEndsOnItsCircleEvenWithCoarseSteps) {
  // Left wheel on radius 0.44, right on 0.56: centre radius 0.5 m, turning
  // left. Half a circle brings the robot to (0, 1) facing backwards.
  const float wheel_base = 0.12f;
  const float ticks_per_metre = 100000.0f;
  WheelOdometry odometry(ticks_per_metre, wheel_base);
  odometry.update(0, 0);
  const int steps = 8;  // 22.5 degrees per step: exact arcs need no fine steps
  const double left_total = kPi * 0.44 * ticks_per_metre;
  const double right_total = kPi * 0.56 * ticks_per_metre;
  for (int i = 1; i <= steps; ++i) {
    odometry.update(static_cast<std::int32_t>(std::lround(left_total * i / steps)),
                    static_cast<std::int32_t>(std::lround(right_total * i / steps)));
  }
  EXPECT_NEAR(odometry.pose().x, 0.0f, 1e-4f);
  EXPECT_NEAR(odometry.pose().y, 1.0f, 1e-4f);
  EXPECT_NEAR(std::fabs(odometry.pose().theta), kPi, 1e-4f);
}

TEST(WheelOdometry, FullCircleReturnsToTheStart) {
  WheelOdometry odometry(10000.0f, 0.12f);
  odometry.update(0, 0);
  const double left_total = 2.0 * kPi * 0.24 * 10000.0;
  const double right_total = 2.0 * kPi * 0.36 * 10000.0;
  for (int i = 1; i <= 100; ++i) {
    odometry.update(static_cast<std::int32_t>(std::lround(left_total * i / 100)),
                    static_cast<std::int32_t>(std::lround(right_total * i / 100)));
  }
  EXPECT_NEAR(odometry.pose().x, 0.0f, 1e-3f);
  EXPECT_NEAR(odometry.pose().y, 0.0f, 1e-3f);
  EXPECT_NEAR(odometry.pose().theta, 0.0f, 1e-3f);
}

TEST(WheelOdometry, CountersMayWrap) {
  WheelOdometry odometry(1000.0f, 0.1f);
  const std::int32_t top = std::numeric_limits<std::int32_t>::max();
  odometry.update(top - 5, top - 5);
  odometry.update(std::numeric_limits<std::int32_t>::min() + 4, std::numeric_limits<std::int32_t>::min() + 4);
  EXPECT_NEAR(odometry.pose().x, 0.010f, 1e-6f);  // 10 ticks forwards
}

TEST(WheelOdometry, BackwardsIsNegativeX) {
  WheelOdometry odometry(1000.0f, 0.1f);
  odometry.update(0, 0);
  odometry.update(-500, -500);
  EXPECT_NEAR(odometry.pose().x, -0.5f, 1e-6f);
}

TEST(WrapAngle, IntoHalfOpenRange) {
  EXPECT_NEAR(wrap_angle(3.0f * kPi / 2.0f), -kPi / 2.0f, 1e-5f);
  EXPECT_NEAR(wrap_angle(-3.0f * kPi / 2.0f), kPi / 2.0f, 1e-5f);
  EXPECT_LT(wrap_angle(kPi), kPi);
  EXPECT_GE(wrap_angle(-kPi), -kPi);
}

}  // namespace
