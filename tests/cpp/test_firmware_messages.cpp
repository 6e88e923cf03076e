// Every message survives pack/unpack and a whole frame round trip, with the
// byte layout the protocol document states.

#include <gtest/gtest.h>

#include <cmath>

#include "firmware_frames.hpp"
#include "terraclean/firmware/messages.hpp"

namespace {

using namespace terraclean::firmware;
using terraclean::test::Bytes;
using terraclean::test::encode;
using terraclean::test::feed;

template <class Message>
Message through_frame(const Message& message) {
  FrameWriter writer(42);
  FrameDecoder decoder;
  std::vector<Frame> frames;
  const auto events = feed(decoder, encode(writer, message), &frames);
  EXPECT_EQ(events, std::vector<DecodeStatus>{DecodeStatus::kFrame});
  Message back;
  if (frames.size() == 1) {
    EXPECT_EQ(frames[0].message_id, static_cast<std::uint8_t>(Message::kId));
    EXPECT_EQ(frames[0].system_id, 42);
    EXPECT_TRUE(unpack(frames[0].payload, frames[0].payload_length, back));
  }
  return back;
}

TEST(Messages, HeartbeatRoundTrip) {
  Heartbeat m;
  m.uptime_ms = 0xDEADBEEF;
  m.version = 3;
  const Heartbeat back = through_frame(m);
  EXPECT_EQ(back.uptime_ms, m.uptime_ms);
  EXPECT_EQ(back.version, 3);
}

TEST(Messages, WheelSpeedRoundTripAndLayout) {
  WheelSpeedCommand m;
  m.left = 1.0f;
  m.right = -0.25f;
  m.duration_ms = 0x1234;
  m.flags = 0x5A;
  std::uint8_t payload[WheelSpeedCommand::kPayloadSize];
  pack(m, payload);
  const Bytes expected = {0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x80, 0xBE, 0x34, 0x12, 0x5A};
  EXPECT_EQ(Bytes(payload, payload + sizeof payload), expected);
  const WheelSpeedCommand back = through_frame(m);
  EXPECT_EQ(back.left, 1.0f);
  EXPECT_EQ(back.right, -0.25f);
  EXPECT_EQ(back.duration_ms, 0x1234);
  EXPECT_EQ(back.flags, 0x5A);
}

TEST(Messages, WheelSpeedCarriesNanBitsUnchanged) {
  // The codec transports any bits; rejecting NaN is the robot's job.
  WheelSpeedCommand m;
  m.left = std::nanf("");
  m.right = INFINITY;
  const WheelSpeedCommand back = through_frame(m);
  EXPECT_TRUE(std::isnan(back.left));
  EXPECT_TRUE(std::isinf(back.right));
}

TEST(Messages, StopRoundTrip) {
  StopCommand m;
  m.reason = static_cast<std::uint8_t>(StopReason::kEmergency);
  EXPECT_EQ(through_frame(m).reason, 2);
}

TEST(Messages, ParamSetRoundTrip) {
  ParamSet m;
  m.max_wheel_speed = 0.3f;
  m.max_acceleration = 1.25f;
  m.watchdog_timeout_ms = 350;
  const ParamSet back = through_frame(m);
  EXPECT_EQ(back.max_wheel_speed, 0.3f);
  EXPECT_EQ(back.max_acceleration, 1.25f);
  EXPECT_EQ(back.watchdog_timeout_ms, 350);
}

TEST(Messages, TelemetryRoundTripAndLayout) {
  Telemetry m;
  m.time_ms = 123456;
  m.left_ticks = -5;
  m.right_ticks = 2000000000;
  m.x = 0.5f;
  m.y = -1.5f;
  m.theta = 3.0f;
  m.left_speed = 0.125f;
  m.right_speed = -0.125f;
  m.battery_mv = 7400;
  m.status = status::kWatchdogStop | status::kSigning;
  m.rx_errors = 65535;
  m.last_command_seq = 200;
  std::uint8_t payload[Telemetry::kPayloadSize];
  pack(m, payload);
  EXPECT_EQ(payload[4], 0xFB);  // -5, little endian two's complement
  EXPECT_EQ(payload[7], 0xFF);
  EXPECT_EQ(payload[32], 7400 & 0xFF);
  EXPECT_EQ(payload[33], 7400 >> 8);
  EXPECT_EQ(payload[38], 200);
  const Telemetry back = through_frame(m);
  EXPECT_EQ(back.time_ms, m.time_ms);
  EXPECT_EQ(back.left_ticks, m.left_ticks);
  EXPECT_EQ(back.right_ticks, m.right_ticks);
  EXPECT_EQ(back.x, m.x);
  EXPECT_EQ(back.y, m.y);
  EXPECT_EQ(back.theta, m.theta);
  EXPECT_EQ(back.left_speed, m.left_speed);
  EXPECT_EQ(back.right_speed, m.right_speed);
  EXPECT_EQ(back.battery_mv, m.battery_mv);
  EXPECT_EQ(back.status, m.status);
  EXPECT_EQ(back.rx_errors, m.rx_errors);
  EXPECT_EQ(back.last_command_seq, m.last_command_seq);
}

TEST(Messages, AcknowledgementRoundTrip) {
  Acknowledgement m;
  m.message_id = 3;
  m.sequence = 77;
  m.result = static_cast<std::uint8_t>(AckResult::kClamped);
  const Acknowledgement back = through_frame(m);
  EXPECT_EQ(back.message_id, 3);
  EXPECT_EQ(back.sequence, 77);
  EXPECT_EQ(back.result, 1);
}

TEST(Messages, UnpackRefusesAWrongLength) {
  std::uint8_t payload[kMaxPayload] = {};
  WheelSpeedCommand command;
  command.left = 9.0f;
  EXPECT_FALSE(unpack(payload, WheelSpeedCommand::kPayloadSize - 1, command));
  EXPECT_FALSE(unpack(payload, WheelSpeedCommand::kPayloadSize + 1, command));
  EXPECT_EQ(command.left, 9.0f);
}

TEST(Messages, TableMatchesTheStructs) {
  EXPECT_EQ(find_message(0)->payload_size, Heartbeat::kPayloadSize);
  EXPECT_EQ(find_message(1)->payload_size, WheelSpeedCommand::kPayloadSize);
  EXPECT_EQ(find_message(2)->payload_size, StopCommand::kPayloadSize);
  EXPECT_EQ(find_message(3)->payload_size, ParamSet::kPayloadSize);
  EXPECT_EQ(find_message(16)->payload_size, Telemetry::kPayloadSize);
  EXPECT_EQ(find_message(17)->payload_size, Acknowledgement::kPayloadSize);
  EXPECT_EQ(find_message(4), nullptr);
  EXPECT_EQ(find_message(255), nullptr);
}

TEST(Messages, WriterRefusesUnknownIdsWrongLengthsAndSmallBuffers) {
  FrameWriter writer(1);
  std::uint8_t payload[kMaxPayload] = {};
  std::uint8_t out[kMaxFrameSize];
  EXPECT_EQ(writer.write(9, payload, 1, 0, out, sizeof out), 0u);
  EXPECT_EQ(writer.write(1, payload, 10, 0, out, sizeof out), 0u);
  EXPECT_EQ(writer.write(1, payload, 11, 0, out, frame_size(11, false) - 1), 0u);
  EXPECT_EQ(writer.next_sequence(), 0) << "a refused frame takes no sequence number";
  EXPECT_EQ(writer.write(1, payload, 11, 0, out, sizeof out), frame_size(11, false));
  EXPECT_EQ(writer.next_sequence(), 1);
}

}  // namespace
