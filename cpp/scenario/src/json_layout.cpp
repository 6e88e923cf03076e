#include "terraclean/scenario/json_layout.hpp"

namespace terraclean::scenario {
namespace {

using Json = nlohmann::ordered_json;

std::string one_line(const Json& value) {
  if (value.is_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < value.size(); ++i) {
      text += (i == 0 ? "" : ", ") + one_line(value[i]);
    }
    return text + "]";
  }
  if (value.is_object()) {
    std::string text = "{";
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      text += (first ? "" : ", ") + one_line(Json(key)) + ": " + one_line(item);
      first = false;
    }
    return text + "}";
  }
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);  // bad UTF-8 becomes U+FFFD
}

/// Appends `value`, whose line already holds `used` characters.
void write(const Json& value, std::size_t indent, std::size_t used, std::size_t width, std::string& out) {
  const std::string inline_text = one_line(value);
  const bool container = value.is_array() || value.is_object();
  if (!container || value.empty() || used + inline_text.size() <= width) {
    out += inline_text;
    return;
  }
  const std::string inner(indent + 2, ' ');
  if (value.is_array()) {
    out += "[\n";
    for (std::size_t i = 0; i < value.size(); ++i) {
      out += inner;
      write(value[i], indent + 2, inner.size() + 1, width, out);
      out += i + 1 < value.size() ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "]";
    return;
  }
  out += "{\n";
  std::size_t i = 0;
  for (const auto& [key, item] : value.items()) {
    const std::string prefix = inner + one_line(Json(key)) + ": ";
    out += prefix;
    write(item, indent + 2, prefix.size() + 1, width, out);
    out += ++i < value.size() ? ",\n" : "\n";
  }
  out += std::string(indent, ' ') + "}";
}

}  // namespace

std::string layout_json(const Json& value, std::size_t width) {
  std::string out;
  write(value, 0, 0, width, out);
  out += '\n';
  return out;
}

}  // namespace terraclean::scenario
