// Frame signatures and the receiver's stream table (MAVLink 2 signing
// rules); layout in signing.hpp.

#include "terraclean/firmware/signing.hpp"

#include "terraclean/firmware/byte_order.hpp"
#include "terraclean/firmware/sha256.hpp"

namespace terraclean::firmware {

void compute_signature(const SigningKey& key, const std::uint8_t* frame, std::size_t signed_length,
                       std::uint8_t link_id, std::uint64_t timestamp, std::uint8_t* out) {
  std::uint8_t trailer_head[7];
  trailer_head[0] = link_id;
  put_u48(trailer_head + 1, timestamp);
  Sha256 sha;
  sha.update(key.bytes, kSigningKeySize);
  sha.update(frame, signed_length);
  sha.update(trailer_head, sizeof trailer_head);
  std::uint8_t digest[Sha256::kDigestSize];
  sha.finish(digest);
  for (std::size_t i = 0; i < kSignatureHashSize; ++i) {
    out[i] = digest[i];
  }
}

void SignatureVerifier::enable(const SigningKey& key) {
  enabled_ = true;
  key_ = key;
  for (Stream& stream : streams_) {
    stream = Stream{};
  }
  newest_timestamp_ = 0;
}

void SignatureVerifier::disable() { enabled_ = false; }

SignatureCheck SignatureVerifier::check(const std::uint8_t* frame, std::size_t signed_length,
                                        std::uint8_t system_id) {
  const std::uint8_t* trailer = frame + signed_length;
  const std::uint8_t link_id = trailer[0];
  const std::uint64_t timestamp = get_u48(trailer + 1);

  std::uint8_t expected[kSignatureHashSize];
  compute_signature(key_, frame, signed_length, link_id, timestamp, expected);
  std::uint8_t difference = 0;  // compare every byte: no early exit
  for (std::size_t i = 0; i < kSignatureHashSize; ++i) {
    difference = static_cast<std::uint8_t>(difference | (expected[i] ^ trailer[7 + i]));
  }
  if (difference != 0) {
    return SignatureCheck::kBadSignature;
  }

  Stream* stream = nullptr;
  Stream* free_slot = nullptr;
  for (Stream& candidate : streams_) {
    if (candidate.used && candidate.system_id == system_id && candidate.link_id == link_id) {
      stream = &candidate;
      break;
    }
    if (!candidate.used && free_slot == nullptr) {
      free_slot = &candidate;
    }
  }
  if (stream != nullptr && timestamp <= stream->timestamp) {
    return SignatureCheck::kReplayed;
  }
  if (timestamp + kSigningWindow < newest_timestamp_) {
    return SignatureCheck::kTooOld;
  }
  if (stream == nullptr) {
    if (free_slot == nullptr) {
      return SignatureCheck::kNoStreamSlot;
    }
    stream = free_slot;
    stream->used = true;
    stream->system_id = system_id;
    stream->link_id = link_id;
  }
  stream->timestamp = timestamp;
  if (timestamp > newest_timestamp_) {
    newest_timestamp_ = timestamp;
  }
  return SignatureCheck::kAccepted;
}

}  // namespace terraclean::firmware
