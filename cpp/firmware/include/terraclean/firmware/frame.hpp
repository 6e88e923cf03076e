#pragma once
/// The frame layout of the terraclean robot link, modelled on MAVLink 2.
/// All multi-byte fields are little endian. See docs/protocol.md.
///
///   offset  size  field
///   0       1     start byte, kStartByte (0xD5)
///   1       1     payload length L [bytes], 0..kMaxPayload
///   2       1     incompatibility flags: bit 0 (kIncompatSigned) = signed;
///                 any other bit set makes the frame unreadable (rejected)
///   3       1     compatibility flags, ignored by readers (send 0)
///   4       1     sequence number, per sender, wraps 255 -> 0
///   5       1     system id of the sender (robot 1, PC 255 by default)
///   6       1     message id
///   7       L     payload
///   7+L     2     CRC-16/MCRF4XX over bytes 1 .. 6+L, then the message's
///                 CRC-extra byte
///   9+L     13    signature trailer, only if bit 0 of byte 2 is set:
///                 link id (1), timestamp (6), signature (6); see signing.hpp

#include <cstddef>
#include <cstdint>

#include "terraclean/firmware/crc16.hpp"

namespace terraclean::firmware {

/// First byte of every frame. MAVLink 2 uses 0xFD and MAVLink 1 0xFE; 0xD5
/// keeps a MAVLink parser on the same wire from mistaking our frames, and is
/// not printable ASCII, so boot messages on a shared serial port rarely
/// contain it.
inline constexpr std::uint8_t kStartByte = 0xD5;

/// Header size, start byte to message id [bytes].
inline constexpr std::size_t kHeaderSize = 7;
/// Checksum size [bytes].
inline constexpr std::size_t kChecksumSize = 2;
/// Signature trailer size [bytes].
inline constexpr std::size_t kSignatureSize = 13;
/// Largest payload the codec accepts [bytes]. Fixed buffers are sized by it.
inline constexpr std::size_t kMaxPayload = 64;
/// Largest frame [bytes].
inline constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kChecksumSize + kSignatureSize;

/// Incompatibility flag: the frame carries a signature trailer.
inline constexpr std::uint8_t kIncompatSigned = 0x01;
/// Incompatibility flags this codec understands.
inline constexpr std::uint8_t kIncompatKnown = kIncompatSigned;

/// Byte offsets in the header.
namespace offset {
inline constexpr std::size_t kStart = 0;
inline constexpr std::size_t kLength = 1;
inline constexpr std::size_t kIncompatFlags = 2;
inline constexpr std::size_t kCompatFlags = 3;
inline constexpr std::size_t kSequence = 4;
inline constexpr std::size_t kSystemId = 5;
inline constexpr std::size_t kMessageId = 6;
inline constexpr std::size_t kPayload = 7;
}  // namespace offset

/// Size of a whole frame with a payload of `payload_length` bytes [bytes].
constexpr std::size_t frame_size(std::size_t payload_length, bool is_signed) {
  return kHeaderSize + payload_length + kChecksumSize + (is_signed ? kSignatureSize : 0);
}

/// The checksum of a frame whose header and payload start at `frame` (the
/// start byte): CRC-16/MCRF4XX over bytes 1 .. 6+L, then `crc_extra`.
constexpr std::uint16_t frame_checksum(const std::uint8_t* frame, std::size_t payload_length,
                                       std::uint8_t crc_extra) {
  const std::uint16_t crc = crc16(frame + 1, kHeaderSize - 1 + payload_length);
  return crc16_accumulate(crc, crc_extra);
}

/// A decoded frame: header fields, payload and, for a signed frame, the
/// signature's link id and timestamp.
struct Frame {
  std::uint8_t payload_length = 0;
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t message_id = 0;
  std::uint8_t payload[kMaxPayload] = {};
  /// True when the frame carried a signature trailer.
  bool is_signed = false;
  /// Link id from the signature trailer (signed frames only).
  std::uint8_t link_id = 0;
  /// Signing timestamp [10 us since 2015-01-01 00:00 UTC] (signed frames only).
  std::uint64_t timestamp = 0;
};

}  // namespace terraclean::firmware
