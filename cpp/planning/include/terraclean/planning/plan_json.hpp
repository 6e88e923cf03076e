#pragma once
/// The plan file format `terraclean-plan` version 1 (ARCHITECTURE.md, "Plan"):
/// canonical writing, and reading back with validation (for
/// `terraclean render --plan`).

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "terraclean/planning/plan.hpp"

namespace terraclean::planning {

inline constexpr std::string_view kPlanFormat = "terraclean-plan";
inline constexpr int kPlanVersion = 1;

/// The plan as a JSON document, keys in the documented order.
nlohmann::ordered_json plan_to_json(const Plan& plan);

/// plan_to_json() as text in the project's layout (scenario/json_layout.hpp),
/// with a final newline.
std::string dump_plan(const Plan& plan);

/// Reads a plan document. Throws scenario::ScenarioError listing every
/// problem by JSON path: wrong types, unknown keys, format and version,
/// non-finite numbers, unknown enum names.
Plan plan_from_json(const nlohmann::ordered_json& document, const std::string& source);

/// Parses plan text; malformed JSON gives a problem at "line L, column C".
Plan parse_plan(std::string_view text, const std::string& source = "<string>");

/// Reads a plan file. Throws scenario::FileError or scenario::ScenarioError.
Plan load_plan(const std::string& path);

/// Writes dump_plan() atomically.
void save_plan(const Plan& plan, const std::string& path);

}  // namespace terraclean::planning
