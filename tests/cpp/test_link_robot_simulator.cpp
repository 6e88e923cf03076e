// The robot-sim loop in simulated time: the firmware's RobotCore driving the
// Box2D robot. Its watchdog must zero the wheels within timeout + one tick
// of the last valid command, whether the link goes quiet or keeps
// delivering corrupt frames, which it must count, every one.

#include <gtest/gtest.h>

#include <cmath>

#include "firmware_frames.hpp"
#include "terraclean/firmware/frame_writer.hpp"
#include "terraclean/link/robot_simulator.hpp"
#include "terraclean/scenario/json.hpp"

namespace {

using namespace terraclean;
using test::Bytes;

scenario::Scenario kegelring() { return scenario::load_scenario("kegelring"); }

/// The PC's end in simulated time: encodes commands for the robot.
struct Pc {
  firmware::FrameWriter writer{255};
  Bytes wheel_speeds(float left, float right) {
    firmware::WheelSpeedCommand command;
    command.left = left;
    command.right = right;
    return test::encode(writer, command);
  }
  /// A WHEEL_SPEED with one byte of its payload or checksum flipped.
  Bytes corrupt_wheel_speeds(test::TestRandom& random) {
    Bytes frame = wheel_speeds(0.3f, 0.3f);
    const std::size_t at = firmware::offset::kPayload + random.next() % (frame.size() - firmware::offset::kPayload);
    frame[at] = static_cast<std::uint8_t>(frame[at] ^ (1u + random.next() % 255u));
    return frame;
  }
};

void send(link::RobotSimulator& robot, const Bytes& frame) { robot.receive(std::span<const std::uint8_t>(frame)); }

/// Steps with a valid command every step for `seconds` of simulated time.
void drive_for(link::RobotSimulator& robot, Pc& pc, double seconds, float left, float right) {
  const double until = robot.time() + seconds;
  while (robot.time() < until) {
    send(robot, pc.wheel_speeds(left, right));
    robot.step();
  }
}

/// Steps until `until` [s], calling `each_step` before every step, and
/// returns the simulated time of the first tick whose target was zero.
template <class EachStep>
double first_zero_target(link::RobotSimulator& robot, double until, EachStep each_step) {
  double zero_at = -1.0;
  while (robot.time() < until) {
    each_step();
    const double tick = robot.time();
    robot.step();
    if (zero_at < 0.0 && robot.core().target().left == 0.0f && robot.core().target().right == 0.0f) {
      zero_at = tick;
    }
  }
  return zero_at;
}

TEST(RobotSimulator, DrivesTheSimulatedRobotAndReportsOdometry) {
  link::RobotSimulator robot(kegelring());
  Pc pc;
  const scenario::Pose start = robot.simulator().robot().pose;
  drive_for(robot, pc, 1.0, 0.2f, 0.2f);
  const scenario::Pose pose = robot.simulator().robot().pose;
  const double travelled = (pose.position - start.position).norm();
  EXPECT_GT(travelled, 0.15);  // 0.2 m/s for 1 s, less the ramp-up
  EXPECT_LT(travelled, 0.21);
  // Odometry from the integrated encoder counts follows the truth.
  EXPECT_NEAR(robot.core().pose().x, pose.position.x() - start.position.x(), 0.005);
  EXPECT_NEAR(robot.core().pose().y, pose.position.y() - start.position.y(), 0.005);
  EXPECT_NEAR(robot.sensors().left_ticks / 4000.0, travelled, 0.01);
  EXPECT_EQ(robot.wheel_commands(), 60u);
  ASSERT_TRUE(robot.last_command().has_value());
  EXPECT_GE(robot.last_command()->applied, robot.last_command()->received);
}

TEST(RobotSimulator, SendsTelemetryEveryFiftyMilliseconds) {
  link::RobotSimulator robot(kegelring());
  std::size_t telemetry = 0;
  std::uint8_t frame[firmware::kMaxFrameSize];
  for (int i = 0; i < 60; ++i) {  // 1 s
    robot.step();
    while (const std::size_t size = robot.next_frame(frame, sizeof frame)) {
      firmware::FrameDecoder decoder;
      firmware::DecodeStatus status = firmware::DecodeStatus::kNeedMore;
      for (std::size_t k = 0; k < size; ++k) status = decoder.push(frame[k]);
      ASSERT_EQ(status, firmware::DecodeStatus::kFrame);
      telemetry += decoder.frame().message_id == static_cast<std::uint8_t>(firmware::MessageId::kTelemetry) ? 1 : 0;
    }
  }
  EXPECT_NEAR(static_cast<double>(telemetry), 20.0, 1.0);
  EXPECT_EQ(robot.telemetry_sent(), telemetry);
}

TEST(RobotSimulator, WatchdogStopsTheWheelsWhenTheLinkIsCut) {
  link::RobotSimulator robot(kegelring());
  Pc pc;
  const double tick = robot.simulator().time_step();
  const double timeout = robot.core().limits().watchdog_timeout_ms / 1000.0;
  drive_for(robot, pc, 1.0, 0.25f, 0.25f);
  ASSERT_FLOAT_EQ(robot.core().target().left, 0.25f);
  const double last_command = robot.last_command()->stamp;
  const double cut = robot.time();  // no byte arrives from here on

  const double zero_at = first_zero_target(robot, cut + 1.5, [] {});
  ASSERT_GE(zero_at, 0.0);
  EXPECT_GE(zero_at - last_command, timeout - 1e-9);
  EXPECT_LE(zero_at - last_command, timeout + tick + 1e-9);
  ASSERT_EQ(robot.watchdog_stops().size(), 1u);
  const link::WatchdogStop& stop = robot.watchdog_stops()[0];
  EXPECT_DOUBLE_EQ(stop.fired, zero_at);
  EXPECT_DOUBLE_EQ(stop.last_command, last_command);
  // Then the wheels ramp down at the acceleration limit: 0.25 m/s at 1.5 m/s^2.
  ASSERT_GE(stop.wheels_zero, stop.fired);
  EXPECT_LE(stop.wheels_zero - stop.fired, 0.25 / 1.5 + tick + 1e-9);
  EXPECT_NEAR(robot.simulator().robot().wheels.left, 0.0, 1e-6);
  EXPECT_TRUE(robot.core().status() & firmware::status::kWatchdogStop);
}

TEST(RobotSimulator, CorruptFramesDoNotFeedTheWatchdogAndAreAllCounted) {
  link::RobotSimulator robot(kegelring());
  Pc pc;
  test::TestRandom random(20240601);
  const double tick = robot.simulator().time_step();
  const double timeout = robot.core().limits().watchdog_timeout_ms / 1000.0;
  drive_for(robot, pc, 1.0, 0.25f, 0.25f);
  const double last_command = robot.last_command()->stamp;
  const firmware::LinkCounters before = robot.core().counters();
  ASSERT_EQ(before.rejected(), 0u);

  // A flood: five corrupt WHEEL_SPEEDs every step, for 1.5 s.
  std::uint32_t corrupted = 0;
  const double zero_at = first_zero_target(robot, robot.time() + 1.5, [&] {
    for (int i = 0; i < 5; ++i) {
      send(robot, pc.corrupt_wheel_speeds(random));
      ++corrupted;
    }
  });
  ASSERT_GE(zero_at, 0.0);
  EXPECT_LE(zero_at - last_command, timeout + tick + 1e-9);
  ASSERT_EQ(robot.watchdog_stops().size(), 1u);
  EXPECT_DOUBLE_EQ(robot.watchdog_stops()[0].last_command, last_command);
  EXPECT_EQ(robot.wheel_commands(), 60u) << "no corrupt frame may pass as a command";

  const firmware::LinkCounters& after = robot.core().counters();
  EXPECT_EQ(after.bad_crc - before.bad_crc, corrupted);
  EXPECT_GE(after.rejected() - before.rejected(), corrupted);
  EXPECT_EQ(after.frames_ok, before.frames_ok);
  // Each corrupt frame took a sequence number that no accepted frame
  // carries; the 8-bit sequence sees the gap modulo 256.
  send(robot, pc.wheel_speeds(0.0f, 0.0f));
  robot.step();
  EXPECT_EQ(robot.core().counters().sequence_lost - before.sequence_lost, corrupted % 256);
}

TEST(RobotSimulator, ACommandAfterTheWatchdogDrivesAgain) {
  link::RobotSimulator robot(kegelring());
  Pc pc;
  drive_for(robot, pc, 0.5, 0.2f, 0.2f);
  first_zero_target(robot, robot.time() + 0.5, [] {});
  ASSERT_EQ(robot.watchdog_stops().size(), 1u);
  drive_for(robot, pc, 0.5, 0.1f, 0.1f);
  EXPECT_FLOAT_EQ(robot.core().target().left, 0.1f);
  EXPECT_FALSE(robot.core().status() & firmware::status::kWatchdogStop);
}

TEST(RobotSimulator, ASignedRobotRefusesUnsignedCommands) {
  link::RobotSimulatorOptions options;
  firmware::SigningKey key;
  key.bytes[0] = 7;
  options.signing_key = key;
  link::RobotSimulator robot(kegelring(), options);
  Pc pc;
  drive_for(robot, pc, 0.2, 0.2f, 0.2f);
  EXPECT_FLOAT_EQ(robot.core().target().left, 0.0f);
  EXPECT_EQ(robot.wheel_commands(), 0u);
  EXPECT_EQ(robot.core().counters().unsigned_refused, 12u);

  pc.writer.enable_signing(key, 0);
  std::uint64_t clock = 1000;
  while (robot.time() < 0.4) {
    firmware::WheelSpeedCommand command;
    command.left = 0.2f;
    command.right = 0.2f;
    send(robot, test::encode(pc.writer, command, clock += 10));
    robot.step();
  }
  EXPECT_FLOAT_EQ(robot.core().target().left, 0.2f);
  EXPECT_GT(robot.wheel_commands(), 0u);
}

}  // namespace
