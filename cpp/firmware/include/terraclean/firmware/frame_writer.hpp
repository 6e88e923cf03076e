#pragma once
/// Encoding frames: one FrameWriter per sender keeps its sequence number and,
/// with signing on, its last signing timestamp. Layout in frame.hpp.

#include <cstddef>
#include <cstdint>

#include "terraclean/firmware/frame.hpp"
#include "terraclean/firmware/messages.hpp"
#include "terraclean/firmware/signing.hpp"

namespace terraclean::firmware {

class FrameWriter {
 public:
  /// A writer for the sender with system id `system_id`.
  explicit FrameWriter(std::uint8_t system_id) : system_id_(system_id) {}

  /// Signs every frame from now on with `key`, naming link `link_id`.
  void enable_signing(const SigningKey& key, std::uint8_t link_id);
  void disable_signing() { signing_ = false; }
  bool signing() const { return signing_; }

  /// Encodes a frame of message `message_id` with `length` payload bytes into
  /// `out` (room for `capacity` bytes) and returns its size [bytes], or 0
  /// when the id is unknown, the length is not the message's size, or the
  /// frame does not fit. `timestamp` [10 us since 2015-01-01] is the
  /// sender's clock, used when signing; the trailer carries
  /// max(timestamp, last one + 1) so timestamps never repeat.
  std::size_t write(std::uint8_t message_id, const std::uint8_t* payload, std::size_t length,
                    std::uint64_t timestamp, std::uint8_t* out, std::size_t capacity);

  /// Encodes `message` (see the other overload).
  template <class Message>
  std::size_t write(const Message& message, std::uint64_t timestamp, std::uint8_t* out, std::size_t capacity) {
    std::uint8_t payload[Message::kPayloadSize];
    pack(message, payload);
    return write(static_cast<std::uint8_t>(Message::kId), payload, Message::kPayloadSize, timestamp, out,
                 capacity);
  }

  /// Sequence number the next frame will carry.
  std::uint8_t next_sequence() const { return sequence_; }
  /// Sets the sequence number of the next frame.
  void set_next_sequence(std::uint8_t sequence) { sequence_ = sequence; }
  /// Timestamp of the last signed frame [10 us], 0 before any.
  std::uint64_t last_timestamp() const { return last_timestamp_; }
  std::uint8_t system_id() const { return system_id_; }

 private:
  std::uint8_t system_id_;
  std::uint8_t sequence_ = 0;
  bool signing_ = false;
  std::uint8_t link_id_ = 0;
  SigningKey key_;
  std::uint64_t last_timestamp_ = 0;
};

}  // namespace terraclean::firmware
