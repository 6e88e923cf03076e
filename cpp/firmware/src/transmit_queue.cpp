// The robot's transmit ring.

#include "terraclean/firmware/transmit_queue.hpp"

namespace terraclean::firmware {

bool TransmitQueue::push(const std::uint8_t* bytes, std::size_t size) {
  if (size > free_space()) {
    return false;
  }
  for (std::size_t i = 0; i < size; ++i) {
    bytes_[(head_ + size_ + i) % kTransmitQueueSize] = bytes[i];
  }
  size_ += size;
  return true;
}

bool TransmitQueue::pop(std::uint8_t& byte) {
  if (size_ == 0) {
    return false;
  }
  byte = bytes_[head_];
  head_ = (head_ + 1) % kTransmitQueueSize;
  --size_;
  return true;
}

}  // namespace terraclean::firmware
