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

/// Object `index` of `world` pushed along `heading` [rad, world frame] from
/// its start place, reached by the straight line, with none of Conditions
/// 1-3 checked: the contact push the executive and the macro env make where
/// no push meets the conditions. Throws std::out_of_range for an index
/// outside World::objects.
Push contact_push(const World& world, const scenario::Robot& robot, std::size_t index, double heading);

}  // namespace terraclean::planning
