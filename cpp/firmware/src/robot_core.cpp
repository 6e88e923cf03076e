// Robot-side command handling: watchdog, sanitising, acceleration limit,
// odometry and telemetry (see robot_core.hpp).

#include "terraclean/firmware/robot_core.hpp"

#include <cmath>

#include "terraclean/firmware/motion_limits.hpp"

namespace terraclean::firmware {
namespace {

/// Robot time [ms] per signing timestamp unit [10 us]: 100 units per ms.
constexpr std::uint64_t kSigningTicksPerMs = kSigningTicksPerSecond / 1000;

bool same(WheelSpeeds a, WheelSpeeds b) { return a.left == b.left && a.right == b.right; }

}  // namespace

RobotCore::RobotCore(const RobotConfig& config)
    : config_(config),
      limits_{config.max_wheel_speed, config.max_acceleration, config.watchdog_timeout_ms},
      writer_(config.system_id),
      odometry_(config.ticks_per_metre, config.wheel_base) {}

void RobotCore::enable_signing(const SigningKey& key, std::uint8_t link_id) {
  decoder_.signing().enable(key);
  writer_.enable_signing(key, link_id);
}

void RobotCore::receive_byte(std::uint8_t byte) {
  DecodeStatus status = decoder_.push(byte);
  for (;;) {
    if (status == DecodeStatus::kFrame) {
      handle_frame(decoder_.frame());
    }
    if (!decoder_.has_backlog()) {
      return;
    }
    status = decoder_.poll();
  }
}

void RobotCore::handle_frame(const Frame& frame) {
  if (frame.system_id == config_.system_id) {
    return;  // our own frame echoed back
  }
  if (frame.is_signed && decoder_.signing().enabled()) {
    clock_synced_ = true;
    clock_timestamp_ = frame.timestamp;
    clock_ms_ = last_tick_ms_;
  }
  switch (static_cast<MessageId>(frame.message_id)) {
    case MessageId::kHeartbeat:
      heartbeat_seen_ = true;
      heartbeat_ms_ = last_tick_ms_;
      break;
    case MessageId::kWheelSpeed:
      handle_wheel_speed(frame);
      break;
    case MessageId::kStop:
      handle_stop(frame);
      break;
    case MessageId::kParamSet:
      handle_param_set(frame);
      break;
    default:
      break;  // robot-to-PC messages: nothing to do
  }
}

void RobotCore::handle_wheel_speed(const Frame& frame) {
  WheelSpeedCommand command;
  if (!unpack(frame.payload, frame.payload_length, command)) {
    return;
  }
  WheelSpeeds speeds{command.left, command.right};
  const CommandCheck check = sanitize_wheel_speeds(speeds, limits_.max_wheel_speed);
  if (check == CommandCheck::kRejected) {
    acknowledge(frame, AckResult::kRejected);  // keeps the old target and watchdog
    return;
  }
  target_ = speeds;
  driving_ = true;
  stamp_at_next_tick_ = !ticked_;
  command_ms_ = last_tick_ms_;
  command_duration_ms_ = command.duration_ms;
  last_command_seq_ = frame.sequence;
  flags_ = static_cast<std::uint16_t>(flags_ & ~(status::kWatchdogStop | status::kStopped | status::kClamped |
                                                 status::kDurationElapsed));
  if (check == CommandCheck::kClamped) {
    flags_ |= status::kClamped;
  }
}

void RobotCore::handle_stop(const Frame& frame) {
  StopCommand command;
  if (!unpack(frame.payload, frame.payload_length, command)) {
    return;
  }
  target_ = WheelSpeeds{};
  driving_ = false;
  last_command_seq_ = frame.sequence;
  flags_ |= status::kStopped;
  acknowledge(frame, AckResult::kAccepted);
}

void RobotCore::handle_param_set(const Frame& frame) {
  ParamSet params;
  if (!unpack(frame.payload, frame.payload_length, params)) {
    return;
  }
  const bool valid = std::isfinite(params.max_wheel_speed) && params.max_wheel_speed > 0.0f &&
                     std::isfinite(params.max_acceleration) && params.max_acceleration > 0.0f &&
                     params.watchdog_timeout_ms > 0;
  if (!valid) {
    acknowledge(frame, AckResult::kRejected);
    return;
  }
  MotionLimits next{params.max_wheel_speed, params.max_acceleration, params.watchdog_timeout_ms};
  bool clamped = false;
  if (next.max_wheel_speed > config_.max_wheel_speed) {
    next.max_wheel_speed = config_.max_wheel_speed;
    clamped = true;
  }
  if (next.max_acceleration > config_.max_acceleration) {
    next.max_acceleration = config_.max_acceleration;
    clamped = true;
  } else if (next.max_acceleration < kMinAcceleration && kMinAcceleration <= config_.max_acceleration) {
    next.max_acceleration = kMinAcceleration;
    clamped = true;
  }
  if (next.watchdog_timeout_ms < kMinWatchdogTimeoutMs) {
    next.watchdog_timeout_ms = kMinWatchdogTimeoutMs;
    clamped = true;
  } else if (next.watchdog_timeout_ms > kMaxWatchdogTimeoutMs) {
    next.watchdog_timeout_ms = kMaxWatchdogTimeoutMs;
    clamped = true;
  }
  limits_ = next;
  last_command_seq_ = frame.sequence;
  // A lower speed limit applies to the command already running.
  if (sanitize_wheel_speeds(target_, limits_.max_wheel_speed) == CommandCheck::kClamped) {
    flags_ |= status::kClamped;
  }
  acknowledge(frame, clamped ? AckResult::kClamped : AckResult::kAccepted);
}

void RobotCore::acknowledge(const Frame& frame, AckResult result) {
  Acknowledgement ack;
  ack.message_id = frame.message_id;
  ack.sequence = frame.sequence;
  ack.result = static_cast<std::uint8_t>(result);
  send(ack);
}

WheelSpeeds RobotCore::tick(std::uint32_t now_ms, const RobotSensors& sensors) {
  const float dt = ticked_ ? static_cast<float>(now_ms - last_tick_ms_) * 0.001f : 0.0f;
  if (stamp_at_next_tick_) {
    command_ms_ = now_ms;
    stamp_at_next_tick_ = false;
  }
  ticked_ = true;
  last_tick_ms_ = now_ms;

  if (driving_) {
    const std::uint32_t elapsed = now_ms - command_ms_;
    if (elapsed >= limits_.watchdog_timeout_ms) {
      target_ = WheelSpeeds{};
      driving_ = false;
      flags_ |= status::kWatchdogStop;
    } else if (command_duration_ms_ != 0 && elapsed >= command_duration_ms_) {
      target_ = WheelSpeeds{};
      driving_ = false;
      flags_ |= status::kDurationElapsed;
    }
  }
  output_ = limit_acceleration(output_, target_, limits_.max_acceleration, dt);

  odometry_.update(sensors.left_ticks, sensors.right_ticks);

  if (config_.telemetry_period_ms != 0 &&
      (!telemetry_sent_ || now_ms - telemetry_ms_ >= config_.telemetry_period_ms)) {
    telemetry_sent_ = true;
    telemetry_ms_ = now_ms;
    send_telemetry(sensors);
  }
  return output_;
}

std::uint16_t RobotCore::status() const {
  std::uint16_t bits = flags_;
  if (!same(output_, target_)) {
    bits |= status::kAccelerating;
  }
  if (decoder_.signing().enabled()) {
    bits |= status::kSigning;
  }
  if (heartbeat_seen_ && last_tick_ms_ - heartbeat_ms_ < kHostAliveWindowMs) {
    bits |= status::kHostAlive;
  }
  if (tx_dropped_ != 0) {
    bits |= status::kTxOverflow;
  }
  return bits;
}

void RobotCore::send_telemetry(const RobotSensors& sensors) {
  Telemetry telemetry;
  telemetry.time_ms = last_tick_ms_;
  telemetry.left_ticks = sensors.left_ticks;
  telemetry.right_ticks = sensors.right_ticks;
  telemetry.x = odometry_.pose().x;
  telemetry.y = odometry_.pose().y;
  telemetry.theta = odometry_.pose().theta;
  telemetry.left_speed = output_.left;
  telemetry.right_speed = output_.right;
  telemetry.battery_mv = sensors.battery_mv;
  telemetry.status = status();
  const std::uint32_t rejected = counters().rejected();
  telemetry.rx_errors = static_cast<std::uint16_t>(rejected > 0xFFFFu ? 0xFFFFu : rejected);
  telemetry.last_command_seq = last_command_seq_;
  send(telemetry);
}

std::uint64_t RobotCore::signing_clock() const {
  // The robot has no calendar clock: it runs on from the PC's newest
  // accepted timestamp. The writer still makes every timestamp strictly
  // larger than the one before.
  if (!clock_synced_) {
    return 0;
  }
  return clock_timestamp_ + static_cast<std::uint64_t>(last_tick_ms_ - clock_ms_) * kSigningTicksPerMs;
}

bool RobotCore::next_tx_byte(std::uint8_t& byte) {
  if (tx_frame_remaining_ == 0 && tx_.size() != 0) {
    tx_frame_remaining_ = frame_size(tx_.peek(offset::kLength), (tx_.peek(offset::kIncompatFlags) & kIncompatSigned) != 0);
  }
  if (!tx_.pop(byte)) {
    return false;
  }
  --tx_frame_remaining_;
  return true;
}

std::size_t RobotCore::next_tx_frame(std::uint8_t* out, std::size_t capacity) {
  if (tx_.size() == 0) {
    return 0;
  }
  const std::size_t size = tx_frame_remaining_ != 0
                               ? tx_frame_remaining_
                               : frame_size(tx_.peek(offset::kLength), (tx_.peek(offset::kIncompatFlags) & kIncompatSigned) != 0);
  if (size > capacity) {
    return 0;
  }
  for (std::size_t i = 0; i < size; ++i) {
    tx_.pop(out[i]);
  }
  tx_frame_remaining_ = 0;
  return size;
}

}  // namespace terraclean::firmware
