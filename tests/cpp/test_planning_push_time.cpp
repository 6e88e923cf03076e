// The push time model: turns cost nothing up to turn_free and the same in
// either sense, driving costs more for longer and more bent paths, and a
// relocation costs its stop on top of the same push. Times in seconds,
// lengths in metres, angles in radians.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "random_source.hpp"
#include "terraclean/planning/push_time.hpp"

namespace terraclean::planning {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PushTime, TurnTimeIsSymmetricAndFreeForSmallTurns) {
  const PushTimeModel model;
  test::RandomSource random(51);
  for (int k = 0; k < 500; ++k) {
    const double angle = random.uniform(-kPi, kPi);
    EXPECT_DOUBLE_EQ(turn_time(model, angle), turn_time(model, -angle)) << angle;
    EXPECT_NEAR(turn_time(model, angle + 2.0 * kPi), turn_time(model, angle), 1e-9) << "a whole turn more";
    EXPECT_GE(turn_time(model, angle), 0.0);
    if (std::abs(angle) <= model.turn_free) {
      EXPECT_EQ(turn_time(model, angle), 0.0) << angle;
    } else {
      EXPECT_GT(turn_time(model, angle), model.turn_settle) << angle;
    }
  }
  EXPECT_EQ(turn_time(model, 0.0), 0.0);
  EXPECT_EQ(turn_time(model, model.turn_free), 0.0);
  EXPECT_EQ(turn_time(model, -model.turn_free), 0.0);
  EXPECT_GT(turn_time(model, model.turn_free + 1e-6), 0.0);
  // Larger turns take longer, up to half a turn.
  EXPECT_LT(turn_time(model, 0.5), turn_time(model, 1.0));
  EXPECT_LT(turn_time(model, 1.0), turn_time(model, kPi));
  EXPECT_NEAR(turn_time(model, 1.5 * kPi), turn_time(model, 0.5 * kPi), 1e-12) << "the short way round";
}

TEST(PushTime, DriveTimeGrowsWithLengthAndTurns) {
  const PushTimeModel model;
  // Straight along the heading: longer takes longer.
  double previous = 0.0;
  for (const double length : {0.05, 0.1, 0.3, 1.0, 3.0}) {
    const std::vector<Vec2> path{{0.0, 0.0}, {length, 0.0}};
    const double time = drive_time(model, 0.0, path, 0.0);
    EXPECT_GT(time, previous) << length;
    EXPECT_GE(time, length / model.drive_speed);
    previous = time;
  }
  // The same length with a bend takes longer; a sharper bend longer still.
  const std::vector<Vec2> straight{{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.0}};
  const std::vector<Vec2> bent{{0.0, 0.0}, {0.5, 0.0}, {0.5, 0.5}};
  const std::vector<Vec2> back{{0.0, 0.0}, {0.5, 0.0}, {0.0, 0.0}};
  const double straight_time = drive_time(model, 0.0, straight, 0.0);
  const double bent_time = drive_time(model, 0.0, bent, kPi / 2);
  EXPECT_GT(bent_time, straight_time);
  EXPECT_GT(drive_time(model, 0.0, back, kPi), bent_time);
  // Starting or ending off the path's heading adds the turn.
  EXPECT_NEAR(drive_time(model, 1.0, straight, 0.0) - straight_time, turn_time(model, 1.0), 1e-12);
  EXPECT_NEAR(drive_time(model, 0.0, straight, -2.0) - straight_time, turn_time(model, 2.0), 1e-12);
  // More bends of the same length: more time.
  const std::vector<Vec2> zigzag{{0.0, 0.0}, {0.25, 0.25}, {0.5, 0.0}, {0.75, 0.25}, {1.0, 0.0}};
  EXPECT_GT(drive_time(model, 0.0, zigzag, 0.0),
            drive_time(model, 0.0, std::vector<Vec2>{{0.0, 0.0}, {0.5, 0.5}, {1.0, 0.0}}, 0.0));
}

TEST(PushTime, StandingStillCostsOnlyTheTurn) {
  const PushTimeModel model;
  const std::vector<Vec2> here{{0.2, 0.3}};
  EXPECT_EQ(drive_time(model, 0.0, here, 0.0), 0.0);
  EXPECT_EQ(drive_time(model, 0.0, {}, 0.0), 0.0);
  EXPECT_NEAR(drive_time(model, 0.0, here, 2.0), turn_time(model, 2.0), 1e-15);
  const std::vector<Vec2> twice{{0.2, 0.3}, {0.2, 0.3}};
  EXPECT_NEAR(drive_time(model, 0.0, twice, 2.0), turn_time(model, 2.0), 1e-15) << "no length, no arrival";
}

TEST(PushTime, StraightDriveTimeIsTheTwoPointPath) {
  const PushTimeModel model;
  test::RandomSource random(52);
  for (int k = 0; k < 100; ++k) {
    const Vec2 from = random.in_box(-1.0, 1.0);
    const Vec2 to = random.in_box(-1.0, 1.0);
    const double heading = random.uniform(-kPi, kPi);
    const double final_heading = random.uniform(-kPi, kPi);
    const std::vector<Vec2> line{from, to};
    EXPECT_DOUBLE_EQ(straight_drive_time(model, heading, from, to, final_heading),
                     drive_time(model, heading, line, final_heading));
  }
}

TEST(PushTime, RelocationAddsItsStop) {
  const PushTimeModel model;
  Push push;
  push.direction = 0.3;
  const Vec2 u = geometry::unit_vector(push.direction);
  push.start = {0.1, -0.2};
  push.object_final = push.start + u * 0.5;
  push.kind = PushKind::out;
  const double out = push_time(model, push, 0.035, 0.075);
  push.kind = PushKind::group;
  EXPECT_DOUBLE_EQ(push_time(model, push, 0.035, 0.075), out);
  push.kind = PushKind::relocate;
  EXPECT_NEAR(push_time(model, push, 0.035, 0.075) - out, model.relocate_stop, 1e-12);
  PushTimeModel slow_stop = model;
  slow_stop.relocate_stop = 2.0;
  EXPECT_NEAR(push_time(slow_stop, push, 0.035, 0.075) - out, 2.0, 1e-12);
}

TEST(PushTime, LongerPushesTakeLonger) {
  const PushTimeModel model;
  Push push;
  push.direction = -2.0;
  const Vec2 u = geometry::unit_vector(push.direction);
  push.start = {0.0, 0.0};
  double previous = 0.0;
  for (const double reach : {0.2, 0.3, 0.6, 1.0}) {
    push.object_final = push.start + u * reach;
    const double time = push_time(model, push, 0.035, 0.075);
    EXPECT_GT(time, previous) << reach;
    EXPECT_GE(time, model.back_off_time);
    previous = time;
  }
  // The robot's centre drives (reach - r - nose) at push speed.
  push.object_final = push.start + u * 0.61;
  EXPECT_NEAR(push_time(model, push, 0.035, 0.075), 0.5 / model.push_speed + model.back_off_time, 1e-12);
}

}  // namespace
}  // namespace terraclean::planning
