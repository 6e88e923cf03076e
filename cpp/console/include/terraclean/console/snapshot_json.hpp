#pragma once
/// The console's JSON messages (docs/console.md, "Messages").

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>

#include "terraclean/console/snapshot.hpp"

namespace terraclean::console {

/// The "status" message: `snapshot`, plus the number and age [s] of the
/// newest camera frame when there is one.
nlohmann::ordered_json status_message(const Snapshot& snapshot, std::optional<std::uint64_t> frame,
                                      double frame_age);

}  // namespace terraclean::console
