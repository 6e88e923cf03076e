#pragma once
/// The paper's Algorithm 3 as a live loop: sense the world, ask the planner
/// for the next push, follow the path to the start place, turn to the push
/// heading, push, check, repeat; re-plan whenever objects moved or a push
/// failed. It sees the world only through Perception and moves the robot only
/// through RobotDriver, so the same loop runs in simulation and on hardware.

#include <cstddef>
#include <functional>

#include "terraclean/behavior/perception.hpp"
#include "terraclean/behavior/robot_driver.hpp"
#include "terraclean/behavior/run.hpp"
#include "terraclean/control/controller_config.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::behavior {

struct ExecutiveConfig {
  planning::PlannerConfig planner;
  control::ControllerConfig control;
  std::size_t max_failures_per_object = 3;  ///< Failed pushes of one object before the run fails.
  double moved_tolerance = 0.015;           ///< An object that moved this far since planning is re-planned [m].
  double path_time_limit = 30.0;            ///< Longest time to reach one start place, or to push, before re-planning [s].
  double max_time_outside = 5.0;            ///< The run fails after this long fully outside at a stretch [s].
};

/// Called now and then with the simulated time [s], so that long runs can
/// show progress. Returning false stops the run (outcome timeout).
using RunProgress = std::function<bool(double time)>;

class Executive {
 public:
  Executive(const scenario::Scenario& scenario, const ExecutiveConfig& config = {});

  /// Runs until the territory is clear, nothing can be pushed, the time
  /// limit passes or the run fails. Fills the parts of RunResult the loop
  /// knows (outcome, reason, pushes, replans, trajectory, path length,
  /// sim_time); the caller adds what only the world knows (objects, time
  /// outside, collisions).
  RunResult run(Perception& perception, RobotDriver& driver, const RunProgress& progress = {});

 private:
  const scenario::Scenario& scenario_;
  ExecutiveConfig config_;
};

}  // namespace terraclean::behavior
