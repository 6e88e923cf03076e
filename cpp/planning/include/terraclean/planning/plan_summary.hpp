#pragma once
/// A short human-readable account of a plan, for the command line and for
/// Python's repr.

#include <string>

#include "terraclean/planning/plan.hpp"

namespace terraclean::planning {

/// Total length [m] of a polyline.
double path_length(const std::vector<Vec2>& path);

/// The outcome, one line per push (object, heading and rotation in degrees,
/// path length) and per remaining object (reason), and the statistics.
std::string summarize(const Plan& plan);

}  // namespace terraclean::planning
