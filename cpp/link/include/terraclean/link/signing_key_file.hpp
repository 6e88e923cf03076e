#pragma once
/// The shared signing secret in a file: 64 hexadecimal digits (32 bytes),
/// optionally split by white space, e.g. made with
/// `python3 -c "import secrets; print(secrets.token_hex(32))" > robot.key`.

#include <string>
#include <string_view>

#include "terraclean/firmware/signing.hpp"

namespace terraclean::link {

/// Parses the key text. Throws std::invalid_argument naming `source` and
/// the problem (a non-hex character, or not 64 digits).
firmware::SigningKey parse_signing_key(std::string_view text, const std::string& source = "<key>");
/// Reads and parses the key file at `path`. Throws std::invalid_argument
/// naming the path when it cannot be read or is not a key.
firmware::SigningKey load_signing_key(const std::string& path);

}  // namespace terraclean::link
