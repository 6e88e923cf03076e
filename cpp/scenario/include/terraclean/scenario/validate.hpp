#pragma once
/// The scenario rules (docs/formats.md, "Scenario"), checked on the model.
/// The JSON reader adds the rules that only a file can break (types, unknown
/// keys, format and version).

#include <vector>

#include "terraclean/scenario/problem.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::scenario {

/// Every rule the scenario breaks, in file order, with JSON paths; empty if
/// it is valid. Checks finite numbers, positive sizes, unique ids, object
/// centres inside the territory, no two bodies overlapping (circles and boxes
/// by their real shapes), the robot's body inside the territory and clear of
/// every object, and the footprint within the manoeuvre disc.
std::vector<Problem> validate(const Scenario& scenario);

/// Throws ScenarioError(source, problems) unless validate() finds nothing.
void require_valid(const Scenario& scenario, const std::string& source);

}  // namespace terraclean::scenario
