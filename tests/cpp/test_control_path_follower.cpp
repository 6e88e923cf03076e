#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "terraclean/control/path_follower.hpp"
#include "unicycle.hpp"

namespace terraclean::control {
namespace {

struct PathCase {
  std::string name;
  scenario::Pose start;
  std::vector<Vec2> path;
};

double path_length(const scenario::Pose& start, const std::vector<Vec2>& path) {
  double length = (path.front() - start.position).norm();
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

class PathFollowerReaches : public ::testing::TestWithParam<PathCase> {};

TEST_P(PathFollowerReaches, GoalWithinToleranceWithoutOscillation) {
  const ControllerConfig config;
  scenario::Robot robot;
  robot.pose = GetParam().start;
  const std::vector<Vec2>& path = GetParam().path;
  const Vec2 goal = path.back();
  test::Unicycle sim(robot);
  PathFollower follower(config, robot);
  follower.start(path);
  ASSERT_FALSE(follower.done());

  // Time bound: the path at a fifth of the cruise speed, plus turning round.
  const double time_limit = 5.0 * path_length(robot.pose, path) / config.cruise_speed + 3.0;
  double t = 0.0;
  int turn_sign_changes = 0;
  int last_turn_sign = 0;
  while (!follower.done() && t < time_limit) {
    const WheelSpeeds s = follower.update(sim.pose());
    EXPECT_GE(s.left + s.right, -1e-12) << "reversing at t = " << t;
    const double omega = (s.right - s.left) / robot.wheel_base;
    // Turning to and fro near the goal is the oscillation we must not have.
    if ((sim.pose().position - goal).norm() < 0.05 && std::abs(omega) > 0.1) {
      const int sign = omega > 0.0 ? 1 : -1;
      if (last_turn_sign != 0 && sign != last_turn_sign) ++turn_sign_changes;
      last_turn_sign = sign;
    }
    sim.step(s);
    t += test::Unicycle::dt;
  }
  ASSERT_TRUE(follower.done()) << "not done after " << t << " s, "
                               << (sim.pose().position - goal).norm() << " m from the goal";
  EXPECT_LE(turn_sign_changes, 2);
  EXPECT_LT((sim.pose().position - goal).norm(), config.goal_tolerance);

  // Once done: zero speeds, stays done, and the robot (braking) stays within
  // the tolerance.
  for (int i = 0; i < 120; ++i) {
    const WheelSpeeds s = follower.update(sim.pose());
    EXPECT_EQ(s.left, 0.0);
    EXPECT_EQ(s.right, 0.0);
    sim.step(s);
    EXPECT_TRUE(follower.done());
    EXPECT_LT((sim.pose().position - goal).norm(), config.goal_tolerance) << "step " << i;
  }
  EXPECT_EQ(sim.speed(), 0.0);
}

const double kPi = std::numbers::pi;

INSTANTIATE_TEST_SUITE_P(
    Paths, PathFollowerReaches,
    ::testing::Values(
        PathCase{"straight", {{0.0, 0.0}, 0.0}, {{0.0, 0.0}, {0.5, 0.0}}},
        PathCase{"straight_diagonal", {{0.1, 0.1}, kPi / 4.0}, {{0.1, 0.1}, {0.4, 0.4}}},
        PathCase{"l_turn", {{0.0, 0.0}, 0.0}, {{0.0, 0.0}, {0.4, 0.0}, {0.4, 0.3}}},
        PathCase{"l_turn_right", {{0.0, 0.0}, 0.0}, {{0.0, 0.0}, {0.3, 0.0}, {0.3, -0.3}}},
        PathCase{"u_turn",
                 {{0.0, 0.0}, 0.0},
                 {{0.0, 0.0}, {0.4, 0.0}, {0.4, 0.2}, {0.0, 0.2}}},
        PathCase{"tight_u_turn",
                 {{0.0, 0.0}, 0.0},
                 {{0.0, 0.0}, {0.3, 0.0}, {0.3, 0.05}, {0.0, 0.05}}},
        PathCase{"zig_zag",
                 {{0.0, 0.0}, 0.0},
                 {{0.0, 0.0}, {0.2, 0.1}, {0.4, -0.1}, {0.6, 0.1}, {0.8, -0.1}}},
        PathCase{"goal_behind", {{0.0, 0.0}, 0.0}, {{0.0, 0.0}, {-0.3, 0.0}}},
        PathCase{"goal_just_behind", {{0.0, 0.0}, 0.0}, {{-0.03, 0.0}}},
        PathCase{"goal_just_aside", {{0.0, 0.0}, 0.0}, {{0.0, 0.025}}},
        PathCase{"single_point", {{0.0, 0.0}, 0.0}, {{0.3, 0.2}}},
        PathCase{"single_point_behind_left", {{0.0, 0.0}, 1.0}, {{-0.2, -0.25}}},
        PathCase{"starts_off_path", {{0.0, 0.05}, 0.3}, {{0.0, 0.0}, {0.5, 0.0}, {0.5, 0.4}}},
        PathCase{"repeated_points", {{0.0, 0.0}, 0.0}, {{0.0, 0.0}, {0.2, 0.0}, {0.2, 0.0}, {0.2, 0.2}}}),
    [](const ::testing::TestParamInfo<PathCase>& param_info) { return param_info.param.name; });

TEST(PathFollower, StaysOnAStraightPath) {
  const ControllerConfig config;
  const scenario::Robot robot;
  test::Unicycle sim(robot);
  PathFollower follower(config, robot);
  follower.start({{0.0, 0.0}, {0.6, 0.0}});
  double worst = 0.0;
  for (int i = 0; i < 600 && !follower.done(); ++i) {
    sim.step(follower.update(sim.pose()));
    worst = std::max(worst, std::abs(sim.pose().position.y()));
  }
  EXPECT_TRUE(follower.done());
  EXPECT_LT(worst, 1e-6);
}

TEST(PathFollower, CruisesThenSlowsDown) {
  const ControllerConfig config;
  const scenario::Robot robot;
  PathFollower follower(config, robot);
  follower.start({{0.0, 0.0}, {1.0, 0.0}});
  WheelSpeeds s = follower.update({{0.2, 0.0}, 0.0});
  EXPECT_NEAR(0.5 * (s.left + s.right), config.cruise_speed, 1e-12);
  s = follower.update({{1.0 - config.slow_down_distance / 2.0, 0.0}, 0.0});
  EXPECT_NEAR(0.5 * (s.left + s.right), 0.5 * (config.cruise_speed + config.approach_speed), 1e-12);
}

TEST(PathFollower, TurnsInPlaceTowardsAFarOffTarget) {
  const ControllerConfig config;
  const scenario::Robot robot;
  PathFollower follower(config, robot);
  follower.start({{0.0, 0.0}, {0.0, 0.5}});  // 90 deg to the left
  const WheelSpeeds s = follower.update({{0.0, 0.0}, 0.0});
  EXPECT_DOUBLE_EQ(s.left, -s.right);
  EXPECT_GT(s.right, 0.0);
}

TEST(PathFollower, DoneUntilRestarted) {
  const ControllerConfig config;
  const scenario::Robot robot;
  PathFollower follower(config, robot);
  EXPECT_TRUE(follower.done());
  follower.start({{0.0, 0.0}, {0.005, 0.0}});
  WheelSpeeds s = follower.update({{0.0, 0.0}, 0.0});
  EXPECT_TRUE(follower.done());
  // Moved off the goal again: still done, still zero.
  s = follower.update({{-0.2, 0.0}, 0.0});
  EXPECT_TRUE(follower.done());
  EXPECT_EQ(s.left, 0.0);
  EXPECT_EQ(s.right, 0.0);
  follower.start({{0.5, 0.0}});
  EXPECT_FALSE(follower.done());
}

}  // namespace
}  // namespace terraclean::control
