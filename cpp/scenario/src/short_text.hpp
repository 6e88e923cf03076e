#pragma once
// Text cut short for error messages.

#include <cstddef>
#include <string>

namespace terraclean::scenario::detail {

/// `text` if it has at most `limit` bytes (limit >= 3); otherwise its first
/// bytes and "...", limit bytes or fewer, never cutting a UTF-8 sequence.
std::string shortened(std::string text, std::size_t limit);

}  // namespace terraclean::scenario::detail
