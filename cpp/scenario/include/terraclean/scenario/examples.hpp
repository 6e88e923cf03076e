#pragma once
/// Built-in example scenarios, compiled into the library from examples/*.json
/// so that an installed user needs no checkout.

#include <span>
#include <string_view>

namespace terraclean::scenario {

struct Example {
  std::string_view name;         ///< e.g. "kegelring"; the file is examples/<name>.json.
  std::string_view description;  ///< One line for `terraclean examples`.
  std::string_view json;         ///< The file's text.
};

/// Every built-in example, sorted by name.
std::span<const Example> examples();

/// The example called `name`, or nullptr.
const Example* find_example(std::string_view name);

}  // namespace terraclean::scenario
