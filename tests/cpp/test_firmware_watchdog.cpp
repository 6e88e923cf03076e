// The robot's wheel watchdog in simulated time: it zeroes the target within
// timeout + one control tick of the last valid command, whatever else
// arrives on the link.

#include <gtest/gtest.h>

#include "firmware_frames.hpp"
#include "simulated_robot.hpp"

namespace {

using namespace terraclean::firmware;
using terraclean::test::Bytes;
using terraclean::test::encode;
using terraclean::test::instant_config;
using terraclean::test::SimulatedRobot;
using terraclean::test::zero;

TEST(RobotCore, WatchdogZeroesTheTargetWithinTimeoutPlusOneTick) {
  // Commands arriving at every phase of the 10 ms control period.
  for (std::uint32_t phase = 0; phase < 10; ++phase) {
    SimulatedRobot sim(instant_config());
    sim.run_until(1100);
    sim.robot.tick(1100 + phase, sim.sensors);  // a tick just before arrival
    sim.now_ms = 1100 + phase;
    const std::uint32_t arrival = sim.now_ms;
    sim.drive(0.2f, 0.2f);
    std::uint32_t zeroed_at = 0;
    for (int i = 0; i < 100 && zeroed_at == 0; ++i) {
      sim.tick();
      if (zero(sim.robot.target())) {
        zeroed_at = sim.now_ms;
      } else {
        EXPECT_EQ(sim.robot.output().left, 0.2f);
      }
    }
    ASSERT_NE(zeroed_at, 0u);
    EXPECT_GE(zeroed_at, arrival + 200 - 10) << "phase " << phase;
    EXPECT_LE(zeroed_at, arrival + 200 + 10) << "phase " << phase;
    EXPECT_TRUE(sim.robot.status() & status::kWatchdogStop);
  }
}


TEST(RobotCore, WatchdogFiresWhenTheLinkIsCut) {
  SimulatedRobot sim;  // default limits: 1.5 m/s^2
  sim.tick();
  for (int i = 0; i < 50; ++i) {  // 0.5 s of regular commands
    sim.drive(0.3f, 0.3f);
    sim.tick();
    sim.tick();
  }
  EXPECT_FLOAT_EQ(sim.robot.output().left, 0.3f);
  const std::uint32_t cut = sim.now_ms;  // the last command came before this tick
  sim.run_until(cut + 200 + 10);
  EXPECT_TRUE(zero(sim.robot.target()));
  // Then the wheels ramp down at the acceleration limit: 0.3 / 1.5 = 0.2 s.
  sim.run_until(cut + 200 + 10 + 200 + 10);
  EXPECT_TRUE(zero(sim.robot.output()));
}


TEST(RobotCore, FloodOfBadCrcFramesDoesNotFeedTheWatchdog) {
  SimulatedRobot sim(instant_config());
  sim.tick();
  sim.drive(0.2f, 0.1f);
  const std::uint32_t arrival = sim.now_ms;
  std::uint32_t zeroed_at = 0;
  for (int i = 0; i < 40 && zeroed_at == 0; ++i) {
    // Ten corrupt copies of a valid command per tick.
    for (int k = 0; k < 10; ++k) {
      WheelSpeedCommand command;
      command.left = 0.2f;
      command.right = 0.1f;
      Bytes frame = encode(sim.pc, command);
      frame[frame.size() - 1] ^= 0x5A;
      sim.deliver(frame);
    }
    sim.tick();
    if (zero(sim.robot.target())) {
      zeroed_at = sim.now_ms;
    }
  }
  EXPECT_LE(zeroed_at, arrival + 200 + 10);
  EXPECT_GE(zeroed_at, arrival + 190);
  EXPECT_GE(sim.robot.counters().bad_crc, 190u);
}


TEST(RobotCore, HeartbeatsDoNotFeedTheWatchdog) {
  SimulatedRobot sim(instant_config());
  sim.tick();
  sim.drive(0.2f, 0.2f);
  const std::uint32_t arrival = sim.now_ms;
  while (sim.now_ms < arrival + 210) {
    sim.send(Heartbeat{});
    sim.tick();
  }
  EXPECT_TRUE(zero(sim.robot.target()));
  EXPECT_TRUE(sim.robot.status() & status::kHostAlive);
}


TEST(RobotCore, RegularCommandsKeepTheWheelsTurning) {
  SimulatedRobot sim(instant_config());
  sim.tick();
  for (int i = 0; i < 100; ++i) {
    sim.drive(0.2f, 0.2f);
    for (int k = 0; k < 15; ++k) {  // a command every 150 ms
      sim.tick();
      ASSERT_FALSE(zero(sim.robot.target())) << "at " << sim.now_ms;
    }
  }
}


TEST(RobotCore, DurationEndsACommandEarly) {
  SimulatedRobot sim(instant_config());
  sim.tick();
  sim.drive(0.2f, 0.2f, 50);
  const std::uint32_t arrival = sim.now_ms;
  sim.run_until(arrival + 40);
  EXPECT_FALSE(zero(sim.robot.target()));
  sim.run_until(arrival + 50);
  EXPECT_TRUE(zero(sim.robot.target()));
  EXPECT_TRUE(sim.robot.status() & status::kDurationElapsed);
  EXPECT_FALSE(sim.robot.status() & status::kWatchdogStop);
}


TEST(RobotCore, LongerWatchdogFromParamSet) {
  SimulatedRobot sim(instant_config());
  sim.tick();
  ParamSet params;
  params.max_wheel_speed = 0.35f;
  params.max_acceleration = 1000.0f;
  params.watchdog_timeout_ms = 500;
  sim.send(params);
  sim.drive(0.1f, 0.1f);
  const std::uint32_t arrival = sim.now_ms;
  sim.run_until(arrival + 480);
  EXPECT_FALSE(zero(sim.robot.target()));
  sim.run_until(arrival + 510);
  EXPECT_TRUE(zero(sim.robot.target()));
}


}  // namespace
