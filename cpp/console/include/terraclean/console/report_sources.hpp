#pragma once
/// Where a run report's timeline comes from: a `control --log` JSON-lines
/// file, or a `simulate` run file replayed in the simulator.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "terraclean/console/run_report.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::console {

/// The report of a `control --log` file: the robot and the objects of every
/// logged frame (at most `sample_rate` a second [Hz]), objects going out,
/// the marker lost and found, operator actions, and the end record as the
/// summary. `scenario` gives the robot's footprint and the territory when
/// known; otherwise the first territory the camera found is used. Throws
/// std::invalid_argument naming the file, the line and the field for a
/// line that is not a log record.
RunReport report_of_control_log(const std::string& path, const std::optional<scenario::Scenario>& scenario,
                                double sample_rate = 10.0);

/// The report of a `simulate --json` run file (`run`, read from `path`):
/// the run has no timeline of its own, so it is replayed from `scenario`
/// with its policy and its conditions (seed, perception and camera: see
/// sim_loop/run_conditions.hpp), in the simulator, which gives the same run
/// for the same inputs; the replay is sampled `sample_rate` times a
/// simulated second [Hz]. `seed` is for run files that do not record their
/// conditions (default 0); given for one that does, it must be the file's.
/// Throws std::invalid_argument naming the field when the replay ends
/// differently from the file (another scenario, or for an old file another
/// seed or perception).
RunReport report_of_simulation(const nlohmann::ordered_json& run, const std::string& path,
                               const scenario::Scenario& scenario, std::optional<std::uint64_t> seed = std::nullopt,
                               double sample_rate = 10.0);

}  // namespace terraclean::console
