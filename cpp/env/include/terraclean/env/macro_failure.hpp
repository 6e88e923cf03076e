#pragma once
/// Why a macro step did not push: StepResult::macro_failure, and each
/// action's reason in the macro examination. Python sees the names
/// (info["macro_failure"]).

#include <ostream>
#include <string_view>

#include "terraclean/behavior/push_skill.hpp"
#include "terraclean/planning/plan.hpp"

namespace terraclean::env {

enum class MacroFailure {
  none,               ///< The macro pushed (its name is "").
  object_absent,      ///< The slot holds no object on the territory.
  // A condition that does not hold (planning::FailureReason):
  no_clear_corridor,  ///< Condition 1.
  start_outside,      ///< Condition 2: F_MR at the start place leaves the territory.
  start_blocked,      ///< Condition 2: F_MR at the start place meets another object.
  no_path,            ///< Condition 3.
  not_examined,       ///< Planning was cancelled before the object was examined.
  // Why an extended (v1) action is not open:
  object_pushable,    ///< A relocation of an object that an out push can take.
  push_exists,        ///< A contact push where an out or group push exists.
  contacts_spent,     ///< No contact push left this episode.
  // How the push skill failed (behavior::SkillStatus):
  objects_moved,      ///< Objects moved before the push began.
  approach_timeout,   ///< The start place was not reached in time.
  push_failed,        ///< The push ended with the object still on the territory (or off its target).
  time_limit,         ///< The episode's time ran out during the push.
};

/// "" for none, otherwise the enumerator's name ("no_path").
std::string_view to_string(MacroFailure failure);
/// The failure for a planner's reason.
MacroFailure macro_failure(planning::FailureReason reason);
/// The failure for a skill that ended without success: objects_moved,
/// approach_timeout or push_failed. Throws std::invalid_argument for
/// running or succeeded.
MacroFailure macro_failure(behavior::SkillStatus status);

/// The name, as to_string(), for test messages and logs.
std::ostream& operator<<(std::ostream& out, MacroFailure failure);

}  // namespace terraclean::env
