// The byte-at-a-time frame decoder; layout in frame.hpp.

#include "terraclean/firmware/frame_decoder.hpp"

#include <cstring>

#include "terraclean/firmware/byte_order.hpp"
#include "terraclean/firmware/messages.hpp"

namespace terraclean::firmware {

DecodeStatus FrameDecoder::push(std::uint8_t byte) {
  if (size_ == sizeof buffer_) {
    // Unreachable: every call that leaves bytes behind consumed one first.
    drop_front(1);
    ++counters_.garbage_bytes;
    parsed_ = 0;
    expected_ = 0;
  }
  buffer_[size_++] = byte;
  return advance();
}

DecodeStatus FrameDecoder::poll() { return advance(); }

DecodeStatus FrameDecoder::advance() {
  while (parsed_ < size_) {
    const std::size_t at = parsed_;
    const std::uint8_t byte = buffer_[at];
    if (at == offset::kStart) {
      if (byte != kStartByte) {
        drop_front(1);
        ++counters_.garbage_bytes;
        continue;
      }
      parsed_ = 1;
      continue;
    }
    parsed_ = at + 1;
    switch (at) {
      case offset::kLength:
        if (byte > kMaxPayload) {
          return reject(DecodeStatus::kBadLength);
        }
        break;
      case offset::kIncompatFlags:
        if ((byte & static_cast<std::uint8_t>(~kIncompatKnown)) != 0) {
          return reject(DecodeStatus::kBadFlags);
        }
        break;
      case offset::kMessageId: {
        const MessageInfo* info = find_message(byte);
        if (info == nullptr) {
          return reject(DecodeStatus::kUnknownMessage);
        }
        const std::uint8_t length = buffer_[offset::kLength];
        if (length != info->payload_size) {
          return reject(DecodeStatus::kBadLength);
        }
        crc_extra_ = info->crc_extra;
        expected_ = frame_size(length, (buffer_[offset::kIncompatFlags] & kIncompatSigned) != 0);
        break;
      }
      default:
        break;
    }
    if (expected_ != 0 && parsed_ == expected_) {
      return finish_candidate();
    }
  }
  return DecodeStatus::kNeedMore;
}

DecodeStatus FrameDecoder::finish_candidate() {
  const std::size_t length = buffer_[offset::kLength];
  const std::size_t signed_length = kHeaderSize + length + kChecksumSize;
  if (get_u16(buffer_ + kHeaderSize + length) != frame_checksum(buffer_, length, crc_extra_)) {
    return reject(DecodeStatus::kBadCrc);
  }
  const std::uint8_t system_id = buffer_[offset::kSystemId];
  const bool is_signed = (buffer_[offset::kIncompatFlags] & kIncompatSigned) != 0;
  if (verifier_.enabled()) {
    if (!is_signed) {
      return refuse_whole_frame(DecodeStatus::kUnsigned);
    }
    switch (verifier_.check(buffer_, signed_length, system_id)) {
      case SignatureCheck::kAccepted:
        break;
      case SignatureCheck::kBadSignature:
      case SignatureCheck::kNoStreamSlot:
        return refuse_whole_frame(DecodeStatus::kBadSignature);
      case SignatureCheck::kReplayed:
      case SignatureCheck::kTooOld:
        return refuse_whole_frame(DecodeStatus::kReplayed);
    }
  }

  frame_.payload_length = static_cast<std::uint8_t>(length);
  frame_.incompat_flags = buffer_[offset::kIncompatFlags];
  frame_.compat_flags = buffer_[offset::kCompatFlags];
  frame_.sequence = buffer_[offset::kSequence];
  frame_.system_id = system_id;
  frame_.message_id = buffer_[offset::kMessageId];
  std::memcpy(frame_.payload, buffer_ + offset::kPayload, length);
  frame_.is_signed = is_signed;
  frame_.link_id = is_signed ? buffer_[signed_length] : 0;
  frame_.timestamp = is_signed ? get_u48(buffer_ + signed_length + 1) : 0;
  track_sequence(system_id, frame_.sequence);
  ++counters_.frames_ok;

  drop_front(expected_);
  parsed_ = 0;
  expected_ = 0;
  return DecodeStatus::kFrame;
}

DecodeStatus FrameDecoder::reject(DecodeStatus why) {
  switch (why) {
    case DecodeStatus::kBadCrc:
      ++counters_.bad_crc;
      break;
    case DecodeStatus::kBadLength:
      ++counters_.bad_length;
      break;
    case DecodeStatus::kBadFlags:
      ++counters_.bad_flags;
      break;
    case DecodeStatus::kUnknownMessage:
      ++counters_.unknown_message;
      break;
    default:
      break;
  }
  // A false start: rescan from the byte after it.
  drop_front(1);
  parsed_ = 0;
  expected_ = 0;
  return why;
}

DecodeStatus FrameDecoder::refuse_whole_frame(DecodeStatus why) {
  // The checksum held, so the framing is right: skip the whole frame.
  if (why == DecodeStatus::kUnsigned) {
    ++counters_.unsigned_refused;
  } else if (why == DecodeStatus::kReplayed) {
    ++counters_.replayed;
  } else {
    ++counters_.bad_signature;
  }
  drop_front(expected_);
  parsed_ = 0;
  expected_ = 0;
  return why;
}

void FrameDecoder::drop_front(std::size_t count) {
  if (count >= size_) {
    size_ = 0;
    return;
  }
  std::memmove(buffer_, buffer_ + count, size_ - count);
  size_ -= count;
}

void FrameDecoder::track_sequence(std::uint8_t system_id, std::uint8_t sequence) {
  Peer* free_slot = nullptr;
  for (Peer& peer : peers_) {
    if (peer.used && peer.system_id == system_id) {
      // Frames between the last one and this one, modulo 256.
      counters_.sequence_lost += static_cast<std::uint8_t>(sequence - peer.last_sequence - 1);
      peer.last_sequence = sequence;
      return;
    }
    if (!peer.used && free_slot == nullptr) {
      free_slot = &peer;
    }
  }
  if (free_slot != nullptr) {
    free_slot->used = true;
    free_slot->system_id = system_id;
    free_slot->last_sequence = sequence;
  }
}

}  // namespace terraclean::firmware
