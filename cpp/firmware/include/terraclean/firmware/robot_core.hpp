#pragma once
/// The robot side of the link: decodes the PC's commands, guards them with
/// a watchdog, sanitises them, ramps the wheels within the acceleration
/// limit, integrates odometry and queues telemetry and acknowledgements.
///
/// Ticked by the robot's control loop with the current time. Fixed storage,
/// no heap, no exceptions: the same code runs on the microcontroller and in
/// the host tests. receive_byte and tick must be called from one context
/// (e.g. both from the main loop), not from an interrupt.
///
/// Watchdog guarantee: a command is stamped with the time of the tick
/// before it arrived, and each tick zeroes the target once the timeout has
/// elapsed since the stamp, so the target is zero no later than the first
/// tick at or after (arrival + timeout), i.e. within timeout + one control
/// period. The wheels then ramp down at the acceleration limit.

#include <cstddef>
#include <cstdint>

#include "terraclean/firmware/frame_decoder.hpp"
#include "terraclean/firmware/frame_writer.hpp"
#include "terraclean/firmware/messages.hpp"
#include "terraclean/firmware/odometry.hpp"
#include "terraclean/firmware/robot_config.hpp"
#include "terraclean/firmware/transmit_queue.hpp"
#include "terraclean/firmware/wheel_speeds.hpp"

namespace terraclean::firmware {

/// Sensor readings at one control tick.
struct RobotSensors {
  /// Encoder counts, free running, may wrap.
  std::int32_t left_ticks = 0;
  std::int32_t right_ticks = 0;
  /// Battery voltage [mV].
  std::uint16_t battery_mv = 0;
};

/// Working limits, set from RobotConfig and changed by PARAM_SET.
struct MotionLimits {
  float max_wheel_speed = 0.0f;   ///< [m/s]
  float max_acceleration = 0.0f;  ///< [m/s^2]
  std::uint16_t watchdog_timeout_ms = 0;  ///< [ms]
};

class RobotCore {
 public:
  /// `config` must satisfy is_valid (tc_robot_init checks it).
  explicit RobotCore(const RobotConfig& config);

  /// Requires signed frames from the PC, and signs every frame sent, with
  /// link id `link_id`.
  void enable_signing(const SigningKey& key, std::uint8_t link_id);

  /// Feeds one byte received from the link. Valid commands take effect at
  /// once on the target speeds; the output follows at the next tick.
  void receive_byte(std::uint8_t byte);

  /// One control step at robot time `now_ms` [ms, may wrap]: watchdog,
  /// acceleration limit, odometry, telemetry. Returns the wheel speeds to
  /// drive now [m/s].
  WheelSpeeds tick(std::uint32_t now_ms, const RobotSensors& sensors);

  /// Takes the next byte to transmit; false when there is none.
  bool next_tx_byte(std::uint8_t& byte);
  /// Takes the next whole frame (or the rest of a frame begun with
  /// next_tx_byte) into `out`; returns its size [bytes], or 0 when nothing
  /// is queued or it does not fit in `capacity`.
  std::size_t next_tx_frame(std::uint8_t* out, std::size_t capacity);

  /// Speeds the robot is heading for [m/s].
  WheelSpeeds target() const { return target_; }
  /// Speeds returned by the last tick [m/s].
  WheelSpeeds output() const { return output_; }
  const OdometryPose& pose() const { return odometry_.pose(); }
  const WheelOdometry& odometry() const { return odometry_; }
  const MotionLimits& limits() const { return limits_; }
  /// status:: bits as in the next telemetry.
  std::uint16_t status() const;
  const LinkCounters& counters() const { return decoder_.counters(); }
  /// Frames not queued because the transmit queue was full.
  std::uint32_t tx_dropped() const { return tx_dropped_; }

 private:
  void handle_frame(const Frame& frame);
  void handle_wheel_speed(const Frame& frame);
  void handle_stop(const Frame& frame);
  void handle_param_set(const Frame& frame);
  void acknowledge(const Frame& frame, AckResult result);
  void send_telemetry(const RobotSensors& sensors);
  std::uint64_t signing_clock() const;

  template <class Message>
  void send(const Message& message) {
    std::uint8_t bytes[kMaxFrameSize];
    const std::size_t size = writer_.write(message, signing_clock(), bytes, sizeof bytes);
    if (size == 0 || !tx_.push(bytes, size)) {
      ++tx_dropped_;
    }
  }

  RobotConfig config_;
  MotionLimits limits_;
  FrameDecoder decoder_;
  FrameWriter writer_;
  TransmitQueue tx_;
  std::size_t tx_frame_remaining_ = 0;
  std::uint32_t tx_dropped_ = 0;
  WheelOdometry odometry_;

  bool ticked_ = false;
  std::uint32_t last_tick_ms_ = 0;
  WheelSpeeds target_;
  WheelSpeeds output_;

  /// A WHEEL_SPEED holds and the watchdog runs.
  bool driving_ = false;
  /// The command arrived before the first tick: stamp it at that tick.
  bool stamp_at_next_tick_ = false;
  std::uint32_t command_ms_ = 0;
  std::uint16_t command_duration_ms_ = 0;
  std::uint16_t flags_ = 0;
  std::uint8_t last_command_seq_ = 0;

  bool heartbeat_seen_ = false;
  std::uint32_t heartbeat_ms_ = 0;

  bool telemetry_sent_ = false;
  std::uint32_t telemetry_ms_ = 0;

  /// Link from the PC's signing clock to robot time, once a signed frame
  /// was accepted.
  bool clock_synced_ = false;
  std::uint64_t clock_timestamp_ = 0;
  std::uint32_t clock_ms_ = 0;
};

}  // namespace terraclean::firmware
