// Frame signing: the trailer, replay and age rules, tampering, and the
// refusal of unsigned frames under a signed policy.

#include <gtest/gtest.h>

#include "firmware_frames.hpp"
#include "terraclean/firmware/byte_order.hpp"
#include "terraclean/firmware/sha256.hpp"
#include "terraclean/firmware/signing.hpp"

namespace {

using namespace terraclean::firmware;
using terraclean::test::Bytes;
using terraclean::test::encode;
using terraclean::test::feed;

SigningKey test_key(std::uint8_t base = 0) {
  SigningKey key;
  for (std::size_t i = 0; i < kSigningKeySize; ++i) {
    key.bytes[i] = static_cast<std::uint8_t>(base + i);
  }
  return key;
}

StopCommand stop() { return StopCommand{}; }

// 2024-06-01 in signing units, a realistic clock value.
constexpr std::uint64_t kNow = (1717200000ull - 1420070400ull) * kSigningTicksPerSecond;

struct Signed : ::testing::Test {
  Signed() : writer(255) {
    writer.enable_signing(test_key(), 7);
    decoder.signing().enable(test_key());
  }
  FrameWriter writer;
  FrameDecoder decoder;
};

TEST_F(Signed, TrailerIsLinkIdTimestampAndTruncatedSha256) {
  const Bytes frame = encode(writer, stop(), kNow);
  ASSERT_EQ(frame.size(), frame_size(StopCommand::kPayloadSize, true));
  EXPECT_EQ(frame[offset::kIncompatFlags], kIncompatSigned);
  const std::size_t signed_length = kHeaderSize + StopCommand::kPayloadSize + kChecksumSize;
  EXPECT_EQ(frame[signed_length], 7);
  EXPECT_EQ(get_u48(frame.data() + signed_length + 1), kNow);
  // Recompute from the definition: SHA-256(key + frame + link id + stamp).
  Sha256 sha;
  const SigningKey key = test_key();
  sha.update(key.bytes, kSigningKeySize);
  sha.update(frame.data(), signed_length + 7);
  std::uint8_t digest[Sha256::kDigestSize];
  sha.finish(digest);
  EXPECT_EQ(Bytes(frame.end() - 6, frame.end()), Bytes(digest, digest + 6));
}

TEST_F(Signed, AcceptsAGoodFrameAndReportsItsTrailer) {
  std::vector<Frame> frames;
  EXPECT_EQ(feed(decoder, encode(writer, stop(), kNow), &frames), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].is_signed);
  EXPECT_EQ(frames[0].link_id, 7);
  EXPECT_EQ(frames[0].timestamp, kNow);
  EXPECT_EQ(decoder.signing().newest_timestamp(), kNow);
}

TEST_F(Signed, RefusesAReplayedFrame) {
  const Bytes frame = encode(writer, stop(), kNow);
  EXPECT_EQ(feed(decoder, frame), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  EXPECT_EQ(feed(decoder, frame), std::vector<DecodeStatus>{DecodeStatus::kReplayed});
  EXPECT_EQ(decoder.counters().replayed, 1u);
  EXPECT_EQ(decoder.counters().frames_ok, 1u);
}

TEST_F(Signed, RefusesAnOlderTimestampOnTheSameStream) {
  const Bytes newer = encode(writer, stop(), kNow + 1000);
  FrameWriter old_writer(255);
  old_writer.enable_signing(test_key(), 7);
  const Bytes older = encode(old_writer, stop(), kNow + 999);
  EXPECT_EQ(feed(decoder, newer), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  EXPECT_EQ(feed(decoder, older), std::vector<DecodeStatus>{DecodeStatus::kReplayed});
}

TEST_F(Signed, WriterTimestampsNeverRepeatEvenWithAStoppedClock) {
  const Bytes a = encode(writer, stop(), kNow);
  const Bytes b = encode(writer, stop(), kNow);
  const Bytes c = encode(writer, stop(), kNow - 50);
  EXPECT_EQ(feed(decoder, a), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  EXPECT_EQ(feed(decoder, b), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  EXPECT_EQ(feed(decoder, c), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  EXPECT_EQ(writer.last_timestamp(), kNow + 2);
}

TEST_F(Signed, StreamsAreSeparatePerSystemAndLink) {
  FrameWriter other_link(255);
  other_link.enable_signing(test_key(), 8);
  EXPECT_EQ(feed(decoder, encode(writer, stop(), kNow)), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  // Another link of the same system may lag (within the window).
  EXPECT_EQ(feed(decoder, encode(other_link, stop(), kNow - 100)), std::vector<DecodeStatus>{DecodeStatus::kFrame});
}

TEST_F(Signed, RefusesAStreamMoreThanSixtySecondsBehind) {
  EXPECT_EQ(feed(decoder, encode(writer, stop(), kNow)), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  FrameWriter late(255);
  late.enable_signing(test_key(), 9);
  EXPECT_EQ(feed(decoder, encode(late, stop(), kNow - kSigningWindow - 1)),
            std::vector<DecodeStatus>{DecodeStatus::kReplayed});
  FrameWriter just_in(255);
  just_in.enable_signing(test_key(), 10);
  EXPECT_EQ(feed(decoder, encode(just_in, stop(), kNow - kSigningWindow)),
            std::vector<DecodeStatus>{DecodeStatus::kFrame});
}

TEST_F(Signed, RefusesEveryFlippedSignatureBit) {
  const Bytes frame = encode(writer, stop(), kNow);
  for (std::size_t bit = 0; bit < 48; ++bit) {
    Bytes tampered = frame;
    tampered[tampered.size() - 6 + bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    FrameDecoder fresh;
    fresh.signing().enable(test_key());
    EXPECT_EQ(feed(fresh, tampered), std::vector<DecodeStatus>{DecodeStatus::kBadSignature}) << "bit " << bit;
    EXPECT_EQ(fresh.counters().bad_signature, 1u);
    EXPECT_EQ(fresh.counters().bad_crc, 0u);
  }
}

TEST_F(Signed, RefusesATamperedTimestampOrLinkId) {
  const Bytes frame = encode(writer, stop(), kNow);
  const std::size_t trailer = frame.size() - kSignatureSize;
  Bytes later = frame;
  later[trailer + 1] ^= 0x01;
  Bytes relinked = frame;
  relinked[trailer] ^= 0x01;
  EXPECT_EQ(feed(decoder, later), std::vector<DecodeStatus>{DecodeStatus::kBadSignature});
  EXPECT_EQ(feed(decoder, relinked), std::vector<DecodeStatus>{DecodeStatus::kBadSignature});
}

TEST_F(Signed, RefusesAFrameSignedWithAnotherKey) {
  FrameWriter stranger(255);
  stranger.enable_signing(test_key(100), 7);
  EXPECT_EQ(feed(decoder, encode(stranger, stop(), kNow)), std::vector<DecodeStatus>{DecodeStatus::kBadSignature});
}

TEST_F(Signed, RefusesUnsignedFrames) {
  FrameWriter plain(255);
  EXPECT_EQ(feed(decoder, encode(plain, stop())), std::vector<DecodeStatus>{DecodeStatus::kUnsigned});
  EXPECT_EQ(decoder.counters().unsigned_refused, 1u);
  EXPECT_EQ(decoder.counters().frames_ok, 0u);
}

TEST_F(Signed, StreamTableIsFixedAndRefusesNewStreamsWhenFull) {
  for (std::size_t link = 0; link < kMaxSigningStreams; ++link) {
    FrameWriter w(255);
    w.enable_signing(test_key(), static_cast<std::uint8_t>(link + 20));
    EXPECT_EQ(feed(decoder, encode(w, stop(), kNow)), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  }
  FrameWriter extra(255);
  extra.enable_signing(test_key(), 99);
  EXPECT_EQ(feed(decoder, encode(extra, stop(), kNow + 5)), std::vector<DecodeStatus>{DecodeStatus::kBadSignature});
}

TEST(Signing, SignedFramesPassUncheckedWhenSigningIsOff) {
  FrameWriter writer(1);
  writer.enable_signing(test_key(), 0);
  FrameDecoder decoder;
  std::vector<Frame> frames;
  EXPECT_EQ(feed(decoder, encode(writer, stop(), kNow), &frames), std::vector<DecodeStatus>{DecodeStatus::kFrame});
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].is_signed);
}

TEST(Signing, UnixTimeConversion) {
  EXPECT_EQ(signing_timestamp_from_unix_micros(kSigningEpochUnixMicros), 0u);
  EXPECT_EQ(signing_timestamp_from_unix_micros(kSigningEpochUnixMicros + 1000000), kSigningTicksPerSecond);
  EXPECT_EQ(signing_timestamp_from_unix_micros(0), 0u);
}

}  // namespace
