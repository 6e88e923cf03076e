// A random per-run token, and its comparison.

#include "terraclean/console/access_token.hpp"

#include <cstdint>
#include <random>

namespace terraclean::console {

std::string make_access_token() {
  std::random_device source;  // /dev/urandom on Linux
  constexpr char kDigits[] = "0123456789abcdef";
  std::string token;
  for (int word = 0; word < 4; ++word) {
    std::uint32_t bits = source();
    for (int digit = 0; digit < 8; ++digit) {
      token.push_back(kDigits[bits & 0xF]);
      bits >>= 4;
    }
  }
  return token;
}

bool token_matches(std::string_view token, std::string_view offered) {
  if (token.empty() || offered.size() != token.size()) {
    return false;
  }
  unsigned char difference = 0;
  for (std::size_t i = 0; i < token.size(); ++i) {
    difference |= static_cast<unsigned char>(token[i] ^ offered[i]);
  }
  return difference == 0;
}

}  // namespace terraclean::console
