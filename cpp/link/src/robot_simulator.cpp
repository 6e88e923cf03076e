// The firmware's RobotCore driving the simulator's robot.

#include "terraclean/link/robot_simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "terraclean/firmware/messages.hpp"

namespace terraclean::link {

namespace {

/// Encoder count of a wheel's travel [m]: free running, wrapping as a 32-bit counter does.
std::int32_t ticks_of(double travel, float ticks_per_metre) {
  const long long count = std::llround(travel * static_cast<double>(ticks_per_metre));
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<unsigned long long>(count)));
}

const firmware::RobotConfig& validated(const firmware::RobotConfig& config) {
  if (!firmware::is_valid(config)) {
    throw std::invalid_argument("robot configuration out of range: wheel base " + std::to_string(config.wheel_base) +
                                " m, max wheel speed " + std::to_string(config.max_wheel_speed) +
                                " m/s, max acceleration " + std::to_string(config.max_acceleration) +
                                " m/s^2, watchdog " + std::to_string(config.watchdog_timeout_ms) + " ms");
  }
  return config;
}

}  // namespace

firmware::RobotConfig robot_config_for(const scenario::Robot& robot) {
  firmware::RobotConfig config;
  config.wheel_base = static_cast<float>(robot.wheel_base);
  config.max_wheel_speed = static_cast<float>(robot.max_speed);
  config.max_acceleration = static_cast<float>(robot.max_acceleration);
  return config;
}

RobotSimulator::RobotSimulator(const scenario::Scenario& scenario, const RobotSimulatorOptions& options)
    : simulator_(scenario, options.sim),
      config_(options.robot.value_or(robot_config_for(scenario.robot))),
      core_(validated(config_)) {
  if (options.signing_key) {
    core_.enable_signing(*options.signing_key, options.link_id);
    monitor_.signing().enable(*options.signing_key);
  }
  sensors_.battery_mv = options.battery_mv;
}

std::uint32_t RobotSimulator::now_ms() const {
  return static_cast<std::uint32_t>(std::llround(simulator_.time() * 1000.0) & 0xFFFFFFFFll);
}

void RobotSimulator::note_frame(const firmware::Frame& frame, std::chrono::steady_clock::time_point received) {
  switch (static_cast<firmware::MessageId>(frame.message_id)) {
    case firmware::MessageId::kWheelSpeed: {
      firmware::WheelSpeedCommand command;
      if (!firmware::unpack(frame.payload, frame.payload_length, command) || !std::isfinite(command.left) ||
          !std::isfinite(command.right)) {
        return;  // the core rejects it too
      }
      CommandRecord record;
      record.sequence = frame.sequence;
      record.left = command.left;
      record.right = command.right;
      record.stamp = ticked_ ? last_tick_time_ : simulator_.time();
      record.received = received;
      pending_.push_back(record);
      ++wheel_commands_;
      break;
    }
    case firmware::MessageId::kStop:
      ++stop_commands_;
      break;
    case firmware::MessageId::kHeartbeat:
      ++heartbeats_;
      break;
    case firmware::MessageId::kParamSet:
      ++parameter_sets_;
      break;
    default:
      break;
  }
}

void RobotSimulator::receive(std::span<const std::uint8_t> bytes) {
  const auto received = std::chrono::steady_clock::now();
  for (const std::uint8_t byte : bytes) {
    core_.receive_byte(byte);
    firmware::DecodeStatus status = monitor_.push(byte);
    for (;;) {
      if (status == firmware::DecodeStatus::kFrame) {
        note_frame(monitor_.frame(), received);
      }
      if (!monitor_.has_backlog()) {
        break;
      }
      status = monitor_.poll();
    }
  }
}

void RobotSimulator::step() {
  const double now = simulator_.time();
  const firmware::WheelSpeeds out = core_.tick(now_ms(), sensors_);
  const auto applied = std::chrono::steady_clock::now();
  for (CommandRecord& record : pending_) {
    record.applied = applied;
    last_command_ = record;
    if (observer_) {
      observer_(record);
    }
  }
  pending_.clear();
  last_tick_time_ = now;
  ticked_ = true;

  const bool watchdog_on = (core_.status() & firmware::status::kWatchdogStop) != 0;
  if (watchdog_on && !watchdog_was_on_) {
    watchdog_stops_.push_back({last_command_ ? last_command_->stamp : -1.0, now, -1.0});
  }
  if (watchdog_on && !watchdog_stops_.empty() && watchdog_stops_.back().wheels_zero < 0.0 && out.left == 0.0f &&
      out.right == 0.0f) {
    watchdog_stops_.back().wheels_zero = now;
  }
  watchdog_was_on_ = watchdog_on;

  simulator_.step({out.left, out.right});
  const sim::WheelCommand reached = simulator_.robot().wheels;
  left_travel_ += reached.left * simulator_.time_step();
  right_travel_ += reached.right * simulator_.time_step();
  sensors_.left_ticks = ticks_of(left_travel_, config_.ticks_per_metre);
  sensors_.right_ticks = ticks_of(right_travel_, config_.ticks_per_metre);
}

std::size_t RobotSimulator::next_frame(std::uint8_t* out, std::size_t capacity) {
  const std::size_t size = core_.next_tx_frame(out, capacity);
  if (size > firmware::offset::kMessageId &&
      out[firmware::offset::kMessageId] == static_cast<std::uint8_t>(firmware::MessageId::kTelemetry)) {
    ++telemetry_sent_;
  }
  return size;
}

}  // namespace terraclean::link
