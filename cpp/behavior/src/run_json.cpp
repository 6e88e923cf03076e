#include "terraclean/behavior/run_json.hpp"

#include <cstdio>
#include <sstream>

#include "terraclean/scenario/json_layout.hpp"

namespace terraclean::behavior {

namespace {

nlohmann::ordered_json xy(const Vec2& p) { return nlohmann::ordered_json::array({p.x(), p.y()}); }

}  // namespace

nlohmann::ordered_json run_to_json(const RunResult& run) {
  nlohmann::ordered_json document;
  document["format"] = "terraclean-run";
  document["version"] = 1;
  document["policy"] = run.policy;
  document["outcome"] = std::string(to_string(run.outcome));
  document["reason"] = run.reason.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(run.reason);
  document["sim_time"] = run.sim_time;
  document["wall_time"] = run.wall_time;
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const ObjectResult& object : run.objects) {
    nlohmann::ordered_json entry;
    entry["id"] = object.id;
    entry["final_position"] = xy(object.final_position);
    entry["removed"] = object.removed;
    entry["removed_at"] = object.removed ? nlohmann::ordered_json(object.removed_at) : nlohmann::ordered_json(nullptr);
    objects.push_back(entry);
  }
  document["objects"] = objects;
  nlohmann::ordered_json robot;
  robot["final_pose"] = {run.final_pose.position.x(), run.final_pose.position.y(), run.final_pose.heading};
  robot["path_length"] = run.path_length;
  robot["time_outside"] = run.time_outside;
  document["robot"] = robot;
  document["pushes"] = {
      {"attempted", run.pushes_attempted}, {"succeeded", run.pushes_succeeded}, {"unchecked", run.pushes_unchecked}};
  document["replans"] = run.replans;
  document["collisions"] = run.collisions;
  if (!run.conditions.is_null()) {
    document["conditions"] = run.conditions;
  }
  return document;
}

std::string dump_run(const RunResult& run) { return scenario::layout_json(run_to_json(run)); }

std::string summarize(const RunResult& run) {
  std::size_t removed = 0;
  std::string left;
  for (const ObjectResult& object : run.objects) {
    if (object.removed) {
      ++removed;
    } else {
      left += (left.empty() ? "" : ", ") + object.id;
    }
  }
  char line[320];
  std::ostringstream text;
  std::snprintf(line, sizeof line, "outcome: %s after %.1f s simulated (%.3f s wall, %.0fx real time)\n",
                std::string(to_string(run.outcome)).c_str(), run.sim_time, run.wall_time,
                run.wall_time > 0.0 ? run.sim_time / run.wall_time : 0.0);
  text << line;
  if (!run.reason.empty()) {
    text << "reason: " << run.reason << '\n';
  }
  std::snprintf(line, sizeof line,
                "objects out: %zu of %zu; pushes %zu attempted, %zu succeeded; %zu replans; %zu collisions\n",
                removed, run.objects.size(), run.pushes_attempted, run.pushes_succeeded, run.replans, run.collisions);
  text << line;
  if (run.pushes_unchecked > 0) {
    std::snprintf(line, sizeof line, "contact pushes where no push met the conditions: %zu\n", run.pushes_unchecked);
    text << line;
  }
  std::snprintf(line, sizeof line, "robot: travelled %.2f m, %.1f s fully outside\n", run.path_length,
                run.time_outside);
  text << line;
  if (!left.empty()) {
    text << "left on the territory: " << left << '\n';
  }
  return text.str();
}

}  // namespace terraclean::behavior
