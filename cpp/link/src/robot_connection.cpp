// The PC end of the robot link.

#include "terraclean/link/robot_connection.hpp"

#include <array>

#include "terraclean/link/signing_clock.hpp"

namespace terraclean::link {
namespace {

std::uint64_t wall_clock() { return signing_timestamp_now(); }

}  // namespace

RobotConnection::RobotConnection(std::unique_ptr<Link> link, const ConnectionConfig& config)
    : link_(std::move(link)), writer_(config.system_id), clock_(&wall_clock) {
  if (!link_) {
    throw LinkError("RobotConnection needs a link, got none");
  }
  if (config.signing_key) {
    writer_.enable_signing(*config.signing_key, config.link_id);
    decoder_.signing().enable(*config.signing_key);
  }
}

std::uint8_t RobotConnection::send_wheel_speeds(float left, float right, std::uint16_t duration_ms) {
  firmware::WheelSpeedCommand command;
  command.left = left;
  command.right = right;
  command.duration_ms = duration_ms;
  return send(command);
}

std::uint8_t RobotConnection::send_stop(firmware::StopReason reason) {
  firmware::StopCommand command;
  command.reason = static_cast<std::uint8_t>(reason);
  return send(command);
}

void RobotConnection::send_frame(const std::uint8_t* bytes, std::size_t size) {
  if (size == 0) {
    throw LinkError(link_->describe() + ": message could not be encoded");
  }
  link_->send(std::span<const std::uint8_t>(bytes, size));
}

void RobotConnection::take(const firmware::Frame& frame) {
  ReceivedMessage received{firmware::Heartbeat{}, frame.system_id, frame.sequence};
  switch (static_cast<firmware::MessageId>(frame.message_id)) {
    case firmware::MessageId::kTelemetry: {
      firmware::Telemetry telemetry;
      if (firmware::unpack(frame.payload, frame.payload_length, telemetry)) {
        received.message = telemetry;
        inbox_.push_back(received);
      }
      break;
    }
    case firmware::MessageId::kAck: {
      firmware::Acknowledgement ack;
      if (firmware::unpack(frame.payload, frame.payload_length, ack)) {
        received.message = ack;
        inbox_.push_back(received);
      }
      break;
    }
    case firmware::MessageId::kHeartbeat: {
      firmware::Heartbeat heartbeat;
      if (firmware::unpack(frame.payload, frame.payload_length, heartbeat)) {
        received.message = heartbeat;
        inbox_.push_back(received);
      }
      break;
    }
    default:
      break;  // PC-to-robot messages (an echo): ignored
  }
}

std::optional<ReceivedMessage> RobotConnection::receive(std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + timeout;
  std::array<std::uint8_t, 512> bytes{};
  while (inbox_.empty()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    const std::size_t count = link_->receive(bytes, left.count() < 0 ? std::chrono::milliseconds(0) : left);
    for (std::size_t i = 0; i < count; ++i) {
      firmware::DecodeStatus status = decoder_.push(bytes[i]);
      for (;;) {
        if (status == firmware::DecodeStatus::kFrame) {
          take(decoder_.frame());
        }
        if (!decoder_.has_backlog()) {
          break;
        }
        status = decoder_.poll();
      }
    }
    if (count == 0 && Clock::now() >= deadline) {
      break;
    }
  }
  if (inbox_.empty()) {
    return std::nullopt;
  }
  ReceivedMessage next = inbox_.front();
  inbox_.pop_front();
  return next;
}

}  // namespace terraclean::link
