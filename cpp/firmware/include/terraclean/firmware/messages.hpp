#pragma once
/// The messages of the terraclean robot link, their payload layouts and
/// their CRC-extra bytes. Byte offsets are within the payload; all fields are
/// little endian, floats are IEEE 754 binary32. See docs/protocol.md.
///
/// CRC-extra (as in MAVLink): each message has a definition text, "NAME "
/// followed by "type field " for every field in wire order. Its
/// CRC-16/MCRF4XX, folded to one byte as (crc & 0xFF) ^ (crc >> 8), is the
/// CRC-extra byte fed into the frame checksum. Two ends that disagree on a
/// message's layout therefore reject each other's frames as bad CRC instead
/// of misreading them. Change a definition and its CRC-extra changes too.

#include <cstddef>
#include <cstdint>

#include "terraclean/firmware/crc16.hpp"

namespace terraclean::firmware {

/// CRC-extra byte of a message definition text.
constexpr std::uint8_t crc_extra_of(const char* definition) {
  const std::uint16_t crc = crc16_text(definition);
  return static_cast<std::uint8_t>((crc & 0xFFu) ^ (crc >> 8));
}

/// Protocol version carried in heartbeats.
inline constexpr std::uint8_t kProtocolVersion = 1;

/// Message ids. 0..15 travel from the PC to the robot, 16..31 back.
enum class MessageId : std::uint8_t {
  kHeartbeat = 0,
  kWheelSpeed = 1,
  kStop = 2,
  kParamSet = 3,
  kTelemetry = 16,
  kAck = 17,
};

/// PC -> robot, id 0, 5 bytes. Liveness of the PC; does not feed the
/// wheel watchdog (only WHEEL_SPEED does).
///   0 uint32 uptime_ms   sender's uptime [ms]
///   4 uint8  version     kProtocolVersion
struct Heartbeat {
  static constexpr MessageId kId = MessageId::kHeartbeat;
  static constexpr std::uint8_t kPayloadSize = 5;
  static constexpr const char* kDefinition = "HEARTBEAT uint32_t uptime_ms uint8_t version ";
  std::uint32_t uptime_ms = 0;
  std::uint8_t version = kProtocolVersion;
};

/// PC -> robot, id 1, 11 bytes. The wheel speeds to hold until the next
/// command, `duration_ms`, or the watchdog timeout, whichever comes first.
///   0 float  left         left wheel speed [m/s], positive forwards
///   4 float  right        right wheel speed [m/s]
///   8 uint16 duration_ms  how long to hold it [ms]; 0 = until the watchdog
///  10 uint8  flags        reserved, 0
struct WheelSpeedCommand {
  static constexpr MessageId kId = MessageId::kWheelSpeed;
  static constexpr std::uint8_t kPayloadSize = 11;
  static constexpr const char* kDefinition =
      "WHEEL_SPEED float left float right uint16_t duration_ms uint8_t flags ";
  float left = 0.0f;
  float right = 0.0f;
  std::uint16_t duration_ms = 0;
  std::uint8_t flags = 0;
};

/// Why the PC stopped the robot (informational).
enum class StopReason : std::uint8_t { kRequested = 0, kShutdown = 1, kEmergency = 2 };

/// PC -> robot, id 2, 1 byte. Ramp both wheels to zero (within the
/// acceleration limit) and hold until the next WHEEL_SPEED.
///   0 uint8 reason  a StopReason
struct StopCommand {
  static constexpr MessageId kId = MessageId::kStop;
  static constexpr std::uint8_t kPayloadSize = 1;
  static constexpr const char* kDefinition = "STOP uint8_t reason ";
  std::uint8_t reason = 0;
};

/// PC -> robot, id 3, 10 bytes. New motion limits, all or nothing.
///   0 float  max_wheel_speed      [m/s], > 0
///   4 float  max_acceleration     [m/s^2], > 0
///   8 uint16 watchdog_timeout_ms  [ms], > 0
struct ParamSet {
  static constexpr MessageId kId = MessageId::kParamSet;
  static constexpr std::uint8_t kPayloadSize = 10;
  static constexpr const char* kDefinition =
      "PARAM_SET float max_wheel_speed float max_acceleration uint16_t watchdog_timeout_ms ";
  float max_wheel_speed = 0.0f;
  float max_acceleration = 0.0f;
  std::uint16_t watchdog_timeout_ms = 0;
};

/// Bits of Telemetry::status.
namespace status {
/// The watchdog zeroed the wheels: no valid WHEEL_SPEED for the timeout.
inline constexpr std::uint16_t kWatchdogStop = 1u << 0;
/// A STOP command holds.
inline constexpr std::uint16_t kStopped = 1u << 1;
/// The last accepted WHEEL_SPEED was scaled down to the speed limit.
inline constexpr std::uint16_t kClamped = 1u << 2;
/// The wheels are still ramping towards the commanded speeds.
inline constexpr std::uint16_t kAccelerating = 1u << 3;
/// Frame signing is required on the robot's receive side.
inline constexpr std::uint16_t kSigning = 1u << 4;
/// A HEARTBEAT arrived within the last second.
inline constexpr std::uint16_t kHostAlive = 1u << 5;
/// A transmit frame was dropped because the queue was full (since start).
inline constexpr std::uint16_t kTxOverflow = 1u << 6;
/// A WHEEL_SPEED with a `duration_ms` ran out.
inline constexpr std::uint16_t kDurationElapsed = 1u << 7;
}  // namespace status

/// Robot -> PC, id 16, 39 bytes. Sent every telemetry period.
///   0 uint32 time_ms           robot time of the control tick [ms]
///   4 int32  left_ticks        left encoder count
///   8 int32  right_ticks       right encoder count
///  12 float  x                 odometry pose x [m], start of odometry = 0
///  16 float  y                 odometry pose y [m]
///  20 float  theta             odometry heading [rad], in [-pi, pi)
///  24 float  left_speed        left wheel speed now commanded [m/s]
///  28 float  right_speed       right wheel speed now commanded [m/s]
///  32 uint16 battery_mv        battery voltage [mV]
///  34 uint16 status            status:: bits
///  36 uint16 rx_errors         rejected frames since start (saturates)
///  38 uint8  last_command_seq  sequence number of the last accepted command
struct Telemetry {
  static constexpr MessageId kId = MessageId::kTelemetry;
  static constexpr std::uint8_t kPayloadSize = 39;
  static constexpr const char* kDefinition =
      "TELEMETRY uint32_t time_ms int32_t left_ticks int32_t right_ticks float x float y float theta "
      "float left_speed float right_speed uint16_t battery_mv uint16_t status uint16_t rx_errors "
      "uint8_t last_command_seq ";
  std::uint32_t time_ms = 0;
  std::int32_t left_ticks = 0;
  std::int32_t right_ticks = 0;
  float x = 0.0f;
  float y = 0.0f;
  float theta = 0.0f;
  float left_speed = 0.0f;
  float right_speed = 0.0f;
  std::uint16_t battery_mv = 0;
  std::uint16_t status = 0;
  std::uint16_t rx_errors = 0;
  std::uint8_t last_command_seq = 0;
};

/// Result code of an acknowledgement.
enum class AckResult : std::uint8_t {
  /// Applied as sent.
  kAccepted = 0,
  /// Applied after clamping a value into its range.
  kClamped = 1,
  /// Not applied: a value was NaN, infinite or out of its domain.
  kRejected = 2,
};

/// Robot -> PC, id 17, 3 bytes. Answers STOP and PARAM_SET always, and a
/// WHEEL_SPEED only when it is rejected (accepted ones show up as
/// Telemetry::last_command_seq).
///   0 uint8 message_id  id of the acknowledged message
///   1 uint8 sequence    its sequence number
///   2 uint8 result      an AckResult
struct Acknowledgement {
  static constexpr MessageId kId = MessageId::kAck;
  static constexpr std::uint8_t kPayloadSize = 3;
  static constexpr const char* kDefinition = "ACK uint8_t message_id uint8_t sequence uint8_t result ";
  std::uint8_t message_id = 0;
  std::uint8_t sequence = 0;
  std::uint8_t result = 0;
};

/// What the codec knows about one message id.
struct MessageInfo {
  MessageId id;
  std::uint8_t payload_size;
  std::uint8_t crc_extra;
  const char* name;
};

/// The known message with id `id`, or nullptr.
const MessageInfo* find_message(std::uint8_t id);

/// Every known message, `count` entries.
const MessageInfo* message_table(std::size_t& count);

/// Writes the payload, exactly `M::kPayloadSize` bytes, to `out`.
void pack(const Heartbeat& message, std::uint8_t* out);
void pack(const WheelSpeedCommand& message, std::uint8_t* out);
void pack(const StopCommand& message, std::uint8_t* out);
void pack(const ParamSet& message, std::uint8_t* out);
void pack(const Telemetry& message, std::uint8_t* out);
void pack(const Acknowledgement& message, std::uint8_t* out);

/// Reads a payload of `length` bytes; false (and `message` untouched) when
/// the length is not the message's size.
bool unpack(const std::uint8_t* in, std::size_t length, Heartbeat& message);
bool unpack(const std::uint8_t* in, std::size_t length, WheelSpeedCommand& message);
bool unpack(const std::uint8_t* in, std::size_t length, StopCommand& message);
bool unpack(const std::uint8_t* in, std::size_t length, ParamSet& message);
bool unpack(const std::uint8_t* in, std::size_t length, Telemetry& message);
bool unpack(const std::uint8_t* in, std::size_t length, Acknowledgement& message);

}  // namespace terraclean::firmware
