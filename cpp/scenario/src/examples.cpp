#include "terraclean/scenario/examples.hpp"

#include <algorithm>
#include <vector>

#include "example_texts.hpp"

namespace terraclean::scenario {
namespace {

/// One line per example; a test checks every example file has one.
std::string_view description_of(std::string_view name) {
  struct Entry {
    std::string_view name;
    std::string_view description;
  };
  static constexpr Entry kDescriptions[] = {
      {"bench-push", "10 m x 10 m square arena, 10 boxes 0.5 m across, at least 1.5 m apart (Bench-Push)"},
      {"fig10", "Example 2: a closed ring of cans, start places inside, robot outside (the paper's Fig. 10)"},
      {"fig12", "a dense row of cans that encloses nothing, still solvable (the paper's Fig. 12)"},
      {"fig7", "a minimal corridor blocked by a neighbour, and a start place occupied (the paper's Fig. 7)"},
      {"fig9", "Example 1: three cans closer than 2 R_MR by the line, left with no start place, and two free cans (the paper's Fig. 9)"},
      {"kegelring", "Kegelring contest ring: 1 m across, 50 mm line, eight cans 70 mm across"},
  };
  for (const Entry& entry : kDescriptions) {
    if (entry.name == name) {
      return entry.description;
    }
  }
  return {};
}

std::vector<Example> build_examples() {
  std::vector<Example> list;
  for (const detail::ExampleText& text : detail::kExampleTexts) {
    list.push_back({text.name, description_of(text.name), text.json});
  }
  std::sort(list.begin(), list.end(), [](const Example& a, const Example& b) { return a.name < b.name; });
  return list;
}

}  // namespace

std::span<const Example> examples() {
  static const std::vector<Example> list = build_examples();
  return list;
}

const Example* find_example(std::string_view name) {
  for (const Example& example : examples()) {
    if (example.name == name) {
      return &example;
    }
  }
  return nullptr;
}

}  // namespace terraclean::scenario
