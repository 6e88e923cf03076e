// SHA-256 against the FIPS 180-4 example vectors (NIST CSRC "Examples with
// intermediate values": "abc", the 448-bit message) and the empty string.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "terraclean/firmware/sha256.hpp"

namespace {

using terraclean::firmware::Sha256;

std::string digest_hex(const std::string& message) {
  Sha256 sha;
  sha.update(reinterpret_cast<const std::uint8_t*>(message.data()), message.size());
  std::uint8_t digest[Sha256::kDigestSize];
  sha.finish(digest);
  std::string text;
  for (std::uint8_t byte : digest) {
    static const char* digits = "0123456789abcdef";
    text += digits[byte >> 4];
    text += digits[byte & 0xF];
  }
  return text;
}

TEST(Sha256, Abc) {
  EXPECT_EQ(digest_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, EmptyString) {
  EXPECT_EQ(digest_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, TwoBlockMessageOf448Bits) {
  EXPECT_EQ(digest_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, OneMillionA) {
  EXPECT_EQ(digest_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PiecewiseUpdatesEqualOneUpdateAtEveryPaddingBoundary) {
  // Lengths around 55/56/64 bytes take the one- and two-block padding paths.
  for (std::size_t length : {0u, 1u, 55u, 56u, 57u, 63u, 64u, 65u, 119u, 120u, 128u, 200u}) {
    std::string message(length, '\0');
    for (std::size_t i = 0; i < length; ++i) {
      message[i] = static_cast<char>(i * 7 + 3);
    }
    const std::string whole = digest_hex(message);
    for (std::size_t split = 0; split <= length; split += 13) {
      Sha256 sha;
      const auto* data = reinterpret_cast<const std::uint8_t*>(message.data());
      sha.update(data, split);
      sha.update(data + split, length - split);
      std::uint8_t digest[Sha256::kDigestSize];
      sha.finish(digest);
      std::uint8_t again[Sha256::kDigestSize];
      Sha256 one;
      one.update(data, length);
      one.finish(again);
      EXPECT_EQ(std::vector<std::uint8_t>(digest, digest + 32), std::vector<std::uint8_t>(again, again + 32))
          << "length " << length << " split " << split;
    }
    EXPECT_EQ(whole.size(), 64u);
  }
}

TEST(Sha256, FinishResetsForTheNextMessage) {
  Sha256 sha;
  const std::uint8_t junk[3] = {1, 2, 3};
  sha.update(junk, 3);
  std::uint8_t digest[Sha256::kDigestSize];
  sha.finish(digest);
  const std::uint8_t abc[3] = {'a', 'b', 'c'};
  sha.update(abc, 3);
  sha.finish(digest);
  EXPECT_EQ(digest[0], 0xba);
  EXPECT_EQ(digest[31], 0xad);
}

}  // namespace
