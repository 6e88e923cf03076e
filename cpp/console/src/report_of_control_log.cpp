// A control --log file's report.

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "terraclean/console/event_tracker.hpp"
#include "terraclean/console/report_sources.hpp"
#include "terraclean/planning/plan_json.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/problem.hpp"

namespace terraclean::console {

namespace {

/// What went wrong where: "FILE:LINE: /field: ...".
std::invalid_argument bad_line(const std::string& path, std::size_t line, const std::string& what) {
  return std::invalid_argument(path + ":" + std::to_string(line) + ": " + what);
}

geometry::Vec2 point(const nlohmann::json& value) { return {value.at(0).get<double>(), value.at(1).get<double>()}; }

}  // namespace

RunReport report_of_control_log(const std::string& path, const std::optional<scenario::Scenario>& scenario,
                                double sample_rate) {
  std::ifstream file(path);
  if (!file) {
    throw std::invalid_argument(path + ": cannot read");
  }
  RunReport report;
  report.source = "control";
  std::string scenario_name = scenario ? scenario->name : "control run";
  nlohmann::ordered_json territory;
  std::optional<Snapshot> last;
  std::size_t initial_objects = 0;
  double next_sample = 0.0;
  bool ended = false;
  // The executive's push under way and its counts, from "push" and
  // "push_end" records (logs from before those records have none).
  std::optional<planning::Push> push;
  bool pushes_logged = false;
  std::size_t attempted = 0;
  std::size_t succeeded = 0;
  std::string text;
  std::size_t number = 0;
  while (std::getline(file, text)) {
    ++number;
    if (text.empty()) continue;
    nlohmann::json record;
    try {
      record = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& error) {
      throw bad_line(path, number, std::string("not JSON: ") + error.what());
    }
    if (!record.is_object() || !record.contains("type") || !record["type"].is_string() || !record.contains("time") ||
        !record["time"].is_number()) {
      throw bad_line(path, number, "/type, /time: a control log record needs a string type and a number time, got " +
                                       text.substr(0, 80));
    }
    const std::string type = record["type"];
    const double time = record["time"];
    try {
      if (type == "start") {
        if (!scenario) scenario_name = record.value("scenario", scenario_name);
        report.summary["robot"] = record.value("robot", "");
        report.summary["camera"] = record.value("camera", "");
        report.summary["rate [Hz]"] = record.value("rate", 0.0);
      } else if (type == "frame") {
        const nlohmann::json& detections = record.at("detections");
        if (territory.is_null() && !detections.at("territory").is_null()) territory = detections["territory"];
        Snapshot sample;
        sample.run_time = time;
        sample.elapsed = time;
        sample.state = "";
        for (const nlohmann::json& object : detections.at("objects")) {
          const bool inside = object.at("inside").get<bool>();
          sample.objects.push_back({object.at("id").get<std::string>(), point(object.at("position")),
                                    object.at("radius").get<double>(), inside ? ObjectState::seen : ObjectState::gone});
          sample.objects_left += inside ? 1 : 0;
        }
        initial_objects = std::max(initial_objects, sample.objects.size());
        const nlohmann::json& robot = detections.at("robot");
        if (!robot.is_null()) {
          const nlohmann::json& pose = robot.at("pose");
          sample.robot = {point(pose), pose.at(2).get<double>()};
          sample.robot_stale = robot.at("stale").get<bool>();
        }
        sample.robot_lost = detections.at("robot_lost").get<bool>();
        if (pushes_logged) {
          sample.push = push;
          sample.state = push ? "push" : "plan";
          sample.pushes_attempted = attempted;
          sample.pushes_succeeded = succeeded;
        } else {
          sample.pushes_succeeded = initial_objects - sample.objects_left;  // objects out so far
        }
        if (last) {
          for (const ObjectMark& object : sample.objects) {
            const auto before = std::find_if(last->objects.begin(), last->objects.end(),
                                             [&](const ObjectMark& o) { return o.id == object.id; });
            if (object.state == ObjectState::gone && before != last->objects.end() && before->state != ObjectState::gone) {
              report.events.push_back({time, "push_finished", object.id + " out; " + std::to_string(sample.objects_left) +
                                                                 " objects left"});
            }
          }
          if (sample.robot_lost && !last->robot_lost) report.events.push_back({time, "robot_lost", "robot's marker lost"});
          if (!sample.robot_lost && last->robot_lost) report.events.push_back({time, "robot_found", "robot's marker found"});
        }
        if (time + 1e-9 >= next_sample) {
          next_sample = time + 1.0 / sample_rate;
          report.samples.push_back(sample);
        }
        last = std::move(sample);
      } else if (type == "push" || type == "push_end") {
        pushes_logged = true;
        attempted = record.at("pushes").at("attempted").get<std::size_t>();
        succeeded = record.at("pushes").at("succeeded").get<std::size_t>();
        if (type == "push") {
          try {
            push = planning::push_from_json(record.at("push"), path + ":" + std::to_string(number) + ": /push");
          } catch (const terraclean::scenario::ScenarioError& error) {
            throw std::invalid_argument(error.what());
          }
          report.events.push_back({time, "push_started", push_words(*push)});
        } else {
          push.reset();
        }
      } else if (type == "operator") {
        report.events.push_back({time, "operator", record.at("action").get<std::string>() + " from " +
                                                       record.at("client").get<std::string>()});
      } else if (type == "end") {
        ended = true;
        const std::string outcome = record.at("outcome").get<std::string>();
        const std::string reason = record.value("reason", "");
        report.events.push_back({time, "end", outcome + (reason.empty() ? "" : ": " + reason)});
        report.summary["outcome"] = outcome;
        report.summary["reason"] = reason;
        report.summary["stop acknowledged"] = record.value("stop_acknowledged", false);
        if (record.contains("loop")) {
          report.summary["loop median period [ms]"] = record["loop"].value("median_period", 0.0) * 1000.0;
          report.summary["loop p99 period [ms]"] = record["loop"].value("p99_period", 0.0) * 1000.0;
        }
        if (record.contains("pushes")) {
          report.summary["pushes attempted"] = record["pushes"].value("attempted", 0);
          report.summary["pushes succeeded"] = record["pushes"].value("succeeded", 0);
        }
        if (record.contains("link")) {
          report.summary["commands sent"] = record["link"].value("commands_sent", 0);
          report.summary["telemetry received"] = record["link"].value("telemetry_received", 0);
        }
        report.summary["run time [s]"] = time;
        if (last) {
          Snapshot final_sample = *last;
          final_sample.run_time = time;
          final_sample.mode = RunMode::ended;
          final_sample.outcome = outcome;
          report.samples.push_back(final_sample);
        }
      }
    } catch (const nlohmann::json::exception& error) {
      throw bad_line(path, number, "a " + type + " record: " + error.what());
    }
  }
  if (report.samples.empty()) {
    throw std::invalid_argument(path + ": no frame records: not a control --log file, or the run saw no frame");
  }
  if (!ended) {
    report.events.push_back({report.samples.back().run_time, "end", "the log ends without an end record (killed?)"});
  }
  if (scenario) {
    report.scenario = scenario::scenario_to_json(*scenario);
  } else {
    if (territory.is_null()) {
      throw std::invalid_argument(path + ": no frame found the territory; give --scenario");
    }
    report.scenario = {{"format", "terraclean-scenario"}, {"version", 1}, {"name", scenario_name},
                       {"territory", territory}, {"line_width", 0.05},
                       {"robot", {{"maneuver_radius", 0.11}, {"footprint", {{"length", 0.15}, {"width", 0.13}}}}}};
  }
  report.title = scenario_name + ": control";
  return report;
}

}  // namespace terraclean::console
