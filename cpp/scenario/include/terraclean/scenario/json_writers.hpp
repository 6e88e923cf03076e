#pragma once
/// Pieces shared by the writers of the project's JSON formats (scenario,
/// plan, detections): numbers checked to be finite, points, and the
/// territory. `writer` names the writing function and `path` the JSON
/// pointer of the value, for the error.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/types.hpp"

namespace terraclean::scenario {

/// `value`, or std::domain_error "<writer>: <path>: must be a finite
/// number, got NaN" (or Infinity, -Infinity): JSON has no words for them,
/// and nlohmann would write null.
double finite_number(double value, std::string_view writer, const std::string& path);

/// [x, y], each finite.
nlohmann::ordered_json point_json(const geometry::Vec2& p, std::string_view writer, const std::string& path);

/// {"circle": {"center": [x, y], "radius": r}} or {"polygon": [[x, y], ...]},
/// as the scenario format writes a territory; `path` is the territory's.
nlohmann::ordered_json territory_json(const geometry::ConvexRegion& territory, std::string_view writer,
                                      const std::string& path);

}  // namespace terraclean::scenario
