#pragma once
/// A run as one self-contained HTML file (`terraclean report`): the
/// territory, the robot's trajectory, the objects and the pushes on a
/// timeline slider, and the status panels. It opens in a browser with no
/// server and no network: the page's scripts and the run's data are inside.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "terraclean/console/event_tracker.hpp"
#include "terraclean/console/snapshot.hpp"

namespace terraclean::console {

struct RunReport {
  std::string title;                 ///< E.g. "kegelring-8: simulate, primitive".
  std::string source;                ///< "control" (a control --log) or "simulate" (a run file).
  nlohmann::ordered_json scenario;   ///< A terraclean-scenario document: territory, line width, robot.
  std::vector<Snapshot> samples;     ///< The run over time, in order; `run_time` is the timeline's clock [s].
  std::vector<ConsoleEvent> events;  ///< `elapsed` on the same clock as the samples' run_time [s].
  nlohmann::ordered_json summary;    ///< Name-value pairs for the summary panel, in order.
};

/// The report's data as the page reads it (docs/console.md, "The run report").
nlohmann::ordered_json report_to_json(const RunReport& report);

/// The whole HTML file.
std::string report_html(const RunReport& report);

}  // namespace terraclean::console
