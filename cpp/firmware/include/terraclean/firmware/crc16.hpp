#pragma once
/// CRC-16/MCRF4XX, the checksum of MAVLink (there called X.25): polynomial
/// 0x1021 processed bit-reflected (0x8408), initial value 0xFFFF, input and
/// output reflected, no final XOR (see the CRC catalogue entry
/// CRC-16/MCRF4XX). Check value: "123456789" gives 0x6F91.
///
/// Everything is constexpr, so the per-message CRC-extra bytes are computed
/// from the message definitions at compile time (see messages.hpp).

#include <cstddef>
#include <cstdint>

namespace terraclean::firmware {

/// Initial value of the CRC register.
inline constexpr std::uint16_t kCrc16Init = 0xFFFF;

/// Reflected form of the generator polynomial 0x1021.
inline constexpr std::uint16_t kCrc16ReflectedPolynomial = 0x8408;

/// The CRC register after feeding one more byte, least significant bit
/// first (the reflected shift register, bit by bit).
constexpr std::uint16_t crc16_accumulate(std::uint16_t crc, std::uint8_t byte) {
  crc = static_cast<std::uint16_t>(crc ^ byte);
  for (int bit = 0; bit < 8; ++bit) {
    const bool low_bit = (crc & 1u) != 0;
    crc = static_cast<std::uint16_t>(crc >> 1);
    if (low_bit) {
      crc = static_cast<std::uint16_t>(crc ^ kCrc16ReflectedPolynomial);
    }
  }
  return crc;
}

/// CRC of `size` bytes at `data`, continuing from `crc`.
constexpr std::uint16_t crc16(const std::uint8_t* data, std::size_t size, std::uint16_t crc = kCrc16Init) {
  for (std::size_t i = 0; i < size; ++i) {
    crc = crc16_accumulate(crc, data[i]);
  }
  return crc;
}

/// CRC of a NUL-terminated text, continuing from `crc`.
constexpr std::uint16_t crc16_text(const char* text, std::uint16_t crc = kCrc16Init) {
  for (; *text != '\0'; ++text) {
    crc = crc16_accumulate(crc, static_cast<std::uint8_t>(*text));
  }
  return crc;
}

}  // namespace terraclean::firmware
