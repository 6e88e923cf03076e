#pragma once
/// The scenario file format `terraclean-scenario` version 1 (docs/formats.md,
/// "Scenario"): reading with complete validation, and canonical writing.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "terraclean/scenario/scenario.hpp"

namespace terraclean::scenario {

inline constexpr std::string_view kScenarioFormat = "terraclean-scenario";
inline constexpr int kScenarioVersion = 1;

/// Builds a scenario from a parsed JSON document, filling documented
/// defaults. Throws ScenarioError listing every problem: JSON types, unknown
/// keys, format and version, and every rule of validate().
Scenario scenario_from_json(const nlohmann::ordered_json& document, const std::string& source);

/// Parses scenario text. Malformed JSON gives a problem at "line L, column C".
Scenario parse_scenario(std::string_view text, const std::string& source = "<string>");

/// The scenario as a JSON document with every field written out, keys in the
/// documented order. scenario_from_json(scenario_to_json(s)) == s exactly.
nlohmann::ordered_json scenario_to_json(const Scenario& scenario);

/// scenario_to_json() as text: two-space indent, a final newline. The same
/// scenario gives the same bytes on every machine.
std::string dump_scenario(const Scenario& scenario);

/// Loads a scenario from a file path or, when no such file exists, from the
/// built-in example of that name (see examples.hpp). Throws ScenarioError.
Scenario load_scenario(const std::string& path_or_example);

/// Validates, then writes the scenario atomically. Throws ScenarioError if
/// invalid, std::runtime_error if the file cannot be written.
void save_scenario(const Scenario& scenario, const std::string& path);

}  // namespace terraclean::scenario
