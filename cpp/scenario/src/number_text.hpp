#pragma once
// Numbers and JSON values as they appear in problem messages.

#include <nlohmann/json.hpp>
#include <string>

#include "terraclean/geometry/types.hpp"

namespace terraclean::scenario::detail {

/// Shortest text that reads back to the same double; NaN and infinities
/// spelled out (JSON has no words for them).
std::string number_text(double value);

/// A point as "[x, y]".
std::string point_text(const geometry::Vec2& point);

/// A computed length, rounded for reading, e.g. "0.0123 m".
std::string metres_text(double metres);

/// A JSON value in one line, cut to about 60 characters.
std::string json_text(const nlohmann::ordered_json& value);

}  // namespace terraclean::scenario::detail
