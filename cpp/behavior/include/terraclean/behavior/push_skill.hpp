#pragma once
/// One planned push carried out: follow the planned path to the start place,
/// turn to the push heading, push the object along its corridor (out, or, for
/// a relocation, to its target, braking to stop there), back off. The
/// executive runs one skill per planned push; the environment's macro
/// actions run exactly one.

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "terraclean/behavior/perception.hpp"
#include "terraclean/control/controller_config.hpp"
#include "terraclean/control/differential_drive.hpp"
#include "terraclean/control/path_follower.hpp"
#include "terraclean/control/positioner.hpp"
#include "terraclean/control/push_controller.hpp"
#include "terraclean/planning/plan.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::behavior {

using geometry::Vec2;

/// How a skill stands.
enum class SkillStatus {
  running,
  succeeded,       ///< The object is off the territory; a relocated one on it, within relocate_tolerance of its target.
  objects_moved,   ///< Before the push began, an object moved more than moved_tolerance, or a new one appeared in the path's way.
  approach_timeout,///< The start place and heading were not reached within time_limit.
  push_failed,     ///< The push ended (or took longer than time_limit) with the object still on the territory (a relocated one: off its target, or off the territory).
};

std::string_view to_string(SkillStatus status);

struct PushSkillConfig {
  control::ControllerConfig control;
  double moved_tolerance = 0.015;  ///< An object that moved this far since the skill began ends it [m].
  double time_limit = 30.0;        ///< Longest approach (path and turn), and longest push [s].
  double relocate_tolerance = 0.03; ///< A relocated object this close to its target is where it should be [m].
};

class PushSkill {
 public:
  PushSkill(const scenario::Robot& robot, const PushSkillConfig& config);

  /// Begins `push` (a plan's push of one of `view`'s objects) from the state
  /// `view`. A `contact` push (one that does not meet the conditions, so
  /// expects to move objects on its way) does not end when objects move.
  void start(const planning::Push& push, const WorldView& view, bool contact = false);

  /// The wheel speeds [m/s] to drive for one control period, or nullopt
  /// when the skill has just ended; then status() says how.
  std::optional<control::WheelSpeeds> update(const WorldView& view);

  SkillStatus status() const { return status_; }
  /// True once the push itself has begun (the robot at its start place and heading).
  bool pushing() const { return phase_ == Phase::push; }
  /// What the skill is doing now: "approach" (following the path), "position"
  /// (turning to the push heading at the start place) or "push".
  std::string_view phase_name() const;
  const planning::Push& push() const { return push_; }

 private:
  enum class Phase { approach, position, push };
  bool moved_since_start(const WorldView& view) const;

  scenario::Robot robot_;
  PushSkillConfig config_;
  control::PathFollower follower_;
  control::Positioner positioner_;
  std::optional<control::PushController> pusher_;
  planning::Push push_;
  std::map<std::string, Vec2> started_at_;  // where each object was when the skill began
  Phase phase_ = Phase::approach;
  bool contact_ = false;
  SkillStatus status_ = SkillStatus::succeeded;
  double phase_began_ = 0.0;
};

}  // namespace terraclean::behavior
