#pragma once
/// Little-endian packing of the protocol's scalar types. Written with shifts,
/// not memcpy of whole structs, so the wire layout is the same on every CPU.

#include <cstdint>
#include <cstring>

namespace terraclean::firmware {

inline void put_u8(std::uint8_t* out, std::uint8_t value) { out[0] = value; }

inline void put_u16(std::uint8_t* out, std::uint16_t value) {
  out[0] = static_cast<std::uint8_t>(value & 0xFFu);
  out[1] = static_cast<std::uint8_t>(value >> 8);
}

inline void put_u32(std::uint8_t* out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) {
    out[i] = static_cast<std::uint8_t>((value >> (8 * i)) & 0xFFu);
  }
}

inline void put_i32(std::uint8_t* out, std::int32_t value) { put_u32(out, static_cast<std::uint32_t>(value)); }

/// IEEE 754 binary32, little endian.
inline void put_f32(std::uint8_t* out, float value) {
  static_assert(sizeof(float) == 4, "the protocol needs a 32-bit float");
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  put_u32(out, bits);
}

/// The low 48 bits of `value`, little endian (the signing timestamp).
inline void put_u48(std::uint8_t* out, std::uint64_t value) {
  for (int i = 0; i < 6; ++i) {
    out[i] = static_cast<std::uint8_t>((value >> (8 * i)) & 0xFFu);
  }
}

inline std::uint8_t get_u8(const std::uint8_t* in) { return in[0]; }

inline std::uint16_t get_u16(const std::uint8_t* in) {
  return static_cast<std::uint16_t>(in[0] | (in[1] << 8));
}

inline std::uint32_t get_u32(const std::uint8_t* in) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) {
    value = (value << 8) | in[i];
  }
  return value;
}

inline std::int32_t get_i32(const std::uint8_t* in) { return static_cast<std::int32_t>(get_u32(in)); }

inline float get_f32(const std::uint8_t* in) {
  const std::uint32_t bits = get_u32(in);
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

inline std::uint64_t get_u48(const std::uint8_t* in) {
  std::uint64_t value = 0;
  for (int i = 5; i >= 0; --i) {
    value = (value << 8) | in[i];
  }
  return value;
}

}  // namespace terraclean::firmware
