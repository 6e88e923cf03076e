#pragma once
/// A short human-readable account of a scenario, for the CLI and Python.

#include <string>

#include "terraclean/scenario/scenario.hpp"

namespace terraclean::scenario {

/// Smallest edge-to-edge gap between two objects' circumscribed circles [m];
/// +infinity with fewer than two objects. The paper's guarantee needs this to
/// be >= 2 R_MR.
double smallest_object_gap(const Scenario& scenario);

/// A few lines: the territory, the objects, the robot, and the smallest gap
/// compared with 2 R_MR.
std::string summarize(const Scenario& scenario);

}  // namespace terraclean::scenario
