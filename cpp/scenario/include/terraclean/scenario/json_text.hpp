#pragma once
/// Parsing the text of a terraclean JSON file (scenario, plan, ...) into a
/// document, with malformed input reported as a ScenarioError problem at
/// "line L, column C".

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace terraclean::scenario {

/// Deeper documents are refused while parsing: the file formats need a few
/// levels, and printing or walking a very deep value would exhaust the stack.
inline constexpr int kMaxJsonNesting = 64;

/// Parses `text`. Throws ScenarioError naming `source` and, where known, the
/// line and column: malformed JSON, nesting deeper than kMaxJsonNesting, or a
/// number beyond the range of a double.
nlohmann::ordered_json parse_json_text(std::string_view text, const std::string& source);

/// A JSON value as quoted in a problem: one line, cut to about 60 characters,
/// with NaN and infinities spelled out.
std::string value_text(const nlohmann::ordered_json& value);

/// JSON pointer escaping of one key (RFC 6901): `~` as `~0`, `/` as `~1`.
std::string pointer_key(std::string_view key);

}  // namespace terraclean::scenario
