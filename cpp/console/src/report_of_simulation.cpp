// A simulate run file's report, by replaying the run.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "terraclean/behavior/policy.hpp"
#include "terraclean/sim_loop/run_conditions.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/console/report_sources.hpp"
#include "terraclean/console/snapshot_of.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::console {

namespace {

/// `run[key]` as T, or std::invalid_argument naming the file and the field.
template <typename T>
T field(const nlohmann::ordered_json& run, const std::string& path, const nlohmann::json::json_pointer& key) {
  try {
    return run.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(path + ": " + key.to_string() + ": missing or of the wrong type, not a terraclean-run");
  }
}

}  // namespace

RunReport report_of_simulation(const nlohmann::ordered_json& run, const std::string& path,
                               const scenario::Scenario& scenario, std::optional<std::uint64_t> seed,
                               double sample_rate) {
  if (field<std::string>(run, path, "/format"_json_pointer) != "terraclean-run") {
    throw std::invalid_argument(path + ": /format: must be terraclean-run, got " + run["format"].dump());
  }
  const std::string policy = field<std::string>(run, path, "/policy"_json_pointer);
  sim_loop::SimulateOptions options;
  try {
    options.executive = behavior::policy_config(policy);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(path + ": /policy: " + error.what());
  }
  options.policy = policy;
  if (run.contains("conditions")) {
    // The run file says how it was run: seed, perception and camera.
    sim_loop::conditions_from_json(run["conditions"], path, options);
    if (seed && *seed != options.seed) {
      throw std::invalid_argument(path + ": /conditions/seed: the run was simulated with seed " +
                                  std::to_string(options.seed) + ", not " + std::to_string(*seed) +
                                  " (leave --seed out: the file's is used)");
    }
  } else {
    options.seed = seed.value_or(0);  // a run file written before runs recorded their conditions
  }
  const std::string perception(sim_loop::to_string(options.perception));

  RunReport report;
  report.source = "simulate";
  report.title = scenario.name + ": simulate, " + policy;
  report.scenario = scenario::scenario_to_json(scenario);
  EventTracker tracker;
  double next_sample = 0.0;
  options.executive_observer = [&](const behavior::Executive& executive, const sim::Simulator& simulator) {
    Snapshot snapshot = snapshot_of(executive, sim_loop::SimPerception(simulator).observe());
    snapshot.elapsed = snapshot.run_time;
    for (ConsoleEvent& event : tracker.update(snapshot)) report.events.push_back(std::move(event));
    if (snapshot.run_time + 1e-9 >= next_sample) {
      next_sample += 1.0 / sample_rate;
      report.samples.push_back(std::move(snapshot));
    }
  };
  const behavior::RunResult replay = sim_loop::simulate(scenario, options);

  // The replay must be the run of the file.
  const auto differs = [&](const std::string& key, const std::string& file_value, const std::string& replay_value) {
    std::ostringstream message;
    message << path << ": " << key << ": the replay of " << scenario.name << " with policy " << policy << ", seed "
            << options.seed << " and perception " << perception << " gives " << replay_value << ", the file "
            << file_value << " (was it run on another scenario" << (run.contains("conditions") ? "" : ", seed or perception")
            << "?)";
    throw std::invalid_argument(message.str());
  };
  const std::string outcome = field<std::string>(run, path, "/outcome"_json_pointer);
  if (outcome != behavior::to_string(replay.outcome)) differs("/outcome", outcome, std::string(behavior::to_string(replay.outcome)));
  const double sim_time = field<double>(run, path, "/sim_time"_json_pointer);
  if (std::abs(sim_time - replay.sim_time) > 1e-6) differs("/sim_time", std::to_string(sim_time), std::to_string(replay.sim_time));
  const auto succeeded = field<std::size_t>(run, path, "/pushes/succeeded"_json_pointer);
  if (succeeded != replay.pushes_succeeded) {
    differs("/pushes/succeeded", std::to_string(succeeded), std::to_string(replay.pushes_succeeded));
  }

  // The end, as the last sample; the tracker gives its events (the last push's end comes with the run's).
  Snapshot last = report.samples.empty() ? Snapshot{} : report.samples.back();
  mark_run_end(last, replay, scenario);
  last.elapsed = last.run_time;
  for (ConsoleEvent& event : tracker.update(last)) report.events.push_back(std::move(event));
  report.samples.push_back(std::move(last));
  report.summary = {{"outcome", outcome},
                    {"simulated time [s]", sim_time},
                    {"policy", policy},
                    {"seed", options.seed},
                    {"perception", perception},
                    {"pushes attempted", replay.pushes_attempted},
                    {"pushes succeeded", replay.pushes_succeeded},
                    {"replans", replay.replans},
                    {"collisions", replay.collisions},
                    {"path length [m]", replay.path_length},
                    {"time outside [s]", replay.time_outside}};
  return report;
}

}  // namespace terraclean::console
