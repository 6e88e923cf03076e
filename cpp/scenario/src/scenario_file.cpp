// Scenario files and built-in example names.

#include <filesystem>
#include <stdexcept>

#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/validate.hpp"

namespace terraclean::scenario {
namespace {

std::string example_names() {
  std::string names;
  for (const Example& example : examples()) {
    names += (names.empty() ? "" : ", ") + std::string(example.name);
  }
  return names;
}

}  // namespace

Scenario load_scenario(const std::string& path_or_example) {
  std::error_code ec;
  if (std::filesystem::exists(path_or_example, ec)) {
    std::string text;
    try {
      text = read_file(path_or_example);
    } catch (const FileError& error) {
      throw ScenarioError(path_or_example, {{"", "cannot read the file", error.what()}});
    }
    return parse_scenario(text, path_or_example);
  }
  if (const Example* example = find_example(path_or_example)) {
    return parse_scenario(example->json, path_or_example);
  }
  throw ScenarioError(path_or_example,
                      {{"", "no such file, and no built-in example of that name (examples: " + example_names() + ")",
                        ""}});
}

void save_scenario(const Scenario& scenario, const std::string& path) {
  require_valid(scenario, path);
  write_file_atomically(path, dump_scenario(scenario));
}

}  // namespace terraclean::scenario
