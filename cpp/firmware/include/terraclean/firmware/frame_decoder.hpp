#pragma once
/// Decoding frames one byte at a time, with fixed buffers and no reads past
/// them. The decoder hunts for the start byte, checks length, flags and
/// message id as soon as they arrive, then the checksum and (with signing
/// on) the signature. After a rejected candidate it rescans the bytes it
/// already holds from the byte after the false start, so a valid frame
/// hidden inside garbage or right after a truncated frame is still found.
///
/// One decoder serves one link (one byte stream) and counts what it saw.

#include <cstddef>
#include <cstdint>

#include "terraclean/firmware/frame.hpp"
#include "terraclean/firmware/signing.hpp"

namespace terraclean::firmware {

/// What a push or poll produced.
enum class DecodeStatus : std::uint8_t {
  /// No complete frame yet.
  kNeedMore,
  /// frame() holds a new valid frame.
  kFrame,
  /// Checksum mismatch (or the CRC-extra of a different definition).
  kBadCrc,
  /// Length above kMaxPayload, or not the size of the message.
  kBadLength,
  /// An incompatibility flag this codec does not know.
  kBadFlags,
  /// A message id this codec does not know.
  kUnknownMessage,
  /// Signing on: the signature does not match, or no stream slot is left.
  kBadSignature,
  /// Signing on: timestamp not newer than the stream's, or over 60 s old.
  kReplayed,
  /// Signing on: the frame is not signed.
  kUnsigned,
};

/// Counts of one link. Every rejected candidate frame counts once.
struct LinkCounters {
  std::uint32_t frames_ok = 0;
  std::uint32_t bad_crc = 0;
  std::uint32_t bad_length = 0;
  std::uint32_t bad_flags = 0;
  std::uint32_t unknown_message = 0;
  std::uint32_t bad_signature = 0;
  std::uint32_t replayed = 0;
  std::uint32_t unsigned_refused = 0;
  /// Frames missing from the sequence numbers of accepted frames, per sender.
  std::uint32_t sequence_lost = 0;
  /// Bytes skipped while hunting for a start byte.
  std::uint32_t garbage_bytes = 0;

  /// All rejected candidate frames.
  std::uint32_t rejected() const {
    return bad_crc + bad_length + bad_flags + unknown_message + bad_signature + replayed + unsigned_refused;
  }
};

/// Senders whose sequence numbers a decoder follows.
inline constexpr std::size_t kMaxSequencePeers = 4;

class FrameDecoder {
 public:
  /// Feeds one received byte. Returns the first event it completes. A
  /// rejection can leave bytes to rescan (has_backlog()); they are processed
  /// by the next push, or at once by poll().
  DecodeStatus push(std::uint8_t byte);

  /// Processes held bytes without new input, until one event or none left.
  DecodeStatus poll();

  /// True when held bytes are still to be (re)scanned.
  bool has_backlog() const { return parsed_ < size_; }

  /// The last frame reported as kFrame.
  const Frame& frame() const { return frame_; }

  const LinkCounters& counters() const { return counters_; }

  /// Signing policy of this link (off by default).
  SignatureVerifier& signing() { return verifier_; }
  const SignatureVerifier& signing() const { return verifier_; }

 private:
  DecodeStatus advance();
  DecodeStatus reject(DecodeStatus why);
  DecodeStatus finish_candidate();
  DecodeStatus refuse_whole_frame(DecodeStatus why);
  void drop_front(std::size_t count);
  void track_sequence(std::uint8_t system_id, std::uint8_t sequence);

  struct Peer {
    bool used = false;
    std::uint8_t system_id = 0;
    std::uint8_t last_sequence = 0;
  };

  /// Bytes of the current candidate frame (from its start byte), then any
  /// backlog not yet scanned.
  std::uint8_t buffer_[kMaxFrameSize] = {};
  std::size_t size_ = 0;
  /// Bytes of buffer_ examined as part of the current candidate.
  std::size_t parsed_ = 0;
  /// Size of the current candidate once its message id is known, else 0.
  std::size_t expected_ = 0;
  std::uint8_t crc_extra_ = 0;
  Frame frame_;
  LinkCounters counters_;
  SignatureVerifier verifier_;
  Peer peers_[kMaxSequencePeers];
};

}  // namespace terraclean::firmware
