#pragma once
/// SHA-256 as specified in FIPS 180-4 ("Secure Hash Standard", NIST, 2015),
/// sections 4.1.2 (functions), 4.2.2 (constants), 5.1.1 (padding),
/// 5.3.3 (initial hash value) and 6.2.2 (hash computation). Incremental, no
/// heap: 104 bytes of state. Used for the 48-bit frame signatures.

#include <cstddef>
#include <cstdint>

namespace terraclean::firmware {

class Sha256 {
 public:
  /// Size of a digest [bytes].
  static constexpr std::size_t kDigestSize = 32;
  /// Size of a message block [bytes].
  static constexpr std::size_t kBlockSize = 64;

  Sha256();

  /// Appends `size` bytes to the message.
  void update(const std::uint8_t* data, std::size_t size);

  /// Pads the message, writes the 32-byte digest to `digest` and resets the
  /// object for a new message.
  void finish(std::uint8_t* digest);

 private:
  void reset();
  void compress(const std::uint8_t* block);

  std::uint32_t state_[8];
  std::uint8_t block_[kBlockSize];
  std::size_t block_fill_ = 0;
  std::uint64_t message_bytes_ = 0;
};

}  // namespace terraclean::firmware
