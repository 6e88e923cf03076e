// The executive's RobotDriver over the robot link.

#include "terraclean/link/link_robot_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <variant>

namespace terraclean::link {

namespace {

using Clock = LinkRobotDriver::Clock;

Clock::duration seconds(double value) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(value));
}

/// How long one STOP waits for its acknowledgement.
constexpr auto kStopAckWait = std::chrono::milliseconds(50);
/// Heartbeat interval while waiting for the robot's first telemetry.
constexpr auto kHelloInterval = std::chrono::milliseconds(100);

}  // namespace

LinkRobotDriver::LinkRobotDriver(RobotConnection& connection, const LinkDriverConfig& config)
    : connection_(connection), config_(config), created_(Clock::now()), last_heartbeat_(created_) {
  if (!(std::isfinite(config.period) && config.period > 0.0)) {
    throw std::invalid_argument("control period must be > 0 s, got " + std::to_string(config.period));
  }
  if (!(std::isfinite(config.link_timeout) && config.link_timeout > 0.0)) {
    throw std::invalid_argument("link timeout must be > 0 s, got " + std::to_string(config.link_timeout));
  }
  if (!(std::isfinite(config.heartbeat_period) && config.heartbeat_period >= 0.0)) {
    throw std::invalid_argument("heartbeat period must be >= 0 s, got " + std::to_string(config.heartbeat_period));
  }
}

LinkRobotDriver::~LinkRobotDriver() {
  if (stopped_) {
    return;
  }
  try {
    stop(firmware::StopReason::kShutdown);
  } catch (...) {
    // The link is gone: the robot's watchdog stops it.
  }
}

void LinkRobotDriver::take(const ReceivedMessage& received) {
  if (const auto* telemetry = std::get_if<firmware::Telemetry>(&received.message)) {
    ++health_.telemetry_received;
    health_.last_telemetry = *telemetry;
    last_telemetry_ = Clock::now();
    telemetry_seen_ = true;
  } else if (const auto* ack = std::get_if<firmware::Acknowledgement>(&received.message)) {
    ++health_.acknowledgements;
    if (ack->message_id == static_cast<std::uint8_t>(firmware::MessageId::kWheelSpeed) &&
        ack->result == static_cast<std::uint8_t>(firmware::AckResult::kRejected)) {
      ++health_.commands_rejected;
    }
    if (awaited_stop_ && ack->message_id == static_cast<std::uint8_t>(firmware::MessageId::kStop) &&
        ack->sequence == *awaited_stop_) {
      stop_acknowledged_ = true;
    }
  }
}

void LinkRobotDriver::receive_until(Clock::time_point deadline, const std::function<bool()>& until) {
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    // Wait in whole milliseconds, then spin out the rest of the last one.
    const std::optional<ReceivedMessage> received =
        connection_.receive(left.count() > 0 ? left : std::chrono::milliseconds(0));
    if (received) {
      take(*received);
      if (until && until()) {
        return;
      }
      continue;
    }
    if (Clock::now() >= deadline) {
      return;
    }
  }
}

void LinkRobotDriver::poll() { receive_until(Clock::now()); }

void LinkRobotDriver::drive(const control::WheelSpeeds& wheels) {
  const Clock::time_point now = Clock::now();
  // period_end_ is when this command's period was due to begin: the end of
  // the last one. A caller whose work between two drives took longer than a
  // whole period has missed it: the schedule starts afresh from now.
  if (!period_started_) {
    period_started_ = true;
    period_end_ = now;
  } else if (now >= period_end_ + seconds(config_.period)) {
    ++health_.overruns;
    period_end_ = now;
  }
  if (config_.heartbeat_period > 0.0 && now - last_heartbeat_ >= seconds(config_.heartbeat_period)) {
    firmware::Heartbeat heartbeat;
    heartbeat.uptime_ms = static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::milliseconds>(now - created_).count() & 0xFFFFFFFF);
    connection_.send(heartbeat);
    ++health_.heartbeats_sent;
    last_heartbeat_ = now;
  }
  SentCommand sent;
  sent.left = static_cast<float>(wheels.left);
  sent.right = static_cast<float>(wheels.right);
  sent.sent = Clock::now();
  sent.sequence = connection_.send_wheel_speeds(sent.left, sent.right, config_.command_duration_ms);
  ++health_.commands_sent;
  stopped_ = false;
  if (observer_) {
    observer_(sent);
  }
  period_end_ += seconds(config_.period);
  receive_until(period_end_);
}

bool LinkRobotDriver::wait_for_robot(std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  const std::uint64_t before = health_.telemetry_received;
  while (health_.telemetry_received == before && Clock::now() < deadline) {
    firmware::Heartbeat heartbeat;
    heartbeat.uptime_ms = static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - created_).count() & 0xFFFFFFFF);
    connection_.send(heartbeat);
    ++health_.heartbeats_sent;
    last_heartbeat_ = Clock::now();
    const Clock::time_point next = std::min(deadline, Clock::now() + kHelloInterval);
    receive_until(next, [&] { return health_.telemetry_received != before; });
  }
  return health_.telemetry_received != before;
}

bool LinkRobotDriver::stop(firmware::StopReason reason, int attempts) {
  stop_acknowledged_ = false;
  for (int attempt = 0; attempt < attempts && !stop_acknowledged_; ++attempt) {
    awaited_stop_ = connection_.send_stop(reason);
    ++health_.stops_sent;
    receive_until(Clock::now() + kStopAckWait, [&] { return stop_acknowledged_; });
  }
  awaited_stop_.reset();
  stopped_ = true;
  period_started_ = false;
  return stop_acknowledged_;
}

double LinkRobotDriver::since_telemetry() const {
  const Clock::time_point since = telemetry_seen_ ? last_telemetry_ : created_;
  return std::chrono::duration<double>(Clock::now() - since).count();
}

}  // namespace terraclean::link
