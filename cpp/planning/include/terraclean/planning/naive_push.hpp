#pragma once
/// A baseline, not the paper's model: the nearest object pushed straight at
/// its nearest boundary point, with no clearance checks. It is what the
/// primitive model is compared against ("NaiveNearest").

#include "terraclean/planning/planner.hpp"

namespace terraclean::planning {

/// The nearest object on the territory (to the robot's centre), pushed along
/// its minimal corridor T_min from its start place, which the robot reaches
/// by the straight line. None of Conditions 1-3 is checked: the line, the
/// corridor and the start place may meet other objects. The push has no
/// push when no object is on the territory.
Decision naive_push(const World& world, const scenario::Robot& robot);

}  // namespace terraclean::planning
