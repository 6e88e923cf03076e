// CRC-16/MCRF4XX against its catalogue check value, and CRC-extra bytes.

#include <gtest/gtest.h>

#include <cstring>

#include "terraclean/firmware/crc16.hpp"
#include "terraclean/firmware/messages.hpp"

namespace {

using namespace terraclean::firmware;

TEST(Crc16, CheckValueOf123456789) {
  const char* check = "123456789";
  EXPECT_EQ(crc16(reinterpret_cast<const std::uint8_t*>(check), std::strlen(check)), 0x6F91);
  EXPECT_EQ(crc16_text(check), 0x6F91);
  static_assert(crc16_text("123456789") == 0x6F91, "the CRC is usable at compile time");
}

TEST(Crc16, EmptyInputLeavesTheInitialValue) { EXPECT_EQ(crc16(nullptr, 0), kCrc16Init); }

TEST(Crc16, PiecewiseEqualsWhole) {
  const std::uint8_t data[] = {0xD5, 0x0B, 0x00, 0x00, 0x07, 0xFF, 0x01, 0x00, 0x00, 0x80, 0x3E};
  const std::uint16_t whole = crc16(data, sizeof data);
  for (std::size_t split = 0; split <= sizeof data; ++split) {
    EXPECT_EQ(crc16(data + split, sizeof data - split, crc16(data, split)), whole) << "split at " << split;
  }
}

TEST(Crc16, CrcExtraFoldsTheDefinitionCrc) {
  const std::uint16_t crc = crc16_text(WheelSpeedCommand::kDefinition);
  EXPECT_EQ(crc_extra_of(WheelSpeedCommand::kDefinition), static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8)));
  std::size_t count = 0;
  const MessageInfo* table = message_table(count);
  ASSERT_EQ(count, 6u);
  EXPECT_EQ(find_message(1)->crc_extra, crc_extra_of(WheelSpeedCommand::kDefinition));
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(find_message(static_cast<std::uint8_t>(table[i].id)), &table[i]);
  }
}

TEST(Crc16, ChangingADefinitionChangesItsCrcExtra) {
  // A field renamed or retyped must not decode as the old layout.
  EXPECT_NE(crc_extra_of("WHEEL_SPEED float left float right uint16_t duration_ms uint8_t flags "),
            crc_extra_of("WHEEL_SPEED float left float right uint16_t duration_ms int8_t flags "));
}

}  // namespace
