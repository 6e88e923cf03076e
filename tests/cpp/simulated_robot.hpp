#pragma once
// A RobotCore ticked in simulated time with the PC end of its link, for the
// firmware tests.

#include <cstdint>
#include <vector>

#include "firmware_frames.hpp"
#include "terraclean/firmware/robot_core.hpp"

namespace terraclean::test {

// Test-only header: the firmware names are used unqualified here.
using namespace terraclean::firmware;

/// A robot ticked every `period_ms`, and the PC end of its link.
struct SimulatedRobot {
  explicit SimulatedRobot(RobotConfig config = {}, std::uint32_t period = 10)
      : robot(config), pc(255), period_ms(period) {}

  template <class Message>
  std::uint8_t send(const Message& message) {
    const std::uint8_t sequence = pc.next_sequence();
    deliver(encode(pc, message, pc_clock));
    return sequence;
  }
  void deliver(const Bytes& bytes) {
    for (std::uint8_t byte : bytes) {
      robot.receive_byte(byte);
    }
  }
  std::uint8_t drive(float left, float right, std::uint16_t duration_ms = 0) {
    WheelSpeedCommand command;
    command.left = left;
    command.right = right;
    command.duration_ms = duration_ms;
    return send(command);
  }
  WheelSpeeds tick() {
    now_ms += period_ms;
    const WheelSpeeds out = robot.tick(now_ms, sensors);
    collect();
    return out;
  }
  /// Ticks until `until_ms` (inclusive) and returns the last output.
  WheelSpeeds run_until(std::uint32_t until_ms) {
    WheelSpeeds out = robot.output();
    while (now_ms + period_ms <= until_ms) {
      out = tick();
    }
    return out;
  }
  void collect() {
    for (;;) {
      Bytes bytes(kMaxFrameSize);
      bytes.resize(robot.next_tx_frame(bytes.data(), bytes.size()));
      if (bytes.empty()) {
        return;
      }
      std::vector<Frame> frames;
      feed(pc_decoder, bytes, &frames);
      for (const Frame& f : frames) {
        if (f.message_id == static_cast<std::uint8_t>(MessageId::kAck)) {
          Acknowledgement ack;
          unpack(f.payload, f.payload_length, ack);
          acks.push_back(ack);
        } else if (f.message_id == static_cast<std::uint8_t>(MessageId::kTelemetry)) {
          Telemetry telemetry;
          unpack(f.payload, f.payload_length, telemetry);
          telemetries.push_back(telemetry);
        }
      }
    }
  }

  RobotCore robot;
  FrameWriter pc;
  FrameDecoder pc_decoder;
  RobotSensors sensors;
  std::uint32_t period_ms;
  std::uint32_t now_ms = 1000;
  std::uint64_t pc_clock = 0;
  std::vector<Acknowledgement> acks;
  std::vector<Telemetry> telemetries;
};

/// Config with an acceleration limit high enough to reach any speed in one tick.
inline RobotConfig instant_config() {
  RobotConfig config;
  config.max_acceleration = 1000.0f;
  return config;
}

inline bool zero(WheelSpeeds s) { return s.left == 0.0f && s.right == 0.0f; }

}  // namespace terraclean::test
