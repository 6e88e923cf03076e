// Events from the difference of two snapshots.

#include "terraclean/console/event_tracker.hpp"

namespace terraclean::console {

std::string push_words(const planning::Push& push) {
  return std::string(planning::to_string(push.kind)) + " push of " + push.object;
}

std::vector<ConsoleEvent> EventTracker::update(const Snapshot& now) {
  std::vector<ConsoleEvent> events;
  const auto add = [&](const char* kind, std::string text) { events.push_back({now.elapsed, kind, std::move(text)}); };
  if (!started_) {
    started_ = true;
    last_ = now;
    if (now.push) add("push_started", push_words(*now.push));
    return events;
  }
  if (now.pushes_succeeded > last_.pushes_succeeded) {
    add("push_finished", (last_.push ? push_words(*last_.push) : std::string("push")) + " succeeded; " +
                             std::to_string(now.objects_left) + " objects left");
  }
  if (now.replans > last_.replans) {
    add("replan", "replanned" + (now.reason.empty() ? std::string() : ": " + now.reason));
  }
  if (now.push && (!last_.push || !planning::same_push(*last_.push, *now.push))) {
    add("push_started", push_words(*now.push));
  }
  if (now.robot_lost && !last_.robot_lost) add("robot_lost", "robot's marker lost: holding still");
  if (!now.robot_lost && last_.robot_lost) add("robot_found", "robot's marker found again");
  if (now.mode != last_.mode) {
    if (now.mode == RunMode::paused) add("operator", "paused by the operator");
    if (now.mode == RunMode::running && last_.mode == RunMode::paused) add("operator", "resumed by the operator");
    if (now.mode == RunMode::stopped) {
      add("operator", "STOP by the operator; robot " +
                          std::string(now.stop_acknowledged.value_or(false) ? "acknowledged" : "did not acknowledge"));
    }
    if (now.mode == RunMode::ended) add("end", now.outcome + (now.reason.empty() ? "" : ": " + now.reason));
  }
  // Link warnings at most once a second, each counting what happened since the last one.
  if (now.link && (!warned_ || now.elapsed - warned_at_ >= 1.0)) {
    const LinkStatus before = warned_.value_or(LinkStatus{});
    bool warned = false;
    if (now.link->bad_crc > before.bad_crc) {
      add("warning", std::to_string(now.link->bad_crc - before.bad_crc) + " frames with a bad CRC");
      warned = true;
    }
    if (now.link->sequence_lost > before.sequence_lost) {
      add("warning", std::to_string(now.link->sequence_lost - before.sequence_lost) + " frames lost on the link");
      warned = true;
    }
    if (now.link->overruns > before.overruns) {
      add("warning", std::to_string(now.link->overruns - before.overruns) + " control periods overran");
      warned = true;
    }
    if (warned || !warned_) {
      warned_ = *now.link;
      warned_at_ = now.elapsed;
    }
  }
  last_ = now;
  return events;
}

}  // namespace terraclean::console
