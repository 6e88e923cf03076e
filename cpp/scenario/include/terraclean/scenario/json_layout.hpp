#pragma once
/// A readable, deterministic JSON layout for terraclean's files: a value is
/// written on one line when that line stays short, and expanded with
/// two-space indentation otherwise. Numbers use the shortest text that reads
/// back to the same double, so the bytes are the same on every machine.

#include <nlohmann/json.hpp>
#include <string>

namespace terraclean::scenario {

/// `value` as text with a final newline. Lines are kept within `width`
/// characters where a value allows it.
std::string layout_json(const nlohmann::ordered_json& value, std::size_t width = 100);

}  // namespace terraclean::scenario
