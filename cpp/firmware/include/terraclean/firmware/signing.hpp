#pragma once
/// Frame signing, as in MAVLink 2 message signing. A signed frame ends in a
/// 13-byte trailer:
///
///   0  uint8   link id of the sender's link
///   1  uint48  timestamp [10 us since 2015-01-01 00:00:00 UTC], little endian
///   7  6 bytes signature: the first 6 bytes of
///              SHA-256(key[32] + header + payload + CRC + link id + timestamp)
///
/// where header + payload + CRC are the frame's bytes from the start byte up
/// to the checksum, inclusive. The receiver keeps a fixed table of streams,
/// one per (system id, link id), with the newest timestamp of each. It
/// accepts a signed frame when the signature matches, its timestamp is newer
/// than its stream's last one (so a replay, or a reordered older frame, is
/// refused) and it is not more than 60 s behind the newest timestamp seen on
/// any stream. With signing on, unsigned frames are refused.

#include <cstddef>
#include <cstdint>

namespace terraclean::firmware {

/// Size of a secret signing key [bytes].
inline constexpr std::size_t kSigningKeySize = 32;
/// Size of the truncated signature [bytes].
inline constexpr std::size_t kSignatureHashSize = 6;
/// Largest timestamp: 48 bits.
inline constexpr std::uint64_t kMaxSigningTimestamp = (std::uint64_t{1} << 48) - 1;
/// Timestamp units per second (one unit is 10 us).
inline constexpr std::uint64_t kSigningTicksPerSecond = 100000;
/// How far a stream may lag behind the newest timestamp seen: 60 s.
inline constexpr std::uint64_t kSigningWindow = 60 * kSigningTicksPerSecond;
/// Streams (system id, link id) a verifier remembers. A new stream beyond
/// this is refused until the verifier is reset.
inline constexpr std::size_t kMaxSigningStreams = 8;

/// A 32-byte shared secret.
struct SigningKey {
  std::uint8_t bytes[kSigningKeySize] = {};
};

/// Writes the 6-byte signature of a frame to `out`. `frame` starts at the
/// start byte; `signed_length` is header + payload + checksum [bytes].
void compute_signature(const SigningKey& key, const std::uint8_t* frame, std::size_t signed_length,
                       std::uint8_t link_id, std::uint64_t timestamp, std::uint8_t* out);

/// Outcome of checking a signed frame.
enum class SignatureCheck : std::uint8_t {
  kAccepted,
  /// The signature does not match the key.
  kBadSignature,
  /// Not newer than the stream's last timestamp (a replay or reordering).
  kReplayed,
  /// More than kSigningWindow behind the newest timestamp seen.
  kTooOld,
  /// A new stream, and the stream table is full.
  kNoStreamSlot,
};

/// The receiving half of signing: the key and the stream table.
class SignatureVerifier {
 public:
  /// Requires signed frames from now on, checked against `key`. Clears the
  /// stream table.
  void enable(const SigningKey& key);
  /// Accepts frames with or without signature, unchecked.
  void disable();
  bool enabled() const { return enabled_; }

  /// Checks the signed frame at `frame` (start byte first): `signed_length`
  /// bytes of header, payload and checksum, followed by the 13-byte trailer.
  /// On kAccepted the stream's timestamp advances.
  SignatureCheck check(const std::uint8_t* frame, std::size_t signed_length, std::uint8_t system_id);

  /// The newest timestamp accepted on any stream [10 us], 0 before any.
  std::uint64_t newest_timestamp() const { return newest_timestamp_; }

 private:
  struct Stream {
    bool used = false;
    std::uint8_t system_id = 0;
    std::uint8_t link_id = 0;
    std::uint64_t timestamp = 0;
  };

  bool enabled_ = false;
  SigningKey key_;
  Stream streams_[kMaxSigningStreams];
  std::uint64_t newest_timestamp_ = 0;
};

/// Unix time [us] of the signing epoch, 2015-01-01 00:00:00 UTC.
inline constexpr std::uint64_t kSigningEpochUnixMicros = 1420070400ull * 1000000ull;

/// The signing timestamp [10 us since 2015-01-01] of a Unix time [us].
constexpr std::uint64_t signing_timestamp_from_unix_micros(std::uint64_t unix_micros) {
  return unix_micros <= kSigningEpochUnixMicros ? 0 : ((unix_micros - kSigningEpochUnixMicros) / 10) & kMaxSigningTimestamp;
}

}  // namespace terraclean::firmware
