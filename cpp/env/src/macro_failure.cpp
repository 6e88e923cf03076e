#include "terraclean/env/macro_failure.hpp"

#include <stdexcept>
#include <string>

namespace terraclean::env {

std::string_view to_string(MacroFailure failure) {
  switch (failure) {
    case MacroFailure::none:
      return "";
    case MacroFailure::object_absent:
      return "object_absent";
    case MacroFailure::no_clear_corridor:
      return "no_clear_corridor";
    case MacroFailure::start_outside:
      return "start_outside";
    case MacroFailure::start_blocked:
      return "start_blocked";
    case MacroFailure::no_path:
      return "no_path";
    case MacroFailure::not_examined:
      return "not_examined";
    case MacroFailure::object_pushable:
      return "object_pushable";
    case MacroFailure::push_exists:
      return "push_exists";
    case MacroFailure::contacts_spent:
      return "contacts_spent";
    case MacroFailure::objects_moved:
      return "objects_moved";
    case MacroFailure::approach_timeout:
      return "approach_timeout";
    case MacroFailure::push_failed:
      return "push_failed";
    case MacroFailure::time_limit:
      return "time_limit";
  }
  return "unknown";
}

MacroFailure macro_failure(planning::FailureReason reason) {
  switch (reason) {
    case planning::FailureReason::no_clear_corridor:
      return MacroFailure::no_clear_corridor;
    case planning::FailureReason::start_outside:
      return MacroFailure::start_outside;
    case planning::FailureReason::start_blocked:
      return MacroFailure::start_blocked;
    case planning::FailureReason::no_path:
      return MacroFailure::no_path;
    case planning::FailureReason::not_examined:
      return MacroFailure::not_examined;
  }
  return MacroFailure::not_examined;
}

MacroFailure macro_failure(behavior::SkillStatus status) {
  switch (status) {
    case behavior::SkillStatus::objects_moved:
      return MacroFailure::objects_moved;
    case behavior::SkillStatus::approach_timeout:
      return MacroFailure::approach_timeout;
    case behavior::SkillStatus::push_failed:
      return MacroFailure::push_failed;
    case behavior::SkillStatus::running:
    case behavior::SkillStatus::succeeded:
      break;
  }
  throw std::invalid_argument("macro_failure: a skill that is " + std::string(behavior::to_string(status)) +
                              " has not failed");
}

std::ostream& operator<<(std::ostream& out, MacroFailure failure) {
  const std::string_view name = to_string(failure);
  return out << (name.empty() ? std::string_view("none") : name);
}

}  // namespace terraclean::env
