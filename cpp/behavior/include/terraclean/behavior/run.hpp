#pragma once
/// The result of a closed-loop run (docs/formats.md, "Run").

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "terraclean/geometry/types.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::behavior {

using geometry::Vec2;

enum class RunOutcome {
  cleared,     ///< Every object is out.
  impossible,  ///< The planner found no object it can push.
  timeout,     ///< The scenario's time_limit passed.
  failed,      ///< Given up; see RunResult::reason.
  stopped_by_operator,  ///< Ended from outside: the run's progress callback said stop (an operator's STOP).
};

std::string_view to_string(RunOutcome outcome);

struct ObjectResult {
  std::string id;
  Vec2 final_position{0.0, 0.0};  ///< [m].
  bool removed = false;
  double removed_at = 0.0;        ///< Simulated time [s]; 0 if not removed.
};

/// A robot pose at a time, for the trajectory.
struct TrajectoryPoint {
  double time = 0.0;  ///< [s].
  scenario::Pose pose;
};

struct RunResult {
  std::string policy = "primitive";
  RunOutcome outcome = RunOutcome::cleared;
  std::string reason;             ///< Why, for impossible and failed; empty otherwise.
  double sim_time = 0.0;          ///< [s].
  double wall_time = 0.0;         ///< [s].
  std::vector<ObjectResult> objects;
  scenario::Pose final_pose;
  double path_length = 0.0;       ///< Distance the robot's centre travelled [m].
  double time_outside = 0.0;      ///< Time the robot's body spent fully outside [s].
  std::size_t pushes_attempted = 0;
  std::size_t pushes_succeeded = 0;
  std::size_t pushes_unchecked = 0; ///< Contact pushes made where no push met the conditions (ExecutiveConfig::contact_pushes).
  std::size_t replans = 0;        ///< Plans made again because objects moved or a push failed.
  std::size_t collisions = 0;     ///< Robot-object contacts begun.
  std::vector<TrajectoryPoint> trajectory;  ///< The robot's pose, sampled every control period.
  /// What a simulated run was run with (seed, perception, camera), as
  /// sim_loop::conditions_to_json() writes it, so that it can be run again;
  /// null for a run that was not simulated.
  nlohmann::ordered_json conditions;
};

}  // namespace terraclean::behavior
