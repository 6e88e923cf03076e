#pragma once
/// The detections format `terraclean-detections` version 1 (docs/formats.md,
/// "Detections"): one frame's territory, tracked objects and robot, in floor
/// coordinates [m].

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "terraclean/vision/tracker.hpp"

namespace terraclean::vision {

inline constexpr std::string_view kDetectionsFormat = "terraclean-detections";
inline constexpr int kDetectionsVersion = 1;

/// The detections as a JSON document, keys in the documented order:
/// `territory` ({"circle": {"center", "radius"}}, {"polygon": [[x, y], ...]}
/// or null), `objects` (id, position, radius, inside), `robot` ({pose: [x, y,
/// heading], stale, age} or null) and `robot_lost`. Throws std::domain_error
/// naming the field if a number is not finite.
nlohmann::ordered_json detections_to_json(const Detections& detections);

/// detections_to_json() on one line, without a final newline: the line per
/// frame that `terraclean detect --camera` writes.
std::string dump_detections_line(const Detections& detections);

}  // namespace terraclean::vision
