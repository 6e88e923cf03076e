#pragma once
/// A fixed ring of bytes waiting to go out on the link. Frames are queued
/// whole or not at all, so a full queue never puts half a frame on the wire.

#include <cstddef>
#include <cstdint>

namespace terraclean::firmware {

/// Capacity of the robot's transmit queue [bytes].
inline constexpr std::size_t kTransmitQueueSize = 256;

class TransmitQueue {
 public:
  /// Appends `size` bytes; false (nothing queued) if they do not fit.
  bool push(const std::uint8_t* bytes, std::size_t size);
  /// Takes the oldest byte; false when empty.
  bool pop(std::uint8_t& byte);
  /// The byte `index` places after the oldest; index < size().
  std::uint8_t peek(std::size_t index) const { return bytes_[(head_ + index) % kTransmitQueueSize]; }
  /// Bytes queued.
  std::size_t size() const { return size_; }
  /// Bytes still free.
  std::size_t free_space() const { return kTransmitQueueSize - size_; }

 private:
  std::uint8_t bytes_[kTransmitQueueSize] = {};
  std::size_t head_ = 0;  // index of the oldest byte
  std::size_t size_ = 0;
};

}  // namespace terraclean::firmware
