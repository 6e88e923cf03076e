#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "terraclean/control/push_controller.hpp"
#include "unicycle.hpp"

namespace terraclean::control {
namespace {

Vec2 left_normal(const Vec2& u) { return {-u.y(), u.x()}; }

/// A disc object that is carried along once the bumper reaches it: when the
/// bumper's front face has moved into it, it is moved along the robot's
/// heading until it touches the front face again (a frictionless flat
/// bumper). A sticky object instead keeps its place on the bumper, as with
/// high friction, and turns with the robot.
struct CarriedObject {
  Vec2 position{0.0, 0.0};
  double radius = 0.0;
  bool sticky = false;

  void follow(const scenario::Pose& pose, const scenario::Robot& robot) {
    const Vec2 heading = geometry::unit_vector(pose.heading);
    const Vec2 rel = position - pose.position;
    const double front = 0.5 * robot.footprint.length;
    const double penetration = front + radius - rel.dot(heading);
    const double lateral = rel.dot(left_normal(heading));
    if (penetration <= 0.0 || rel.dot(heading) <= 0.0 || std::abs(lateral) >= 0.5 * robot.footprint.width)
      return;
    if (sticky) {
      in_contact_ = true;
      lateral_ = lateral;
    }
    if (in_contact_)
      position = pose.position + (front + radius) * heading + lateral_ * left_normal(heading);
    else
      position += penetration * heading;
  }

 private:
  bool in_contact_ = false;
  double lateral_ = 0.0;
};

struct PushCase {
  double axis_angle;
  double robot_offset;    // lateral offset of the robot from the axis at the start [m]
  double heading_error;   // heading error at the start [rad]
  double object_offset;   // lateral offset of the object from the axis [m]
  bool sticky = false;    // the object keeps its place on the bumper
};

struct PushSetup {
  ControllerConfig config;
  scenario::Robot robot;
  PushTask task;
  CarriedObject object;
};

PushSetup make_setup(const PushCase& c) {
  PushSetup s;
  const Vec2 u = geometry::unit_vector(c.axis_angle);
  const Vec2 n = left_normal(u);
  const Vec2 centre(0.1, -0.05);
  const double radius = 0.035;
  s.task = {centre, u, radius, 0.3};
  // The start place S = c - u (r + R_MR) (docs/model.md, Definition 6).
  s.robot.pose = {centre - (radius + s.robot.maneuver_radius) * u + c.robot_offset * n,
                  c.axis_angle + c.heading_error};
  s.object.position = centre + c.object_offset * n;
  s.object.radius = radius;
  s.object.sticky = c.sticky;
  return s;
}

class PushCompletes : public ::testing::TestWithParam<PushCase> {};

TEST_P(PushCompletes, ObjectStaysCentredAndPushEnds) {
  PushSetup s = make_setup(GetParam());
  const Vec2& u = s.task.direction;
  const Vec2 n = left_normal(u);
  test::Unicycle sim(s.robot);
  PushController push(s.config, s.robot);
  push.start(s.task);
  ASSERT_EQ(push.phase(), PushPhase::pushing);

  double t = 0.0;
  double worst_lateral = 0.0;
  bool backed_off = false;
  while (!push.finished() && t < 10.0) {
    const WheelSpeeds w = push.update(sim.pose(), s.object.position);
    if (push.phase() == PushPhase::pushing) {
      const Vec2 heading = geometry::unit_vector(sim.pose().heading);
      worst_lateral = std::max(worst_lateral,
                               std::abs((s.object.position - sim.pose().position).dot(left_normal(heading))));
    } else if (push.phase() == PushPhase::backing_off) {
      backed_off = true;
      EXPECT_LT(w.left, 0.0);
      EXPECT_DOUBLE_EQ(w.left, w.right);
    }
    sim.step(w);
    s.object.follow(sim.pose(), s.robot);
    t += test::Unicycle::dt;
  }
  ASSERT_EQ(push.phase(), PushPhase::done) << "after " << t << " s";
  EXPECT_TRUE(backed_off);
  EXPECT_LT(worst_lateral, s.config.lateral_limit);

  // The object went the whole way, and ends near the axis.
  const Vec2 object_from_origin = s.object.position - s.task.axis_origin;
  const double front = 0.5 * s.robot.footprint.length;
  EXPECT_GE(object_from_origin.dot(u), s.task.push_until + front + s.task.object_radius - 0.005);
  EXPECT_LT(std::abs(object_from_origin.dot(n)), 0.005);
  // The robot has backed off: its bumper is at least back_off_distance short of
  // the object.
  const Vec2 heading = geometry::unit_vector(sim.pose().heading);
  const double gap = (s.object.position - sim.pose().position).dot(heading) - front - s.task.object_radius;
  EXPECT_GE(gap, s.config.back_off_distance - 1e-3);
  // Done stays done, with zero speeds.
  const WheelSpeeds w = push.update(sim.pose(), s.object.position);
  EXPECT_EQ(w.left, 0.0);
  EXPECT_EQ(w.right, 0.0);
  EXPECT_EQ(push.phase(), PushPhase::done);
}

INSTANTIATE_TEST_SUITE_P(Cases, PushCompletes,
                         ::testing::Values(PushCase{0.0, 0.0, 0.0, 0.0},
                                           PushCase{1.0, 0.0, 0.0, 0.0},
                                           PushCase{-2.5, 0.0, 0.0, 0.0},
                                           PushCase{std::numbers::pi, 0.0, 0.0, 0.0},
                                           PushCase{0.5, 0.01, 0.0, 0.0},
                                           PushCase{0.5, -0.01, 0.05, 0.0},
                                           PushCase{-1.2, 0.0, -0.08, 0.0},
                                           PushCase{2.0, 0.0, 0.0, 0.012},
                                           PushCase{2.0, 0.008, 0.05, -0.01},
                                           PushCase{0.3, 0.0, 0.0, 0.012, true},
                                           PushCase{-0.3, 0.008, -0.05, -0.01, true}));

enum class Mishap { sideways, ahead, absent };

class PushLoses : public ::testing::TestWithParam<Mishap> {};

TEST_P(PushLoses, ReportsLostAfterBackingOff) {
  PushSetup s = make_setup({0.7, 0.0, 0.0, 0.0});
  const Vec2& u = s.task.direction;
  const Vec2 n = left_normal(u);
  if (GetParam() == Mishap::absent) s.object.position += 0.3 * u;  // never where expected
  test::Unicycle sim(s.robot);
  PushController push(s.config, s.robot);
  push.start(s.task);

  double t = 0.0;
  bool teleported = false;
  bool backed_off = false;
  double progress_when_lost = 0.0;
  Vec2 back_off_start(0.0, 0.0);
  while (!push.finished() && t < 10.0) {
    const double progress = (sim.pose().position - s.task.axis_origin).dot(u);
    if (!teleported && progress > 0.1 && GetParam() != Mishap::absent) {
      teleported = true;
      s.object.position += (GetParam() == Mishap::sideways ? 0.1 * n : 0.1 * u);
    }
    const WheelSpeeds w = push.update(sim.pose(), s.object.position);
    if (push.phase() == PushPhase::backing_off && !backed_off) {
      backed_off = true;
      progress_when_lost = progress;
      back_off_start = sim.pose().position;
    }
    sim.step(w);
    if (!teleported || GetParam() != Mishap::sideways) s.object.follow(sim.pose(), s.robot);
    t += test::Unicycle::dt;
  }
  ASSERT_EQ(push.phase(), PushPhase::lost) << "after " << t << " s";
  EXPECT_TRUE(backed_off);
  // Lost soon after the mishap, well before the push's end.
  EXPECT_LT(progress_when_lost, GetParam() == Mishap::absent ? 0.1 : 0.16);
  // Backed off straight by back_off_distance.
  const Vec2 heading = geometry::unit_vector(sim.pose().heading);
  EXPECT_GE((back_off_start - sim.pose().position).dot(heading), s.config.back_off_distance - 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Mishaps, PushLoses,
                         ::testing::Values(Mishap::sideways, Mishap::ahead, Mishap::absent));

TEST(PushController, IdleUntilStarted) {
  const ControllerConfig config;
  const scenario::Robot robot;
  PushController push(config, robot);
  EXPECT_TRUE(push.finished());
  const WheelSpeeds w = push.update({{0.0, 0.0}, 0.0}, {0.1, 0.0});
  EXPECT_EQ(w.left, 0.0);
  EXPECT_EQ(w.right, 0.0);
}

TEST(PushController, InitialGapIsNotLost) {
  // At the start place the bumper is R_MR - length/2 short of the object,
  // more than contact_limit: that must not count as lost.
  const ControllerConfig config;
  const scenario::Robot robot;
  ASSERT_GT(robot.maneuver_radius - 0.5 * robot.footprint.length, config.contact_limit);
  PushController push(config, robot);
  const double r = 0.035;
  push.start({{0.0, 0.0}, {1.0, 0.0}, r, 0.3});
  for (int i = 0; i < 10; ++i) {
    const double x = -(r + robot.maneuver_radius) + 0.002 * i;
    const WheelSpeeds w = push.update({{x, 0.0}, 0.0}, {0.0, 0.0});
    EXPECT_EQ(push.phase(), PushPhase::pushing);
    EXPECT_GT(w.left, 0.0);
  }
}

}  // namespace
}  // namespace terraclean::control
