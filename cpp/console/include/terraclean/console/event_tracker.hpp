#pragma once
/// The console's event log, derived from successive snapshots: pushes
/// started and finished, replans, the robot's marker lost and found, the
/// operator's pause and stop, link warnings, and the run's end.

#include <optional>
#include <string>
#include <vector>

#include "terraclean/console/snapshot.hpp"

namespace terraclean::console {

struct ConsoleEvent {
  double elapsed = 0.0;  ///< Wall time since the program started [s].
  std::string kind;      ///< "push_started", "push_finished", "replan", "robot_lost", "robot_found", "operator", "warning", "end".
  std::string text;      ///< One line for a person.
};

/// A push as the events name it, e.g. "out push of can3".
std::string push_words(const planning::Push& push);

class EventTracker {
 public:
  /// The events between the last snapshot and `now`; none for the first.
  std::vector<ConsoleEvent> update(const Snapshot& now);

 private:
  bool started_ = false;
  Snapshot last_;
  std::optional<LinkStatus> warned_;  // the link's counts when the last warning was given
  double warned_at_ = 0.0;            // [s]
};

}  // namespace terraclean::console
