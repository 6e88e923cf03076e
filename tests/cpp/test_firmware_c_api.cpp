// The C API (tc_robot.h) as a sketch would use it.

#include <gtest/gtest.h>

#include "firmware_frames.hpp"
#include "terraclean/firmware/messages.hpp"
#include "terraclean/firmware/robot_config.hpp"
#include "terraclean/firmware/tc_robot.h"

namespace {

using namespace terraclean::firmware;
using terraclean::test::Bytes;
using terraclean::test::encode;
using terraclean::test::feed;

TEST(CApi, RejectsABadConfig) {
  tc_robot robot;
  tc_robot_config config;
  tc_robot_default_config(&config);
  config.ticks_per_metre = 0.0f;
  EXPECT_EQ(tc_robot_init(&robot, &config), TC_ERROR_CONFIG);
  EXPECT_EQ(tc_robot_init(nullptr, nullptr), TC_ERROR_NULL);
  EXPECT_EQ(tc_robot_init(&robot, nullptr), TC_OK);
}

TEST(CApi, DefaultsMatchTheCppConfig) {
  tc_robot_config config;
  tc_robot_default_config(&config);
  const RobotConfig defaults;
  EXPECT_EQ(config.watchdog_timeout_ms, defaults.watchdog_timeout_ms);
  EXPECT_EQ(config.max_wheel_speed, defaults.max_wheel_speed);
  EXPECT_EQ(config.system_id, defaults.system_id);
}

TEST(CApi, DrivesFromReceivedBytesAndSendsTelemetry) {
  tc_robot robot;
  tc_robot_config config;
  tc_robot_default_config(&config);
  config.max_acceleration = 100.0f;
  ASSERT_EQ(tc_robot_init(&robot, &config), TC_OK);

  FrameWriter pc(255);
  WheelSpeedCommand command;
  command.left = 0.2f;
  command.right = 0.1f;
  tc_robot_sensors sensors = {0, 0, 7200};
  tc_wheel_speeds out = {0.0f, 0.0f};
  tc_robot_tick(&robot, 0, &sensors, &out);
  for (std::uint8_t byte : encode(pc, command)) {
    tc_robot_receive_byte(&robot, byte);
  }
  tc_robot_tick(&robot, 10, &sensors, &out);
  EXPECT_FLOAT_EQ(out.left, 0.2f);
  EXPECT_FLOAT_EQ(out.right, 0.1f);

  Bytes sent;
  std::uint8_t byte = 0;
  while (tc_robot_next_tx_byte(&robot, &byte) != 0) {
    sent.push_back(byte);
  }
  FrameDecoder decoder;
  std::vector<Frame> frames;
  feed(decoder, sent, &frames);
  ASSERT_FALSE(frames.empty());
  Telemetry telemetry;
  ASSERT_TRUE(unpack(frames.back().payload, frames.back().payload_length, telemetry));
  EXPECT_EQ(telemetry.battery_mv, 7200);

  tc_link_counters counters;
  tc_robot_counters(&robot, &counters);
  EXPECT_EQ(counters.frames_ok, 1u);
  tc_pose pose;
  tc_robot_pose(&robot, &pose);
  EXPECT_EQ(pose.x, 0.0f);

  // The watchdog, through the C API as well.
  for (std::uint32_t t = 20; t <= 220; t += 10) {
    tc_robot_tick(&robot, t, &sensors, &out);
  }
  EXPECT_EQ(out.left, 0.0f);
  EXPECT_NE(tc_robot_status(&robot) & status::kWatchdogStop, 0);
}

TEST(CApi, SigningKeyMakesTheRobotRefuseUnsignedFrames) {
  tc_robot robot;
  ASSERT_EQ(tc_robot_init(&robot, nullptr), TC_OK);
  std::uint8_t key[TC_SIGNING_KEY_SIZE] = {};
  ASSERT_EQ(tc_robot_set_signing_key(&robot, key, 1), TC_OK);
  FrameWriter pc(255);
  for (std::uint8_t byte : encode(pc, StopCommand{})) {
    tc_robot_receive_byte(&robot, byte);
  }
  tc_link_counters counters;
  tc_robot_counters(&robot, &counters);
  EXPECT_EQ(counters.unsigned_refused, 1u);
  EXPECT_EQ(counters.frames_ok, 0u);
  std::uint8_t frame[TC_MAX_FRAME_SIZE];
  EXPECT_EQ(tc_robot_next_tx_frame(&robot, frame, sizeof frame), 0u) << "no ack for a refused frame";
}

}  // namespace
