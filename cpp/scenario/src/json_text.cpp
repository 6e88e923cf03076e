#include "terraclean/scenario/json_text.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "short_text.hpp"
#include "terraclean/scenario/problem.hpp"

namespace terraclean::scenario {

namespace {

using Json = nlohmann::ordered_json;

/// The longest value text quoted in a problem [characters].
constexpr std::size_t kValueTextLimit = 60;

/// Appends `value` on one line to `out`, stopping once `out` is longer than
/// kValueTextLimit (so the recursion is as shallow as the text is short).
/// Unlike nlohmann's dump, NaN and infinities are spelled out.
void append_value_text(const Json& value, std::string& out) {
  if (out.size() > kValueTextLimit) return;
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    const double number = value.get<double>();
    out += std::isnan(number) ? "NaN" : number > 0 ? "Infinity" : "-Infinity";
  } else if (value.is_array()) {
    out += '[';
    bool first = true;
    for (const Json& item : value) {
      if (!first) out += ", ";
      first = false;
      append_value_text(item, out);
      if (out.size() > kValueTextLimit) return;
    }
    out += ']';
  } else if (value.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      if (!first) out += ", ";
      first = false;
      out += Json(key).dump(-1, ' ', false, Json::error_handler_t::replace) + ": ";
      append_value_text(item, out);
      if (out.size() > kValueTextLimit) return;
    }
    out += '}';
  } else {
    out += value.dump(-1, ' ', false, Json::error_handler_t::replace);  // bad UTF-8 becomes U+FFFD
  }
}

/// "line L, column C" of the 1-based byte offset `byte` (as nlohmann counts).
std::string position_text(std::string_view text, std::size_t byte) {
  std::size_t line = 1;
  std::size_t column = 1;
  const std::size_t end = std::min(text.size(), byte > 0 ? byte - 1 : 0);
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// nlohmann's error text without its "[json.exception.KIND.N] " tag and, for
/// parse errors, without its own "parse error at line L, column C: ".
std::string parse_error_reason(const std::string& what) {
  std::string reason = what;
  if (const std::size_t tag_end = reason.find("] "); reason.starts_with("[json.exception") && tag_end != std::string::npos) {
    reason = reason.substr(tag_end + 2);
  }
  if (reason.starts_with("parse error")) {
    if (const std::size_t colon = reason.find(": "); colon != std::string::npos) {
      reason = reason.substr(colon + 2);
    }
  }
  return reason;
}

struct TooDeep {};

}  // namespace

Json parse_json_text(std::string_view text, const std::string& source) {
  const Json::parser_callback_t limit_depth = [](int depth, Json::parse_event_t, Json&) {
    if (depth > kMaxJsonNesting) {
      throw TooDeep{};
    }
    return true;
  };
  try {
    return Json::parse(text.begin(), text.end(), limit_depth);
  } catch (const TooDeep&) {
    throw ScenarioError(source, {{"", "malformed JSON: nested deeper than " + std::to_string(kMaxJsonNesting) +
                                          " levels", ""}});
  } catch (const Json::parse_error& error) {
    throw ScenarioError(source,
                        {{position_text(text, error.byte), "malformed JSON: " + parse_error_reason(error.what()), ""}});
  } catch (const Json::out_of_range& error) {
    // A number beyond the range of a double, e.g. 1e999: nlohmann names the
    // token but not its place, so find the token in the text.
    const std::string what = error.what();
    const std::size_t open = what.find('\'');
    const std::size_t close = what.rfind('\'');
    std::string where;
    if (open != std::string::npos && close > open) {
      const std::size_t at = text.find(std::string_view(what).substr(open + 1, close - open - 1));
      if (at != std::string_view::npos) {
        where = position_text(text, at + 1);
      }
    }
    throw ScenarioError(source, {{where, "malformed JSON: " + parse_error_reason(what) +
                                             " (a number must be a finite double)", ""}});
  } catch (const Json::exception& error) {
    throw ScenarioError(source, {{"", "malformed JSON: " + parse_error_reason(error.what()), ""}});
  }
}

/// A JSON value as quoted in a problem: one line, cut to about 60 characters.
std::string value_text(const Json& value) {
  std::string text;
  append_value_text(value, text);
  return detail::shortened(std::move(text), kValueTextLimit);
}

/// JSON pointer escaping of one key (RFC 6901).
std::string pointer_key(std::string_view key) {
  std::string escaped;
  for (const char c : key) {
    if (c == '~') {
      escaped += "~0";
    } else if (c == '/') {
      escaped += "~1";
    } else {
      escaped += c;
    }
  }
  return escaped;
}

}  // namespace terraclean::scenario
