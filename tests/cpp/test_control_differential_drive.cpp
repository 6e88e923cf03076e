#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "terraclean/control/differential_drive.hpp"

namespace terraclean::control {
namespace {

scenario::Robot robot() { return {}; }

double forward(const WheelSpeeds& s) { return 0.5 * (s.left + s.right); }
double turn(const WheelSpeeds& s, const scenario::Robot& r) { return (s.right - s.left) / r.wheel_base; }

TEST(WheelSpeeds, WithinLimitsUnchanged) {
  const auto r = robot();
  const WheelSpeeds s = wheel_speeds(0.2, 1.0, r);
  EXPECT_DOUBLE_EQ(s.left, 0.2 - 1.0 * r.wheel_base / 2.0);
  EXPECT_DOUBLE_EQ(s.right, 0.2 + 1.0 * r.wheel_base / 2.0);
  EXPECT_NEAR(forward(s), 0.2, 1e-12);
  EXPECT_NEAR(turn(s, r), 1.0, 1e-12);
}

TEST(WheelSpeeds, TurnInPlaceIsEqualAndOpposite) {
  const auto r = robot();
  const WheelSpeeds s = wheel_speeds(0.0, -2.0, r);
  EXPECT_DOUBLE_EQ(s.left, -s.right);
  EXPECT_NEAR(turn(s, r), -2.0, 1e-12);
}

TEST(WheelSpeeds, RespectsLimitsAndKeepsCurvature) {
  const auto r = robot();
  for (double v : {-1.0, -0.3, 0.0, 0.1, 0.35, 0.5, 2.0}) {
    for (double omega : {-20.0, -4.5, -1.0, 0.0, 0.5, 3.0, 6.0, 50.0}) {
      const WheelSpeeds s = wheel_speeds(v, omega, r);
      EXPECT_LE(std::abs(s.left), r.max_speed + 1e-12) << v << " " << omega;
      EXPECT_LE(std::abs(s.right), r.max_speed + 1e-12) << v << " " << omega;
      EXPECT_LE(std::abs(turn(s, r)), r.max_angular_speed + 1e-12) << v << " " << omega;
      // One common scale factor k in (0, 1]: the curvature omega / v is kept.
      const double k = std::abs(v) > 0.0 ? forward(s) / v : turn(s, r) / omega;
      if (v == 0.0 && omega == 0.0) continue;
      EXPECT_GT(k, 0.0) << v << " " << omega;
      EXPECT_LE(k, 1.0 + 1e-12) << v << " " << omega;
      EXPECT_NEAR(forward(s), k * v, 1e-12) << v << " " << omega;
      EXPECT_NEAR(turn(s, r), k * omega, 1e-9) << v << " " << omega;
    }
  }
}

TEST(WheelSpeeds, ScalesToTheTighterLimit) {
  const auto r = robot();
  // Fast straight: the wheel limit binds.
  WheelSpeeds s = wheel_speeds(1.0, 0.0, r);
  EXPECT_NEAR(s.left, r.max_speed, 1e-12);
  EXPECT_NEAR(s.right, r.max_speed, 1e-12);
  // Fast spin: the turn-rate limit binds (4 rad/s needs only 0.24 m/s wheels).
  s = wheel_speeds(0.0, 10.0, r);
  EXPECT_NEAR(turn(s, r), r.max_angular_speed, 1e-12);
  EXPECT_NEAR(s.right, r.max_angular_speed * r.wheel_base / 2.0, 1e-12);
}

TEST(WrapAngle, IntoMinusPiPi) {
  EXPECT_NEAR(wrap_angle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(2.0 * std::numbers::pi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(-2.0 * std::numbers::pi - 0.5), -0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(3.0 * std::numbers::pi / 2.0), -std::numbers::pi / 2.0, 1e-12);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GE(w, -std::numbers::pi);
    EXPECT_LT(w, std::numbers::pi);
    EXPECT_NEAR(std::remainder(w - a, 2.0 * std::numbers::pi), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace terraclean::control
