#pragma once
/// The PC end of the robot link: sends commands and receives telemetry and
/// acknowledgements over any Link, with the firmware's codec (the same
/// FrameWriter and FrameDecoder that run on the robot).

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <variant>

#include "terraclean/firmware/frame_decoder.hpp"
#include "terraclean/firmware/frame_writer.hpp"
#include "terraclean/firmware/messages.hpp"
#include "terraclean/firmware/signing.hpp"
#include "terraclean/link/link.hpp"

namespace terraclean::link {

/// System id of the PC in the frames it sends (MAVLink's ground-station
/// convention).
inline constexpr std::uint8_t kPcSystemId = 255;

struct ConnectionConfig {
  /// The PC's system id.
  std::uint8_t system_id = kPcSystemId;
  /// With a key: sign every frame sent and require signed frames back.
  std::optional<firmware::SigningKey> signing_key;
  /// Link id carried in this end's signatures.
  std::uint8_t link_id = 0;
};

/// A message from the robot.
using RobotMessage = std::variant<firmware::Telemetry, firmware::Acknowledgement, firmware::Heartbeat>;

/// A received message with its frame header.
struct ReceivedMessage {
  RobotMessage message;
  std::uint8_t system_id = 0;
  std::uint8_t sequence = 0;
};

class RobotConnection {
 public:
  explicit RobotConnection(std::unique_ptr<Link> link, const ConnectionConfig& config = {});

  /// Sends `message` in one frame; returns its sequence number. Throws
  /// LinkError.
  template <class Message>
  std::uint8_t send(const Message& message) {
    std::uint8_t bytes[firmware::kMaxFrameSize];
    const std::uint8_t sequence = writer_.next_sequence();
    const std::size_t size = writer_.write(message, clock_(), bytes, sizeof bytes);
    send_frame(bytes, size);
    return sequence;
  }

  /// Wheel speeds [m/s] held for `duration_ms` [ms] (0: until the robot's
  /// watchdog). Returns the sequence number.
  std::uint8_t send_wheel_speeds(float left, float right, std::uint16_t duration_ms = 0);
  std::uint8_t send_stop(firmware::StopReason reason = firmware::StopReason::kRequested);

  /// Waits up to `timeout` [ms] for the next message from the robot.
  /// Frames that fail their checks are counted in counters() and skipped.
  std::optional<ReceivedMessage> receive(std::chrono::milliseconds timeout);

  const firmware::LinkCounters& counters() const { return decoder_.counters(); }
  Link& link() { return *link_; }

  /// Replaces the signing clock (default: signing_timestamp_now), e.g. for
  /// tests in simulated time. Returns timestamps [10 us since 2015].
  void set_clock(std::uint64_t (*clock)()) { clock_ = clock; }

 private:
  void send_frame(const std::uint8_t* bytes, std::size_t size);
  void take(const firmware::Frame& frame);

  std::unique_ptr<Link> link_;
  firmware::FrameWriter writer_;
  firmware::FrameDecoder decoder_;
  std::deque<ReceivedMessage> inbox_;
  std::uint64_t (*clock_)();
};

}  // namespace terraclean::link
