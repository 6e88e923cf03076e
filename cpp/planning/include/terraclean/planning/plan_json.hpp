#pragma once
/// The plan file format `terraclean-plan` (docs/formats.md, "Plan"):
/// canonical writing of version 2, and reading back versions 1 and 2 with
/// validation (for `terraclean render --plan`).

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "terraclean/planning/plan.hpp"

namespace terraclean::planning {

inline constexpr std::string_view kPlanFormat = "terraclean-plan";
/// The version written. Version 1 (the paper's out pushes only) is still read.
inline constexpr int kPlanVersion = 2;

/// The plan as a JSON document, keys in the documented order.
nlohmann::ordered_json plan_to_json(const Plan& plan);

/// plan_to_json() as text in the project's layout (scenario/json_layout.hpp),
/// with a final newline.
std::string dump_plan(const Plan& plan);

/// Reads a plan document of version 1 or 2. Throws scenario::ScenarioError
/// listing every problem by JSON path: wrong types, unknown keys, format and
/// version, non-finite numbers, unknown enum names, and in version 2 a kind's
/// fields on the wrong kind ("carried" off a group push, "distance" off a
/// relocation) or missing from the right one.
Plan plan_from_json(const nlohmann::ordered_json& document, const std::string& source);

/// Parses plan text; malformed JSON gives a problem at "line L, column C".
Plan parse_plan(std::string_view text, const std::string& source = "<string>");

/// Reads a plan file. Throws scenario::FileError or scenario::ScenarioError.
Plan load_plan(const std::string& path);

/// One push as plan_to_json() writes it in "pushes" (for logs that record
/// the push under way).
nlohmann::ordered_json push_to_json(const Push& push);

/// Reads one push as push_to_json() writes it, with the same checks as a
/// version-2 plan's pushes. Throws scenario::ScenarioError naming `source`
/// and each problem's field.
Push push_from_json(const nlohmann::ordered_json& value, const std::string& source);

/// Writes dump_plan() atomically.
void save_plan(const Plan& plan, const std::string& path);

}  // namespace terraclean::planning
