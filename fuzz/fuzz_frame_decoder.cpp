// Fuzz harness for the robot link: the frame decoder and the robot's
// command handling (cpp/firmware). The first input byte picks a mode:
//
//   0  raw bytes into a FrameDecoder; every event it reports must match its
//      counters, every frame must have its message's length, and nothing
//      is left unscanned after draining;
//   1  valid frames: the rest of the input is cut into (message selector,
//      control byte, payload) records that are encoded with the right
//      length and CRC, so mutations reach the payload handlers of
//      RobotCore; a control bit corrupts a byte of the frame instead;
//   2  as 1, but signed, with timestamps that jump forwards and backwards
//      (replays, stale streams), against a robot that requires signing;
//   3  raw bytes into a RobotCore, ticked every few bytes.
//
// In modes 1-3 the robot's invariants are checked at every tick: finite
// wheel speeds within the configured limit, changes within the
// acceleration limit, and, once the input ends, the watchdog brings the
// wheels to a stop.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "terraclean/firmware/frame_decoder.hpp"
#include "terraclean/firmware/frame_writer.hpp"
#include "terraclean/firmware/messages.hpp"
#include "terraclean/firmware/robot_core.hpp"

namespace {

using namespace terraclean::firmware;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_frame_decoder: %s\n", what);
  std::abort();
}

void check(bool condition, const char* what) {
  if (!condition) {
    fail(what);
  }
}

/// Decoder events counted by status, to compare with its counters.
struct EventTally {
  std::uint32_t counts[9] = {};
  void note(DecodeStatus status) { ++counts[static_cast<int>(status)]; }
  std::uint32_t of(DecodeStatus status) const { return counts[static_cast<int>(status)]; }
};

void drain_into(FrameDecoder& decoder, DecodeStatus status, EventTally& tally) {
  for (;;) {
    tally.note(status);
    if (status == DecodeStatus::kFrame) {
      const Frame& frame = decoder.frame();
      const MessageInfo* info = find_message(frame.message_id);
      check(info != nullptr, "decoded a frame with an unknown message id");
      check(frame.payload_length == info->payload_size, "decoded a frame with the wrong payload length");
    }
    if (!decoder.has_backlog()) {
      return;
    }
    status = decoder.poll();
  }
}

void check_counters(const FrameDecoder& decoder, const EventTally& tally) {
  const LinkCounters& c = decoder.counters();
  check(tally.of(DecodeStatus::kFrame) == c.frames_ok, "kFrame events differ from frames_ok");
  check(tally.of(DecodeStatus::kBadCrc) == c.bad_crc, "kBadCrc events differ from bad_crc");
  check(tally.of(DecodeStatus::kBadLength) == c.bad_length, "kBadLength events differ from bad_length");
  check(tally.of(DecodeStatus::kBadFlags) == c.bad_flags, "kBadFlags events differ from bad_flags");
  check(tally.of(DecodeStatus::kUnknownMessage) == c.unknown_message, "kUnknownMessage events differ");
  check(tally.of(DecodeStatus::kBadSignature) == c.bad_signature, "kBadSignature events differ");
  check(tally.of(DecodeStatus::kReplayed) == c.replayed, "kReplayed events differ");
  check(tally.of(DecodeStatus::kUnsigned) == c.unsigned_refused, "kUnsigned events differ");
}

void fuzz_raw_decoder(const std::uint8_t* data, std::size_t size) {
  FrameDecoder decoder;
  EventTally tally;
  for (std::size_t i = 0; i < size; ++i) {
    drain_into(decoder, decoder.push(data[i]), tally);
  }
  check(!decoder.has_backlog(), "bytes left unscanned after draining");
  check_counters(decoder, tally);
}

SigningKey fuzz_key() {
  SigningKey key;
  for (std::size_t i = 0; i < kSigningKeySize; ++i) {
    key.bytes[i] = static_cast<std::uint8_t>(0x5A ^ i);
  }
  return key;
}

/// A RobotCore under test, with the invariants checked at every tick.
class CheckedRobot {
 public:
  explicit CheckedRobot(const RobotConfig& config) : config_(config), robot_(config) {}

  RobotCore& robot() { return robot_; }

  void advance(std::uint32_t ms) {
    now_ms_ += ms;
    sensors_.left_ticks += static_cast<std::int32_t>(robot_.output().left * 40.0f);
    sensors_.right_ticks -= static_cast<std::int32_t>(robot_.output().right * 40.0f);
    const WheelSpeeds previous = robot_.output();
    const float dt = started_ ? static_cast<float>(ms) * 0.001f : 0.0f;
    started_ = true;
    const WheelSpeeds out = robot_.tick(now_ms_, sensors_);
    check(std::isfinite(out.left) && std::isfinite(out.right), "non-finite wheel speed");
    const float limit = config_.max_wheel_speed * 1.0001f;
    check(std::fabs(out.left) <= limit && std::fabs(out.right) <= limit, "wheel speed above the limit");
    const float step = config_.max_acceleration * dt * 1.001f + 1e-6f;
    check(std::fabs(out.left - previous.left) <= step && std::fabs(out.right - previous.right) <= step,
          "wheel speed changed faster than the acceleration limit");
    const OdometryPose& pose = robot_.pose();
    check(std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta), "non-finite pose");
    std::uint8_t frame[kMaxFrameSize];
    while (std::size_t n = robot_.next_tx_frame(frame, sizeof frame)) {
      for (std::size_t i = 0; i < n; ++i) {
        drain_into(tx_decoder_, tx_decoder_.push(frame[i]), tx_tally_);
      }
    }
  }

  /// Silence on the link: the watchdog must zero the target within the
  /// longest timeout, and the ramp must then reach zero.
  void check_watchdog() {
    for (std::uint32_t t = 0; t <= kMaxWatchdogTimeoutMs; t += 10) {
      advance(10);
    }
    check(robot_.target().left == 0.0f && robot_.target().right == 0.0f, "watchdog did not zero the target");
    const float ramp_s = config_.max_wheel_speed / kMinAcceleration;
    for (std::uint32_t t = 0; t <= static_cast<std::uint32_t>(ramp_s * 1000.0f) + 100; t += 50) {
      advance(50);
    }
    check(robot_.output().left == 0.0f && robot_.output().right == 0.0f, "wheels did not ramp to a stop");
    // Everything the robot sent is well formed for a decoder with its key.
    check(tx_decoder_.counters().bad_crc == 0 && tx_decoder_.counters().bad_length == 0,
          "the robot sent a malformed frame");
    check_counters(tx_decoder_, tx_tally_);
  }

  void sign_tx_check(const SigningKey& key) { tx_decoder_.signing().enable(key); }

 private:
  RobotConfig config_;
  RobotCore robot_;
  RobotSensors sensors_;
  std::uint32_t now_ms_ = 0;
  bool started_ = false;
  FrameDecoder tx_decoder_;
  EventTally tx_tally_;
};

RobotConfig fuzz_config() {
  RobotConfig config;
  config.telemetry_period_ms = 100;
  return config;
}

void fuzz_valid_frames(const std::uint8_t* data, std::size_t size, bool signing) {
  CheckedRobot robot(fuzz_config());
  FrameWriter pc(255);
  FrameDecoder oracle;
  const SigningKey key = fuzz_key();
  if (signing) {
    robot.robot().enable_signing(key, 1);
    robot.sign_tx_check(key);
    pc.enable_signing(key, 0);
    oracle.signing().enable(key);
  }
  EventTally oracle_tally;
  std::size_t count = 0;
  const MessageInfo* table = message_table(count);
  std::uint64_t clock = 1000000;
  std::uint32_t built = 0;
  bool tampered = false;
  std::size_t at = 0;
  while (at < size) {
    const MessageInfo& info = table[data[at++] % count];
    const std::uint8_t control = at < size ? data[at++] : 0;
    std::uint8_t payload[kMaxPayload] = {};
    for (std::size_t i = 0; i < info.payload_size && at < size; ++i) {
      payload[i] = data[at++];
    }
    if (signing && (control & 0x80) != 0) {
      clock -= control & 0x3F;  // backwards: the writer still moves on by one
    } else {
      clock += static_cast<std::uint64_t>(control & 0x3F) * 1000;
    }
    std::uint8_t frame[kMaxFrameSize];
    const std::size_t length =
        pc.write(static_cast<std::uint8_t>(info.id), payload, info.payload_size, clock, frame, sizeof frame);
    check(length == frame_size(info.payload_size, signing), "the writer refused a valid message");
    if (!signing && (control & 0x80) != 0) {
      frame[control % length] = static_cast<std::uint8_t>(frame[control % length] ^ (1u + (control & 0x3F)));
      tampered = true;
    } else {
      ++built;
    }
    for (std::size_t i = 0; i < length; ++i) {
      drain_into(oracle, oracle.push(frame[i]), oracle_tally);
      robot.robot().receive_byte(frame[i]);
    }
    if ((control & 0x40) != 0) {
      robot.advance(control & 0x0F);
    }
  }
  check_counters(oracle, oracle_tally);
  if (!tampered) {
    check(oracle.counters().frames_ok == built, "a valid frame was not decoded");
    check(oracle.counters().sequence_lost == 0, "sequence loss counted on a lossless stream");
    check(oracle.counters().rejected() == 0, "a valid frame was rejected");
  }
  robot.check_watchdog();
}

void fuzz_raw_robot(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return;
  }
  CheckedRobot robot(fuzz_config());
  if ((data[0] & 1) != 0) {
    robot.robot().enable_signing(fuzz_key(), 1);
  }
  const std::size_t period = 1 + (data[0] >> 4);
  for (std::size_t i = 1; i < size; ++i) {
    robot.robot().receive_byte(data[i]);
    if (i % period == 0) {
      robot.advance(10);
    }
  }
  robot.check_watchdog();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  switch (data[0] % 4) {
    case 0:
      fuzz_raw_decoder(data + 1, size - 1);
      break;
    case 1:
      fuzz_valid_frames(data + 1, size - 1, false);
      break;
    case 2:
      fuzz_valid_frames(data + 1, size - 1, true);
      break;
    default:
      fuzz_raw_robot(data + 1, size - 1);
      break;
  }
  return 0;
}
