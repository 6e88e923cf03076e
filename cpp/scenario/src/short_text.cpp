#include "short_text.hpp"

namespace terraclean::scenario::detail {

std::string shortened(std::string text, std::size_t limit) {
  if (text.size() <= limit) {
    return text;
  }
  std::size_t cut = limit - 3;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0U) == 0x80U) {
    --cut;  // do not split a UTF-8 sequence
  }
  return text.substr(0, cut) + "...";
}

}  // namespace terraclean::scenario::detail
