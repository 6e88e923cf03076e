// Robot-side command handling in simulated time: watchdog, sanitising,
// acceleration limits, parameters, telemetry, acknowledgements, signing.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "firmware_frames.hpp"
#include "simulated_robot.hpp"
#include "terraclean/firmware/motion_limits.hpp"
#include "terraclean/firmware/robot_core.hpp"

namespace {

using namespace terraclean::firmware;
using terraclean::test::Bytes;
using terraclean::test::encode;
using terraclean::test::feed;
using terraclean::test::instant_config;
using terraclean::test::SimulatedRobot;
using terraclean::test::zero;

TEST(RobotCore, DefaultsAreValid) {
  EXPECT_TRUE(is_valid(RobotConfig{}));
  RobotConfig bad;
  bad.wheel_base = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(is_valid(bad));
  bad = RobotConfig{};
  bad.watchdog_timeout_ms = 5;
  EXPECT_FALSE(is_valid(bad));
}

TEST(RobotCore, RejectsNanAndInfiniteSpeedsAndSaysSo) {
  SimulatedRobot sim(instant_config());
  sim.tick();
  sim.drive(0.1f, 0.1f);
  sim.tick();
  const std::uint8_t nan_seq = sim.drive(std::numeric_limits<float>::quiet_NaN(), 0.1f);
  const std::uint8_t inf_seq = sim.drive(0.1f, -std::numeric_limits<float>::infinity());
  sim.tick();
  EXPECT_EQ(sim.robot.target().left, 0.1f) << "a rejected command leaves the old one";
  ASSERT_EQ(sim.acks.size(), 2u);
  EXPECT_EQ(sim.acks[0].sequence, nan_seq);
  EXPECT_EQ(sim.acks[0].message_id, static_cast<std::uint8_t>(MessageId::kWheelSpeed));
  EXPECT_EQ(sim.acks[0].result, static_cast<std::uint8_t>(AckResult::kRejected));
  EXPECT_EQ(sim.acks[1].sequence, inf_seq);
  // Nor do they feed the watchdog: the accepted command still times out.
  sim.run_until(sim.now_ms + 200);
  EXPECT_TRUE(zero(sim.robot.target()));
}

TEST(RobotCore, ClampsOverFastCommandsKeepingTheirCurvature) {
  SimulatedRobot sim(instant_config());
  sim.tick();
  sim.drive(0.7f, -0.35f);  // limit 0.35 m/s
  sim.tick();
  EXPECT_FLOAT_EQ(sim.robot.target().left, 0.35f);
  EXPECT_FLOAT_EQ(sim.robot.target().right, -0.175f);
  EXPECT_TRUE(sim.robot.status() & status::kClamped);
  EXPECT_TRUE(sim.acks.empty()) << "accepted wheel commands are not acknowledged";
  ASSERT_FALSE(sim.telemetries.empty());
  sim.drive(0.1f, 0.1f);
  sim.tick();
  EXPECT_FALSE(sim.robot.status() & status::kClamped);
}

TEST(RobotCore, AccelerationLimitBoundsEveryChangeIncludingTheWatchdogStop) {
  RobotConfig config;
  config.max_acceleration = 1.0f;  // 0.01 m/s per 10 ms tick
  SimulatedRobot sim(config);
  sim.tick();
  WheelSpeeds previous = sim.robot.output();
  float peak = 0.0f;
  bool reached_zero_after_peak = false;
  for (int i = 0; i < 120; ++i) {
    if (i < 30 && i % 10 == 0) {
      sim.drive(0.3f, 0.15f);
    }
    const WheelSpeeds out = sim.tick();
    EXPECT_LE(std::fabs(out.left - previous.left), 0.01f + 1e-6f) << "tick " << i;
    EXPECT_LE(std::fabs(out.right - previous.right), 0.01f + 1e-6f) << "tick " << i;
    peak = std::fmax(peak, out.left);
    if (peak > 0.2f && zero(out)) {
      reached_zero_after_peak = true;
    }
    previous = out;
  }
  EXPECT_GT(peak, 0.2f);
  EXPECT_TRUE(reached_zero_after_peak) << "the watchdog stop ramps down to zero";
}

TEST(RobotCore, AccelerationLimitScalesBothWheelsTogether) {
  const WheelSpeeds next = limit_acceleration({0.0f, 0.0f}, {0.2f, 0.1f}, 1.0f, 0.01f);
  EXPECT_FLOAT_EQ(next.left, 0.01f);
  EXPECT_FLOAT_EQ(next.right, 0.005f);
  const WheelSpeeds reached = limit_acceleration({0.095f, 0.0f}, {0.1f, 0.0f}, 1.0f, 0.01f);
  EXPECT_EQ(reached.left, 0.1f);
}

TEST(RobotCore, StopRampsDownAndIsAcknowledged) {
  RobotConfig config;
  config.max_acceleration = 2.0f;
  SimulatedRobot sim(config);
  sim.tick();
  for (int i = 0; i < 10; ++i) {
    sim.drive(0.2f, 0.2f);
    sim.tick();
  }
  const std::uint8_t seq = sim.send(StopCommand{});
  EXPECT_TRUE(zero(sim.robot.target()));
  const WheelSpeeds first = sim.tick();
  EXPECT_NEAR(first.left, 0.2f - 0.02f, 1e-6f);
  sim.run_until(sim.now_ms + 100);
  EXPECT_TRUE(zero(sim.robot.output()));
  ASSERT_EQ(sim.acks.size(), 1u);
  EXPECT_EQ(sim.acks[0].message_id, static_cast<std::uint8_t>(MessageId::kStop));
  EXPECT_EQ(sim.acks[0].sequence, seq);
  EXPECT_EQ(sim.acks[0].result, static_cast<std::uint8_t>(AckResult::kAccepted));
  EXPECT_TRUE(sim.robot.status() & status::kStopped);
}

TEST(RobotCore, ParamSetChangesLimitsWithinTheCeilings) {
  SimulatedRobot sim(instant_config());
  sim.tick();
  sim.drive(0.3f, 0.3f);
  ParamSet params;
  params.max_wheel_speed = 0.2f;
  params.max_acceleration = 0.5f;
  params.watchdog_timeout_ms = 400;
  sim.send(params);
  sim.tick();
  EXPECT_EQ(sim.robot.limits().max_wheel_speed, 0.2f);
  EXPECT_EQ(sim.robot.limits().max_acceleration, 0.5f);
  EXPECT_EQ(sim.robot.limits().watchdog_timeout_ms, 400);
  EXPECT_FLOAT_EQ(sim.robot.target().left, 0.2f) << "the running command obeys the new limit";
  ASSERT_EQ(sim.acks.size(), 1u);
  EXPECT_EQ(sim.acks[0].result, static_cast<std::uint8_t>(AckResult::kAccepted));

  params.max_wheel_speed = 5.0f;  // above the configured 0.35 m/s ceiling
  params.watchdog_timeout_ms = 1;
  sim.send(params);
  sim.tick();
  EXPECT_EQ(sim.robot.limits().max_wheel_speed, 0.35f);
  EXPECT_EQ(sim.robot.limits().watchdog_timeout_ms, kMinWatchdogTimeoutMs);
  EXPECT_EQ(sim.acks.back().result, static_cast<std::uint8_t>(AckResult::kClamped));

  params.max_acceleration = 1e-6f;  // would make the watchdog stop last forever
  sim.send(params);
  sim.tick();
  EXPECT_EQ(sim.robot.limits().max_acceleration, kMinAcceleration);
  EXPECT_EQ(sim.acks.back().result, static_cast<std::uint8_t>(AckResult::kClamped));
  params.max_acceleration = 0.5f;
  sim.send(params);
  sim.acks.clear();

  params.max_acceleration = std::numeric_limits<float>::quiet_NaN();
  sim.send(params);
  params.max_acceleration = 1.0f;
  params.max_wheel_speed = -1.0f;
  sim.send(params);
  sim.tick();
  EXPECT_EQ(sim.robot.limits().max_acceleration, 0.5f) << "rejected: all or nothing";
  EXPECT_EQ(sim.robot.limits().max_wheel_speed, 0.35f);
  ASSERT_EQ(sim.acks.size(), 3u);
  EXPECT_EQ(sim.acks[1].result, static_cast<std::uint8_t>(AckResult::kRejected));
  EXPECT_EQ(sim.acks[2].result, static_cast<std::uint8_t>(AckResult::kRejected));
}

TEST(RobotCore, TelemetryCarriesOdometryStatusAndTheLastCommand) {
  RobotConfig config = instant_config();
  config.ticks_per_metre = 1000.0f;
  config.telemetry_period_ms = 50;
  SimulatedRobot sim(config);
  sim.tick();
  const std::uint8_t seq = sim.drive(0.1f, 0.1f);
  for (int i = 0; i < 10; ++i) {
    sim.sensors.left_ticks += 1;  // 1 mm per tick, both wheels
    sim.sensors.right_ticks += 1;
    sim.sensors.battery_mv = 7400;
    sim.tick();
  }
  ASSERT_EQ(sim.telemetries.size(), 3u);  // at 1010, 1060, 1110 ms
  const Telemetry& last = sim.telemetries.back();
  EXPECT_EQ(last.time_ms, 1110u);
  EXPECT_EQ(last.left_ticks, 10);
  EXPECT_NEAR(last.x, 0.010f, 1e-6f);
  EXPECT_NEAR(last.y, 0.0f, 1e-6f);
  EXPECT_EQ(last.battery_mv, 7400);
  EXPECT_EQ(last.last_command_seq, seq);
  EXPECT_FLOAT_EQ(last.left_speed, 0.1f);
  EXPECT_EQ(last.rx_errors, 0);
  EXPECT_EQ(sim.pc_decoder.counters().sequence_lost, 0u);
}

TEST(RobotCore, SignedLinkRefusesUnsignedAndForeignCommands) {
  SigningKey key;
  for (std::size_t i = 0; i < kSigningKeySize; ++i) {
    key.bytes[i] = static_cast<std::uint8_t>(0xA0 + i);
  }
  SimulatedRobot sim(instant_config());
  sim.robot.enable_signing(key, 3);
  sim.pc_decoder.signing().enable(key);
  sim.tick();
  sim.drive(0.2f, 0.2f);  // unsigned
  sim.tick();
  EXPECT_TRUE(zero(sim.robot.target()));
  EXPECT_EQ(sim.robot.counters().unsigned_refused, 1u);

  sim.pc.enable_signing(key, 0);
  sim.pc_clock = 1000000;
  WheelSpeedCommand command;
  command.left = 0.2f;
  command.right = 0.2f;
  const Bytes signed_frame = encode(sim.pc, command, sim.pc_clock);
  sim.deliver(signed_frame);
  sim.tick();
  EXPECT_EQ(sim.robot.target().left, 0.2f);
  // A replay of that frame after the watchdog tripped does not restart it.
  sim.run_until(sim.now_ms + 250);
  EXPECT_TRUE(zero(sim.robot.target()));
  sim.deliver(signed_frame);
  sim.tick();
  EXPECT_TRUE(zero(sim.robot.target()));
  EXPECT_EQ(sim.robot.counters().replayed, 1u);
  // The robot's own frames are signed and pass the PC's check.
  EXPECT_TRUE(sim.robot.status() & status::kSigning);
  EXPECT_GT(sim.pc_decoder.counters().frames_ok, 0u);
  EXPECT_EQ(sim.pc_decoder.counters().rejected(), 0u);
}


TEST(RobotCore, TransmitByBytesThenByFrames) {
  RobotConfig config;
  RobotCore robot(config);
  RobotSensors sensors;
  robot.tick(10, sensors);
  robot.tick(60, sensors);  // two telemetry frames queued
  std::uint8_t byte = 0;
  Bytes bytes;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(robot.next_tx_byte(byte));
    bytes.push_back(byte);
  }
  std::uint8_t frame[kMaxFrameSize];
  const std::size_t rest = robot.next_tx_frame(frame, sizeof frame);
  EXPECT_EQ(rest + 5, frame_size(Telemetry::kPayloadSize, false)) << "the rest of the begun frame";
  bytes.insert(bytes.end(), frame, frame + rest);
  EXPECT_EQ(robot.next_tx_frame(frame, 10), 0u) << "too small a buffer takes nothing";
  const std::size_t second = robot.next_tx_frame(frame, sizeof frame);
  EXPECT_EQ(second, frame_size(Telemetry::kPayloadSize, false));
  bytes.insert(bytes.end(), frame, frame + second);
  EXPECT_EQ(robot.next_tx_frame(frame, sizeof frame), 0u);
  EXPECT_FALSE(robot.next_tx_byte(byte));
  FrameDecoder decoder;
  EXPECT_EQ(feed(decoder, bytes), (std::vector<DecodeStatus>{DecodeStatus::kFrame, DecodeStatus::kFrame}));
}

TEST(RobotCore, FullTransmitQueueDropsWholeFramesAndFlagsIt) {
  RobotConfig config;
  config.telemetry_period_ms = 10;
  RobotCore robot(config);
  RobotSensors sensors;
  for (std::uint32_t t = 10; t <= 200; t += 10) {
    robot.tick(t, sensors);
  }
  EXPECT_GT(robot.tx_dropped(), 0u);
  EXPECT_TRUE(robot.status() & status::kTxOverflow);
  Bytes bytes;
  std::uint8_t byte = 0;
  while (robot.next_tx_byte(byte)) {
    bytes.push_back(byte);
  }
  FrameDecoder decoder;
  feed(decoder, bytes);
  EXPECT_EQ(decoder.counters().frames_ok, kTransmitQueueSize / frame_size(Telemetry::kPayloadSize, false));
  EXPECT_EQ(decoder.counters().rejected(), 0u);
}

}  // namespace
