#pragma once
/// The run file format `terraclean-run` version 1 (docs/formats.md, "Run").

#include <nlohmann/json.hpp>
#include <string>

#include "terraclean/behavior/run.hpp"

namespace terraclean::behavior {

/// The run as a JSON document, keys in the documented order, plus "reason"
/// (null unless the outcome is impossible or failed). The trajectory is not
/// written.
nlohmann::ordered_json run_to_json(const RunResult& run);

/// run_to_json() as text in the project's layout, with a final newline.
std::string dump_run(const RunResult& run);

/// A few lines for a terminal: outcome, times, pushes, objects left.
std::string summarize(const RunResult& run);

}  // namespace terraclean::behavior
