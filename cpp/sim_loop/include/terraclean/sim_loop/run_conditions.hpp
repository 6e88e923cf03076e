#pragma once
/// What a simulated run was run with, beyond its scenario and policy: the
/// seed, the odometry noise and what the executive saw through (ground
/// truth, or the synthetic camera with all its settings). A run file keeps
/// them under "conditions" (docs/formats.md, "Run"), so that the same run
/// can be simulated again: `terraclean report` replays it from them.

#include <nlohmann/json.hpp>
#include <string>

#include "terraclean/sim_loop/simulate.hpp"

namespace terraclean::sim_loop {

/// `options`' seed, odometry noise, perception and, for vision, camera:
/// {"seed", "odometry_noise", "perception": "truth" | "vision", "camera":
/// {tilt [rad], distance [m], image [w, h] px, distortion {k1, k2, p1, p2,
/// k3}, noise {gaussian, salt, blur, gradient, vignetting}, frame_rate
/// [1/s], latency [frames], jpeg_quality}}. The camera's noise seed is the
/// run's seed, so it is not written.
nlohmann::ordered_json conditions_to_json(const SimulateOptions& options);

/// Sets `options`' seed, odometry noise, perception and camera from
/// `conditions` as conditions_to_json() writes them. Throws
/// std::invalid_argument naming `source`, the field's JSON path (under
/// `/conditions`) and the value for a missing, unknown, mistyped or
/// out-of-range field; `options` is then unchanged.
void conditions_from_json(const nlohmann::ordered_json& conditions, const std::string& source,
                          SimulateOptions& options);

}  // namespace terraclean::sim_loop
