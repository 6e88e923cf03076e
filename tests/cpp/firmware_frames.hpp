#pragma once
// Helpers for the firmware and link tests: encode messages into byte
// vectors, feed byte vectors to a decoder, hex text.

#include <cstdint>
#include <string>
#include <vector>

#include "terraclean/firmware/frame_decoder.hpp"
#include "terraclean/firmware/frame_writer.hpp"

namespace terraclean::test {

using Bytes = std::vector<std::uint8_t>;

template <class Message>
Bytes encode(firmware::FrameWriter& writer, const Message& message, std::uint64_t timestamp = 0) {
  Bytes bytes(firmware::kMaxFrameSize);
  bytes.resize(writer.write(message, timestamp, bytes.data(), bytes.size()));
  return bytes;
}

/// Every status the decoder reports while eating `bytes` (kNeedMore left out),
/// draining its backlog after each byte.
inline std::vector<firmware::DecodeStatus> feed(firmware::FrameDecoder& decoder, const Bytes& bytes,
                                                std::vector<firmware::Frame>* frames = nullptr) {
  std::vector<firmware::DecodeStatus> events;
  const auto note = [&](firmware::DecodeStatus status) {
    if (status == firmware::DecodeStatus::kNeedMore) {
      return;
    }
    events.push_back(status);
    if (status == firmware::DecodeStatus::kFrame && frames != nullptr) {
      frames->push_back(decoder.frame());
    }
  };
  for (std::uint8_t byte : bytes) {
    note(decoder.push(byte));
    while (decoder.has_backlog()) {
      note(decoder.poll());
    }
  }
  return events;
}

/// SplitMix64: a small deterministic random source for these tests.
class TestRandom {
 public:
  explicit TestRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  std::uint8_t byte() { return static_cast<std::uint8_t>(next() >> 56); }

 private:
  std::uint64_t state_;
};

inline std::string hex(const Bytes& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (i != 0) {
      text += ' ';
    }
    text += digits[bytes[i] >> 4];
    text += digits[bytes[i] & 0xF];
  }
  return text;
}

inline Bytes concat(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace terraclean::test
