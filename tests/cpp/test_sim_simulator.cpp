// The Box2D simulator: floor friction, motor model, pushing, removal, time
// outside, odometry and determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/scenario/rng.hpp"
#include "terraclean/sim/simulator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

using terraclean::geometry::ConvexRegion;
using terraclean::geometry::OrientedRect;
using terraclean::geometry::Vec2;
using terraclean::scenario::Object;
using terraclean::scenario::ObjectShape;
using terraclean::scenario::Scenario;
using terraclean::sim::SimOptions;
using terraclean::sim::Simulator;
using terraclean::sim::WheelCommand;

constexpr double kG = 9.81;

Object can(const std::string& id, Vec2 position, double radius = 0.035) {
  Object o;
  o.id = id;
  o.position = position;
  o.radius = radius;
  return o;
}

Object box(const std::string& id, Vec2 position, Vec2 size, double angle) {
  Object o;
  o.id = id;
  o.position = position;
  o.shape = ObjectShape::box;
  o.size = size;
  o.angle = angle;
  o.radius = 0.5 * size.norm() + 1e-4;
  return o;
}

/// Circle territory of radius 0.5 m, the robot at `robot_at` heading +x.
Scenario basic(Vec2 robot_at = {-0.3, 0.0}) {
  Scenario s;
  s.territory = ConvexRegion::circle({0.0, 0.0}, 0.5);
  s.robot.pose.position = robot_at;
  s.robot.pose.heading = 0.0;
  s.physics.time_step = 1.0 / 60.0;
  return s;
}

void run(Simulator& sim, const WheelCommand& command, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / sim.time_step()));
  for (int i = 0; i < n; ++i) {
    sim.step(command);
  }
}

double speed(const terraclean::sim::ObjectState& o) { return o.velocity.norm(); }

TEST(SimSimulator, CanLeftAloneStaysPut) {
  Scenario s = basic();
  s.objects = {can("can1", {0.2, 0.1}), box("box1", {-0.1, 0.25}, {0.07, 0.05}, 0.4)};
  Simulator sim(s);
  run(sim, {0.0, 0.0}, 2.0);
  ASSERT_EQ(sim.objects().size(), 2u);
  EXPECT_NEAR(sim.objects()[0].position.x(), 0.2, 1e-6);
  EXPECT_NEAR(sim.objects()[0].position.y(), 0.1, 1e-6);
  EXPECT_NEAR(sim.objects()[1].position.x(), -0.1, 1e-6);
  EXPECT_NEAR(sim.objects()[1].angle, 0.4, 1e-6);
  EXPECT_EQ(sim.objects()[0].velocity.norm(), 0.0);
  EXPECT_EQ(sim.collisions(), 0u);
  EXPECT_EQ(sim.removed_count(), 0u);
  EXPECT_NEAR(sim.robot().pose.position.x(), -0.3, 1e-6);
  EXPECT_NEAR(sim.time(), 2.0, 1e-9);
}

TEST(SimSimulator, HitCanSlidesToRestByFloorFriction) {
  Scenario s = basic({-0.3, 0.0});
  s.physics.floor_friction = 0.1;       // mu g = 0.981 m/s^2
  s.robot.max_acceleration = 1000.0;    // the robot stops in one step and lets the can go
  s.objects = {can("can1", {-0.15, 0.0})};
  Simulator sim(s);
  // Drive until the can has been hit and moves at the robot's speed.
  double peak = 0.0;
  for (int i = 0; i < 60 && peak < 0.3; ++i) {
    sim.step({0.35, 0.35});
    peak = std::max(peak, speed(sim.objects()[0]));
  }
  ASSERT_GT(peak, 0.3);
  EXPECT_GE(sim.collisions(), 1u);
  const double mu_g = s.physics.floor_friction * kG;
  // Stop; the can slides on alone and decelerates at mu g.
  sim.step({0.0, 0.0});
  sim.step({0.0, 0.0});
  const double v0 = speed(sim.objects()[0]);
  ASSERT_GT(v0, 0.2);
  run(sim, {0.0, 0.0}, 0.1);
  const double v1 = speed(sim.objects()[0]);
  EXPECT_NEAR((v0 - v1) / 0.1, mu_g, 0.02 * mu_g);
  // At rest within the computed time (plus one step), not much sooner.
  const double t_rest = v1 / mu_g;
  run(sim, {0.0, 0.0}, t_rest - 0.05);
  EXPECT_GT(speed(sim.objects()[0]), 0.0);
  run(sim, {0.0, 0.0}, 0.05 + 2.0 / 60.0);
  EXPECT_LT(speed(sim.objects()[0]), 1e-6);
  // Still ahead of the robot and on the line.
  EXPECT_GT(sim.objects()[0].position.x(), sim.robot().pose.position.x() + 0.1);
  EXPECT_NEAR(sim.objects()[0].position.y(), 0.0, 1e-3);
}

TEST(SimSimulator, StraightDriveCoversDistanceWithAccelerationRamp) {
  Scenario s = basic({-0.3, 0.0});
  Simulator sim(s);
  const double v = 0.2;
  const double dt = sim.time_step();
  double expected = 0.0;
  double wheel = 0.0;
  for (int i = 0; i < 150; ++i) {
    sim.step({v, v});
    wheel = std::min(wheel + s.robot.max_acceleration * dt, v);
    expected += wheel * dt;
  }
  EXPECT_NEAR(sim.robot().pose.position.x() + 0.3, expected, 1e-4);
  EXPECT_NEAR(expected, v * sim.time() - v * v / (2.0 * s.robot.max_acceleration), 5e-3);
  EXPECT_NEAR(sim.robot().pose.position.y(), 0.0, 1e-6);
  EXPECT_NEAR(sim.robot().pose.heading, 0.0, 1e-6);
  EXPECT_NEAR(sim.robot().linear_speed, v, 1e-6);
  EXPECT_DOUBLE_EQ(sim.robot().wheels.left, v);
}

TEST(SimSimulator, AccelerationIsLimited) {
  Scenario s = basic();
  Simulator sim(s);
  sim.step({0.3, -0.1});
  const double dv = s.robot.max_acceleration * sim.time_step();
  EXPECT_DOUBLE_EQ(sim.robot().wheels.left, dv);
  EXPECT_DOUBLE_EQ(sim.robot().wheels.right, -dv);
  sim.step({0.3, -0.1});
  EXPECT_DOUBLE_EQ(sim.robot().wheels.left, 2 * dv);
  EXPECT_DOUBLE_EQ(sim.robot().wheels.right, -2 * dv);
  run(sim, {0.3, -0.1}, 1.0);
  EXPECT_DOUBLE_EQ(sim.robot().wheels.right, -0.1);
}

TEST(SimSimulator, WheelCommandsBeyondLimitsAreClamped) {
  Scenario s = basic({-0.3, 0.0});
  Simulator sim(s);
  run(sim, {5.0, 5.0}, 0.5);
  EXPECT_DOUBLE_EQ(sim.robot().wheels.left, s.robot.max_speed);
  EXPECT_DOUBLE_EQ(sim.robot().wheels.right, s.robot.max_speed);
  EXPECT_NEAR(sim.robot().linear_speed, s.robot.max_speed, 1e-6);
  run(sim, {-5.0, -5.0}, 1.0);
  EXPECT_DOUBLE_EQ(sim.robot().wheels.left, -s.robot.max_speed);
}

TEST(SimSimulator, TurnInPlaceAtExpectedRate) {
  Scenario s = basic({0.0, 0.0});
  Simulator sim(s);
  // 0.2 / 0.12 = 1.667 rad/s, within the limit.
  run(sim, {-0.1, 0.1}, 0.5);
  const double w = 0.2 / s.robot.wheel_base;
  EXPECT_NEAR(sim.robot().angular_speed, w, 1e-5);
  const double h0 = sim.robot().pose.heading;
  run(sim, {-0.1, 0.1}, 1.0);
  EXPECT_NEAR(sim.robot().pose.heading - h0, w * 1.0, 1e-4);
  EXPECT_NEAR(sim.robot().pose.position.norm(), 0.0, 1e-6);
  // 0.7 / 0.12 = 5.8 rad/s: clamped to max_angular_speed, both wheels scaled.
  run(sim, {0.35, -0.35}, 1.0);
  EXPECT_NEAR(sim.robot().angular_speed, -s.robot.max_angular_speed, 1e-5);
  const double wheel = 0.5 * s.robot.max_angular_speed * s.robot.wheel_base;
  EXPECT_NEAR(sim.robot().wheels.left, wheel, 1e-12);
  EXPECT_NEAR(sim.robot().wheels.right, -wheel, 1e-12);
}

TEST(SimSimulator, RobotPushesCanForward) {
  Scenario s = basic({-0.3, 0.0});
  s.objects = {can("can1", {-0.1, 0.0})};
  Simulator sim(s);
  run(sim, {0.2, 0.2}, 2.0);
  const auto& c = sim.objects()[0];
  const auto r = sim.robot();
  EXPECT_GT(c.position.x(), 0.15);
  // Right in front of the bumper.
  EXPECT_NEAR(c.position.x() - r.pose.position.x(), 0.5 * s.robot.footprint.length + 0.035, 0.02);
  EXPECT_NEAR(c.position.y(), 0.0, 0.01);
  EXPECT_GE(sim.collisions(), 1u);
}

TEST(SimSimulator, RobotPushesBoxForward) {
  Scenario s = basic({-0.3, 0.0});
  s.objects = {box("box1", {-0.1, 0.0}, {0.07, 0.07}, 0.0)};
  Simulator sim(s);
  run(sim, {0.2, 0.2}, 2.0);
  const auto& b = sim.objects()[0];
  EXPECT_GT(b.position.x(), 0.15);
  EXPECT_NEAR(b.position.x() - sim.robot().pose.position.x(), 0.5 * s.robot.footprint.length + 0.035, 0.03);
  EXPECT_NEAR(b.position.y(), 0.0, 0.01);
  EXPECT_NEAR(b.angle, 0.0, 0.05);
  EXPECT_GE(sim.collisions(), 1u);
}

TEST(SimSimulator, CanPushedOverCircleLineIsRemovedAndStays) {
  Scenario s = basic({0.0, 0.0});
  s.objects = {can("can1", {0.25, 0.0}), can("other", {-0.3, 0.2})};
  Simulator sim(s);
  double x_at_removal = 0.0;
  for (int i = 0; i < 240 && sim.removed_count() == 0; ++i) {
    sim.step({0.3, 0.3});
    x_at_removal = sim.objects()[0].position.x();
  }
  ASSERT_EQ(sim.removed_count(), 1u);
  const auto& c = sim.objects()[0];
  EXPECT_TRUE(c.removed);
  EXPECT_GT(c.removed_at, 0.0);
  EXPECT_DOUBLE_EQ(c.removed_at, sim.time());
  EXPECT_GE(x_at_removal, 0.5 + 0.035);
  EXPECT_LT(x_at_removal, 0.5 + 0.035 + 0.3 * sim.time_step() + 1e-4);
  EXPECT_FALSE(sim.objects()[1].removed);
  // Still in the world: pushed further, removed_at unchanged.
  const double removed_at = c.removed_at;
  run(sim, {0.3, 0.3}, 0.3);
  EXPECT_EQ(sim.objects().size(), 2u);
  EXPECT_GT(sim.objects()[0].position.x(), x_at_removal + 0.05);
  EXPECT_EQ(sim.objects()[0].removed_at, removed_at);
  EXPECT_EQ(sim.removed_count(), 1u);
}

/// Pushes the only object in +x until it is removed; returns the step's state
/// before and at removal.
struct RemovalTrace {
  terraclean::sim::ObjectState before, at;
};
RemovalTrace push_until_removed(Simulator& sim) {
  RemovalTrace trace;
  trace.at = sim.objects()[0];
  for (int i = 0; i < 400 && sim.removed_count() == 0; ++i) {
    trace.before = sim.objects()[0];
    sim.step({0.3, 0.3});
    trace.at = sim.objects()[0];
  }
  return trace;
}

TEST(SimSimulator, BoxRemovedFromCircleTerritoryOnlyWhenFullyOutside) {
  Scenario s = basic({0.0, 0.0});
  s.objects = {box("box1", {0.2, 0.0}, {0.07, 0.07}, 0.0)};
  Simulator sim(s);
  const RemovalTrace t = push_until_removed(sim);
  ASSERT_TRUE(t.at.removed);
  EXPECT_GT(t.at.removed_at, 0.0);
  // Circumscribed circle would say 0.5 + 0.0495; the box itself is out at 0.5 + 0.035.
  const auto rect = [&](const terraclean::sim::ObjectState& o) {
    return OrientedRect(o.position, 0.07, 0.07, o.angle);
  };
  EXPECT_GE(rect(t.at).distance_to({0.0, 0.0}), 0.5);
  EXPECT_LT(rect(t.before).distance_to({0.0, 0.0}), 0.5);
  EXPECT_LT(t.at.position.x(), 0.5 + 0.045);
}

TEST(SimSimulator, BoxAndCanRemovedFromSquareTerritory) {
  for (const bool is_box : {true, false}) {
    Scenario s = basic({0.0, 0.0});
    s.territory = ConvexRegion::square({0.0, 0.0}, 1.0);  // x, y in [-0.5, 0.5]
    s.objects = {is_box ? box("b", {0.2, 0.0}, {0.07, 0.05}, 0.0) : can("c", {0.2, 0.0})};
    Simulator sim(s);
    const RemovalTrace t = push_until_removed(sim);
    ASSERT_TRUE(t.at.removed) << is_box;
    const double half = 0.035;  // 0.07 / 2 for the box, the radius for the can
    double min_x_at = t.at.position.x() - half;
    double min_x_before = t.before.position.x() - half;
    if (is_box) {
      min_x_at = 1e9;
      min_x_before = 1e9;
      for (const Vec2& c : OrientedRect(t.at.position, 0.07, 0.05, t.at.angle).corners()) {
        min_x_at = std::min(min_x_at, c.x());
      }
      for (const Vec2& c : OrientedRect(t.before.position, 0.07, 0.05, t.before.angle).corners()) {
        min_x_before = std::min(min_x_before, c.x());
      }
    }
    EXPECT_GE(min_x_at, 0.5 - 1e-9) << is_box;
    EXPECT_LT(min_x_before, 0.5) << is_box;
  }
}

TEST(SimSimulator, RotatedBoxNearSquareCornerNotRemovedWhileOverlapping) {
  // A box straddling the corner region diagonally: all its corners could be
  // outside the square's edges' lines one at a time, but it still overlaps.
  Scenario s = basic({0.0, 0.0});
  s.territory = ConvexRegion::square({0.0, 0.0}, 1.0);
  s.objects = {box("b", {0.45, 0.45}, {0.2, 0.02}, -std::numbers::pi / 4)};
  Simulator sim(s);
  sim.step({0.0, 0.0});
  EXPECT_FALSE(sim.objects()[0].removed);
}

TEST(SimSimulator, TimeOutsideAccumulates) {
  Scenario s = basic({0.3, 0.0});
  Simulator sim(s);
  EXPECT_FALSE(sim.robot_outside());
  double first_out = -1.0;
  for (int i = 0; i < 180; ++i) {
    sim.step({0.3, 0.3});
    if (first_out < 0.0 && sim.robot_outside()) {
      first_out = sim.time();
      // Fully outside: the rear face is past the line.
      EXPECT_GE(sim.robot().pose.position.x() - 0.5 * s.robot.footprint.length, 0.5 - 1e-6);
    }
  }
  ASSERT_GT(first_out, 0.0);
  EXPECT_TRUE(sim.robot_outside());
  const double dt = sim.time_step();
  EXPECT_NEAR(sim.time_outside(), sim.time() - first_out + dt, 1e-9);
  EXPECT_NEAR(sim.longest_time_outside(), sim.time_outside(), 1e-9);
  // Back in: the first stretch lasts until the robot is partly inside again.
  run(sim, {-0.3, -0.3}, 3.0);
  EXPECT_FALSE(sim.robot_outside());
  const double total = sim.time_outside();
  EXPECT_GT(total, 2.0);
  EXPECT_NEAR(sim.longest_time_outside(), total, 1e-9);
  run(sim, {0.0, 0.0}, 1.0);
  EXPECT_NEAR(sim.time_outside(), total, 1e-9);
  // A second, shorter stretch adds to the total but not to the longest.
  run(sim, {0.3, 0.3}, 1.8);
  EXPECT_TRUE(sim.robot_outside());
  EXPECT_GT(sim.time_outside(), total + 0.3);
  EXPECT_NEAR(sim.longest_time_outside(), total, 1e-9);
}

Scenario busy() {
  Scenario s = basic({0.0, 0.0});
  s.objects = {can("a", {0.2, 0.0}), can("b", {0.25, 0.1}), can("c", {-0.2, -0.2}),
               box("d", {0.0, 0.3}, {0.07, 0.05}, 0.3), can("e", {0.3, -0.2})};
  return s;
}

std::vector<WheelCommand> random_commands(int n) {
  terraclean::scenario::Rng rng(42);
  std::vector<WheelCommand> commands;
  for (int i = 0; i < n; ++i) {
    commands.push_back({rng.uniform(-0.1, 0.5), rng.uniform(-0.1, 0.5)});
  }
  return commands;
}

TEST(SimSimulator, DeterministicBitForBit) {
  const Scenario s = busy();
  SimOptions options;
  options.seed = 7;
  options.odometry_noise = 0.05;
  Simulator a(s, options);
  Simulator b(s, options);
  for (const WheelCommand& c : random_commands(600)) {
    a.step(c);
    b.step(c);
  }
  EXPECT_GT(a.collisions(), 0u);
  EXPECT_EQ(a.state_vector(), b.state_vector());
  // A moved simulator goes on the same way.
  Simulator moved = std::move(b);
  for (const WheelCommand& c : random_commands(60)) {
    a.step(c);
    moved.step(c);
  }
  EXPECT_EQ(a.state_vector(), moved.state_vector());
}

TEST(SimSimulator, OdometrySeedChangesOdometryNotGroundTruth) {
  const Scenario s = busy();
  SimOptions o1;
  o1.seed = 1;
  o1.odometry_noise = 0.05;
  SimOptions o2 = o1;
  o2.seed = 2;
  Simulator a(s, o1);
  Simulator b(s, o2);
  for (const WheelCommand& c : random_commands(300)) {
    a.step(c);
    b.step(c);
  }
  EXPECT_NE(a.odometry().position, b.odometry().position);
  EXPECT_EQ(a.robot().pose.position, b.robot().pose.position);
  EXPECT_EQ(a.robot().pose.heading, b.robot().pose.heading);
  for (std::size_t i = 0; i < a.objects().size(); ++i) {
    EXPECT_EQ(a.objects()[i].position, b.objects()[i].position);
  }
  // With noise, odometry drifts away from the truth.
  EXPECT_GT((a.odometry().position - a.robot().pose.position).norm(), 1e-4);
}

TEST(SimSimulator, ExactOdometryMatchesGroundTruth) {
  Scenario s = basic({-0.3, -0.1});
  s.robot.pose.heading = 0.3;
  Simulator sim(s);
  run(sim, {0.25, 0.25}, 2.0);
  EXPECT_NEAR((sim.odometry().position - sim.robot().pose.position).norm(), 0.0, 1e-5);
  EXPECT_NEAR(sim.odometry().heading, sim.robot().pose.heading, 1e-6);
  // Along an arc too.
  run(sim, {-0.2, -0.1}, 2.0);
  EXPECT_NEAR((sim.odometry().position - sim.robot().pose.position).norm(), 0.0, 1e-4);
  EXPECT_NEAR(sim.odometry().heading, sim.robot().pose.heading, 1e-5);
}

TEST(SimSimulator, StateVectorLayout) {
  const Scenario s = busy();
  Simulator sim(s);
  const std::size_t bodies = 1 + s.objects.size();
  EXPECT_EQ(sim.state_vector().size(), 6 * bodies + 2 * s.objects.size() + 11);
  sim.step({0.1, 0.1});
  EXPECT_DOUBLE_EQ(sim.state_vector()[6 * bodies + 2 * s.objects.size() + 5], sim.time());
}

#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
TEST(SimSimulator, MemoryWellUnderOneMebibyte) {
  Scenario s = busy();
  const auto before = mallinfo2();
  auto sim = std::make_unique<Simulator>(s);
  run(*sim, {0.3, 0.3}, 1.0);
  const auto after = mallinfo2();
  const double used = static_cast<double>((after.uordblks + after.hblkhd) - (before.uordblks + before.hblkhd));
  RecordProperty("bytes", std::to_string(used));
  EXPECT_LT(used, 512.0 * 1024.0);
}
#endif

}  // namespace
