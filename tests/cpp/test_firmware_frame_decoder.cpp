// The byte-at-a-time decoder: resynchronisation, truncation, rejections and
// their counters, exact sequence-loss counting.

#include <gtest/gtest.h>

#include <algorithm>

#include "firmware_frames.hpp"
#include "terraclean/firmware/byte_order.hpp"
#include "terraclean/firmware/frame_decoder.hpp"

namespace {

using namespace terraclean::firmware;
using terraclean::test::Bytes;
using terraclean::test::concat;
using terraclean::test::encode;
using terraclean::test::feed;

WheelSpeedCommand command(float left, float right) {
  WheelSpeedCommand c;
  c.left = left;
  c.right = right;
  return c;
}

std::size_t count(const std::vector<DecodeStatus>& events, DecodeStatus status) {
  return static_cast<std::size_t>(std::count(events.begin(), events.end(), status));
}

TEST(FrameDecoder, DecodesBackToBackFrames) {
  FrameWriter writer(255);
  Bytes stream;
  for (int i = 0; i < 5; ++i) {
    stream = concat(stream, encode(writer, command(0.1f * static_cast<float>(i), 0.0f)));
  }
  FrameDecoder decoder;
  std::vector<Frame> frames;
  feed(decoder, stream, &frames);
  ASSERT_EQ(frames.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(frames[static_cast<std::size_t>(i)].sequence, i);
  }
  EXPECT_EQ(decoder.counters().frames_ok, 5u);
  EXPECT_EQ(decoder.counters().sequence_lost, 0u);
  EXPECT_EQ(decoder.counters().rejected(), 0u);
}

TEST(FrameDecoder, ResynchronisesAfterGarbageFullOfStartBytes) {
  FrameWriter writer(255);
  Bytes stream;
  for (int round = 0; round < 50; ++round) {
    Bytes garbage;
    const std::size_t length = static_cast<std::size_t>(round * 7 % 120);
    for (std::size_t i = 0; i < length; ++i) {
      // Many start bytes and plausible lengths make false starts.
      garbage.push_back(i % 3 == 0 ? kStartByte : static_cast<std::uint8_t>((round * 31 + i * 17) & 0xFF));
    }
    stream = concat(stream, garbage);
    stream = concat(stream, encode(writer, command(static_cast<float>(round), 1.0f)));
  }
  FrameDecoder decoder;
  std::vector<Frame> frames;
  feed(decoder, stream, &frames);
  ASSERT_EQ(frames.size(), 50u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    WheelSpeedCommand back;
    ASSERT_TRUE(unpack(frames[i].payload, frames[i].payload_length, back));
    EXPECT_EQ(back.left, static_cast<float>(i));
  }
  EXPECT_EQ(decoder.counters().sequence_lost, 0u);
  EXPECT_GT(decoder.counters().garbage_bytes, 0u);
}

TEST(FrameDecoder, FindsAFrameRightAfterATruncatedOne) {
  FrameWriter writer(255);
  const Bytes first = encode(writer, command(1.0f, 1.0f));
  const Bytes second = encode(writer, command(2.0f, 2.0f));
  // Every truncation point: the cut frame swallows the start of the next,
  // which the rescan must still find.
  for (std::size_t cut = 1; cut < first.size(); ++cut) {
    FrameDecoder decoder;
    std::vector<Frame> frames;
    const auto events = feed(decoder, concat(Bytes(first.begin(), first.begin() + static_cast<long>(cut)), second),
                             &frames);
    ASSERT_EQ(frames.size(), 1u) << "cut after " << cut << " bytes";
    EXPECT_EQ(frames[0].sequence, 1);
    EXPECT_EQ(count(events, DecodeStatus::kFrame), 1u);
  }
}

TEST(FrameDecoder, HoldsATruncatedFrameUntilTheRestArrives) {
  FrameWriter writer(255);
  const Bytes frame = encode(writer, command(1.0f, 1.0f));
  FrameDecoder decoder;
  for (std::size_t i = 0; i + 1 < frame.size(); ++i) {
    EXPECT_EQ(decoder.push(frame[i]), DecodeStatus::kNeedMore);
  }
  EXPECT_EQ(decoder.push(frame.back()), DecodeStatus::kFrame);
}

TEST(FrameDecoder, RejectsAndCountsABadCrc) {
  FrameWriter writer(255);
  Bytes frame = encode(writer, command(1.0f, 1.0f));
  for (std::size_t at = offset::kSequence; at < frame.size(); ++at) {
    Bytes broken = frame;
    broken[at] ^= 0x10;
    FrameDecoder decoder;
    const auto events = feed(decoder, broken);
    EXPECT_EQ(count(events, DecodeStatus::kFrame), 0u) << "flipped byte " << at;
    if (at != offset::kMessageId) {
      EXPECT_EQ(decoder.counters().bad_crc, 1u) << "flipped byte " << at;
    }
  }
}

TEST(FrameDecoder, CrcExtraOfAnotherMessageIsABadCrc) {
  // The same bytes labelled with a different message of equal length.
  FrameWriter writer(255);
  ParamSet params;
  Bytes frame = encode(writer, params);
  ASSERT_EQ(frame[offset::kLength], 10);
  // Fake a 10-byte message with another CRC-extra: recompute the CRC with
  // a wrong extra byte.
  put_u16(frame.data() + kHeaderSize + 10, frame_checksum(frame.data(), 10, 0x00));
  FrameDecoder decoder;
  EXPECT_EQ(feed(decoder, frame), std::vector<DecodeStatus>{DecodeStatus::kBadCrc});
}

TEST(FrameDecoder, RejectsOversizeLengthsAtTheLengthByte) {
  FrameDecoder decoder;
  EXPECT_EQ(decoder.push(kStartByte), DecodeStatus::kNeedMore);
  EXPECT_EQ(decoder.push(static_cast<std::uint8_t>(kMaxPayload + 1)), DecodeStatus::kBadLength);
  EXPECT_EQ(decoder.counters().bad_length, 1u);
}

TEST(FrameDecoder, RejectsAWrongLengthForAKnownMessage) {
  FrameWriter writer(255);
  Bytes frame = encode(writer, command(0.0f, 0.0f));
  frame[offset::kLength] = 10;
  FrameDecoder decoder;
  const auto events = feed(decoder, frame);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front(), DecodeStatus::kBadLength);
  EXPECT_EQ(count(events, DecodeStatus::kFrame), 0u);
}

TEST(FrameDecoder, RejectsUnknownMessagesAndFlags) {
  FrameWriter writer(255);
  Bytes unknown = encode(writer, command(0.0f, 0.0f));
  unknown[offset::kMessageId] = 9;
  Bytes flagged = encode(writer, command(0.0f, 0.0f));
  flagged[offset::kIncompatFlags] = 0x02;
  const Bytes good = encode(writer, command(0.0f, 0.0f));
  FrameDecoder decoder;
  std::vector<Frame> frames;
  feed(decoder, concat(concat(unknown, flagged), good), &frames);
  EXPECT_EQ(decoder.counters().unknown_message, 1u);
  EXPECT_EQ(decoder.counters().bad_flags, 1u);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].sequence, 2);
}

TEST(FrameDecoder, CompatFlagsAreIgnored) {
  FrameWriter writer(255);
  Bytes frame = encode(writer, command(0.0f, 0.0f));
  frame[offset::kCompatFlags] = 0xFF;
  put_u16(frame.data() + kHeaderSize + 11, frame_checksum(frame.data(), 11, find_message(1)->crc_extra));
  FrameDecoder decoder;
  EXPECT_EQ(feed(decoder, frame), std::vector<DecodeStatus>{DecodeStatus::kFrame});
}

TEST(FrameDecoder, SequenceLossIsExactAtTenPercentLoss) {
  FrameWriter writer(255);
  FrameDecoder decoder;
  terraclean::test::TestRandom random(20240601);
  constexpr int kFrames = 20000;
  std::vector<bool> delivered(kFrames);
  for (int i = 0; i < kFrames; ++i) {
    delivered[static_cast<std::size_t>(i)] = random.uniform() >= 0.1;
    const Bytes frame = encode(writer, command(0.0f, 0.0f));
    if (delivered[static_cast<std::size_t>(i)]) {
      feed(decoder, frame);
    }
  }
  // Losses the receiver can see: dropped frames between the first and the
  // last delivered one (the sequence number wraps 78 times on the way).
  const auto first = std::find(delivered.begin(), delivered.end(), true);
  const auto last = std::find(delivered.rbegin(), delivered.rend(), true).base();
  const auto lost = static_cast<std::uint32_t>(std::count(first, last, false));
  const auto arrived = static_cast<std::uint32_t>(std::count(delivered.begin(), delivered.end(), true));
  EXPECT_GT(lost, 1800u);
  EXPECT_LT(lost, 2200u);
  EXPECT_EQ(decoder.counters().frames_ok, arrived);
  EXPECT_EQ(decoder.counters().sequence_lost, lost);
}

TEST(FrameDecoder, SequenceLossIsExactAcrossTheWrap) {
  FrameWriter writer(255);
  writer.set_next_sequence(250);
  FrameDecoder decoder;
  std::vector<Frame> frames;
  for (int i = 0; i < 12; ++i) {
    const Bytes frame = encode(writer, command(0.0f, 0.0f));
    const std::uint8_t sequence = frame[offset::kSequence];
    if (sequence == 254 || sequence == 255 || sequence == 0 || sequence == 3) {
      continue;  // lose 254, 255, 0 and 3
    }
    feed(decoder, frame, &frames);
  }
  EXPECT_EQ(decoder.counters().sequence_lost, 4u);
  EXPECT_EQ(frames.size(), 8u);
  // A clean wrap loses nothing.
  FrameWriter clean(255);
  clean.set_next_sequence(254);
  FrameDecoder clean_decoder;
  for (int i = 0; i < 4; ++i) {
    feed(clean_decoder, encode(clean, command(0.0f, 0.0f)));
  }
  EXPECT_EQ(clean_decoder.counters().sequence_lost, 0u);
}

TEST(FrameDecoder, SequenceIsTrackedPerSender) {
  FrameWriter robot(1);
  FrameWriter pc(255);
  FrameDecoder decoder;
  for (int i = 0; i < 10; ++i) {
    feed(decoder, encode(robot, command(0.0f, 0.0f)));
    feed(decoder, encode(pc, command(0.0f, 0.0f)));
  }
  EXPECT_EQ(decoder.counters().sequence_lost, 0u);
}

TEST(FrameDecoder, BadFramesDoNotDisturbTheSequenceCount) {
  FrameWriter writer(255);
  FrameDecoder decoder;
  for (int i = 0; i < 100; ++i) {
    Bytes frame = encode(writer, command(0.0f, 0.0f));
    if (i % 10 == 5) {
      frame[offset::kPayload] ^= 0xFF;  // arrives, but corrupt: lost
    }
    feed(decoder, frame);
  }
  EXPECT_EQ(decoder.counters().bad_crc, 10u);
  EXPECT_EQ(decoder.counters().sequence_lost, 10u);
  EXPECT_EQ(decoder.counters().frames_ok, 90u);
}

TEST(FrameDecoder, RandomNoiseNeverYieldsAFrameAndNeverOverflows) {
  terraclean::test::TestRandom random(7);
  FrameDecoder decoder;
  Bytes noise(200000);
  for (std::uint8_t& byte : noise) {
    byte = random.byte();
  }
  const auto events = feed(decoder, noise);
  // A 16-bit CRC lets through about 1 in 65536 structurally valid candidates.
  EXPECT_LE(count(events, DecodeStatus::kFrame), 2u);
  EXPECT_FALSE(decoder.has_backlog());
}

}  // namespace
