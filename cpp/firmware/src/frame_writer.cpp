// Frame encoding; layout in frame.hpp, signing in signing.hpp.

#include "terraclean/firmware/frame_writer.hpp"

#include "terraclean/firmware/byte_order.hpp"

namespace terraclean::firmware {

void FrameWriter::enable_signing(const SigningKey& key, std::uint8_t link_id) {
  signing_ = true;
  key_ = key;
  link_id_ = link_id;
}

std::size_t FrameWriter::write(std::uint8_t message_id, const std::uint8_t* payload, std::size_t length,
                               std::uint64_t timestamp, std::uint8_t* out, std::size_t capacity) {
  const MessageInfo* info = find_message(message_id);
  if (info == nullptr || length != info->payload_size) {
    return 0;
  }
  const std::size_t size = frame_size(length, signing_);
  if (size > capacity) {
    return 0;
  }
  out[offset::kStart] = kStartByte;
  out[offset::kLength] = static_cast<std::uint8_t>(length);
  out[offset::kIncompatFlags] = signing_ ? kIncompatSigned : 0;
  out[offset::kCompatFlags] = 0;
  out[offset::kSequence] = sequence_;
  out[offset::kSystemId] = system_id_;
  out[offset::kMessageId] = message_id;
  for (std::size_t i = 0; i < length; ++i) {
    out[offset::kPayload + i] = payload[i];
  }
  put_u16(out + kHeaderSize + length, frame_checksum(out, length, info->crc_extra));
  if (signing_) {
    std::uint64_t stamp = timestamp & kMaxSigningTimestamp;
    if (stamp <= last_timestamp_) {
      stamp = last_timestamp_ + 1;
    }
    last_timestamp_ = stamp;
    const std::size_t signed_length = kHeaderSize + length + kChecksumSize;
    std::uint8_t* trailer = out + signed_length;
    trailer[0] = link_id_;
    put_u48(trailer + 1, stamp);
    compute_signature(key_, out, signed_length, link_id_, stamp, trailer + 7);
  }
  sequence_ = static_cast<std::uint8_t>(sequence_ + 1);
  return size;
}

}  // namespace terraclean::firmware
