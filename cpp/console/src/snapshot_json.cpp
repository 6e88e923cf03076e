// Snapshots as the console's JSON messages.

#include "terraclean/console/snapshot_json.hpp"

#include "terraclean/planning/plan_json.hpp"

namespace terraclean::console {

const char* to_string(ObjectState state) {
  switch (state) {
    case ObjectState::seen:
      return "seen";
    case ObjectState::unseen:
      return "unseen";
    case ObjectState::hidden:
      return "hidden";
    case ObjectState::gone:
      return "gone";
  }
  return "seen";
}

const char* to_string(RunMode mode) {
  switch (mode) {
    case RunMode::running:
      return "running";
    case RunMode::paused:
      return "paused";
    case RunMode::stopped:
      return "stopped";
    case RunMode::ended:
      return "ended";
  }
  return "running";
}

nlohmann::ordered_json status_message(const Snapshot& snapshot, std::optional<std::uint64_t> frame,
                                      double frame_age) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const ObjectMark& object : snapshot.objects) {
    objects.push_back({{"id", object.id},
                       {"position", {object.position.x(), object.position.y()}},
                       {"radius", object.radius},
                       {"state", to_string(object.state)}});
  }
  nlohmann::ordered_json message = {
      {"type", "status"},
      {"elapsed", snapshot.elapsed},
      {"run_time", snapshot.run_time},
      {"mode", to_string(snapshot.mode)},
      {"outcome", snapshot.outcome},
      {"state", snapshot.state},
      {"reason", snapshot.reason},
      {"robot",
       {{"pose", {snapshot.robot.position.x(), snapshot.robot.position.y(), snapshot.robot.heading}},
        {"lost", snapshot.robot_lost},
        {"stale", snapshot.robot_stale}}},
      {"objects", objects},
      {"push", snapshot.push ? planning::push_to_json(*snapshot.push) : nlohmann::ordered_json(nullptr)},
      {"counts",
       {{"objects_left", snapshot.objects_left},
        {"pushes_attempted", snapshot.pushes_attempted},
        {"pushes_succeeded", snapshot.pushes_succeeded},
        {"replans", snapshot.replans}}},
      {"loop", {{"period", snapshot.loop_period}, {"median_period", snapshot.loop_period_median}}},
  };
  if (snapshot.link) {
    const LinkStatus& link = *snapshot.link;
    const auto optional = [](const std::optional<double>& value) {
      return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
    };
    message["link"] = {{"frames_ok", link.frames_ok},
                       {"bad_crc", link.bad_crc},
                       {"sequence_lost", link.sequence_lost},
                       {"commands_sent", link.commands_sent},
                       {"telemetry_received", link.telemetry_received},
                       {"overruns", link.overruns},
                       {"since_telemetry", link.since_telemetry},
                       {"battery", optional(link.battery)},
                       {"left_speed", optional(link.left_speed)},
                       {"right_speed", optional(link.right_speed)}};
  } else {
    message["link"] = nullptr;
  }
  message["stop_acknowledged"] =
      snapshot.stop_acknowledged ? nlohmann::ordered_json(*snapshot.stop_acknowledged) : nlohmann::ordered_json(nullptr);
  message["frame"] = frame ? nlohmann::ordered_json({{"index", *frame}, {"age", frame_age}})
                           : nlohmann::ordered_json(nullptr);
  return message;
}

}  // namespace terraclean::console
