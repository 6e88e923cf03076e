// Signing keys as hexadecimal text files.

#include "terraclean/link/signing_key_file.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace terraclean::link {

namespace {

int hex_value(char digit) {
  if (digit >= '0' && digit <= '9') return digit - '0';
  if (digit >= 'a' && digit <= 'f') return digit - 'a' + 10;
  if (digit >= 'A' && digit <= 'F') return digit - 'A' + 10;
  return -1;
}

}  // namespace

firmware::SigningKey parse_signing_key(std::string_view text, const std::string& source) {
  firmware::SigningKey key;
  std::size_t digits = 0;
  for (const char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      continue;
    }
    const int value = hex_value(c);
    if (value < 0) {
      throw std::invalid_argument(source + ": a signing key is 64 hexadecimal digits, found '" + std::string(1, c) +
                                  "'");
    }
    if (digits < 2 * firmware::kSigningKeySize) {
      const std::size_t index = digits / 2;
      key.bytes[index] = static_cast<std::uint8_t>(key.bytes[index] | (value << (digits % 2 == 0 ? 4 : 0)));
    }
    ++digits;
  }
  if (digits != 2 * firmware::kSigningKeySize) {
    throw std::invalid_argument(source + ": a signing key is 64 hexadecimal digits, got " + std::to_string(digits));
  }
  return key;
}

firmware::SigningKey load_signing_key(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw std::invalid_argument("cannot read signing key file " + path);
  }
  std::ostringstream text;
  text << file.rdbuf();
  return parse_signing_key(text.str(), path);
}

}  // namespace terraclean::link
