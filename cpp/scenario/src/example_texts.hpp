#pragma once
// The texts of examples/*.json, compiled in by CMake (example_texts.cpp.in).

#include <span>
#include <string_view>

namespace terraclean::scenario::detail {

struct ExampleText {
  std::string_view name;
  std::string_view json;
};

extern const std::span<const ExampleText> kExampleTexts;

}  // namespace terraclean::scenario::detail
