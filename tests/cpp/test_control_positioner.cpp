#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "terraclean/control/positioner.hpp"
#include "unicycle.hpp"

namespace terraclean::control {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

struct Case {
  double start;
  double target;
};

class PositionerTurns : public ::testing::TestWithParam<Case> {};

TEST_P(PositionerTurns, ReachesHeadingWithoutOvershoot) {
  const ControllerConfig config;
  scenario::Robot robot;
  robot.pose = {{0.2, -0.1}, GetParam().start};
  test::Unicycle sim(robot);
  Positioner positioner(config, robot);
  positioner.start(GetParam().target);

  const double initial_error = wrap_angle(GetParam().target - GetParam().start);
  double t = 0.0;
  int crossings = 0;
  while (!positioner.done() && t < 3.0) {
    const WheelSpeeds s = positioner.update(sim.pose());
    EXPECT_DOUBLE_EQ(s.left, -s.right);
    sim.step(s);
    t += test::Unicycle::dt;
    const double error = wrap_angle(GetParam().target - sim.pose().heading);
    // An overshoot beyond the tolerance would put the error on the other side.
    if (std::abs(error) > config.heading_tolerance && error * initial_error < 0.0) ++crossings;
  }
  ASSERT_TRUE(positioner.done()) << "not done after " << t << " s";
  EXPECT_EQ(crossings, 0);
  // Once done it stays done and the robot settles within the tolerance (plus
  // what the wheels need to stop).
  for (int i = 0; i < 60; ++i) {
    const WheelSpeeds s = positioner.update(sim.pose());
    EXPECT_EQ(s.left, 0.0);
    EXPECT_EQ(s.right, 0.0);
    sim.step(s);
    EXPECT_TRUE(positioner.done());
  }
  EXPECT_LT(std::abs(wrap_angle(GetParam().target - sim.pose().heading)),
            config.heading_tolerance + 0.01);
  EXPECT_NEAR(sim.pose().position.x(), 0.2, 1e-9);
  EXPECT_NEAR(sim.pose().position.y(), -0.1, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Starts, PositionerTurns,
    ::testing::Values(Case{0.0, 0.0}, Case{0.0, 0.02}, Case{0.0, 0.05}, Case{0.0, -0.05},
                      Case{0.0, 90.0 * kDegree}, Case{0.0, -90.0 * kDegree},
                      Case{179.0 * kDegree, 0.0}, Case{-179.0 * kDegree, 0.0},
                      Case{0.0, 179.0 * kDegree}, Case{0.0, -179.0 * kDegree},
                      Case{170.0 * kDegree, -170.0 * kDegree},  // 20 deg across +-pi
                      Case{3.0, 3.0 + 2.0 * std::numbers::pi},  // same heading, unwrapped
                      Case{-2.0, 1.1}, Case{1.0, 7.5}));

TEST(Positioner, IdleUntilStarted) {
  const ControllerConfig config;
  const scenario::Robot robot;
  Positioner positioner(config, robot);
  EXPECT_TRUE(positioner.done());
  const WheelSpeeds s = positioner.update({{0.0, 0.0}, 1.0});
  EXPECT_EQ(s.left, 0.0);
  EXPECT_EQ(s.right, 0.0);
}

TEST(Positioner, KeepsAMinimumTurnRate) {
  const ControllerConfig config;
  const scenario::Robot robot;
  Positioner positioner(config, robot);
  positioner.start(0.05);  // heading_gain * 0.05 = 0.2 rad/s, below the minimum
  const WheelSpeeds s = positioner.update({{0.0, 0.0}, 0.0});
  EXPECT_NEAR((s.right - s.left) / robot.wheel_base, 0.3, 1e-12);
}

}  // namespace
}  // namespace terraclean::control
