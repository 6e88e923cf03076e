#pragma once
/// The robot link's frame counters as JSON, as `terraclean control` and
/// `terraclean robot-sim` report them (docs/robot.md).

#include <nlohmann/json.hpp>

#include "terraclean/firmware/frame_decoder.hpp"

namespace terraclean::link {

/// {"frames_ok", "bad_crc", "bad_length", "bad_flags", "unknown_message",
/// "bad_signature", "replayed", "unsigned_refused", "sequence_lost",
/// "garbage_bytes"}, in that order.
nlohmann::ordered_json counters_json(const firmware::LinkCounters& counters);

}  // namespace terraclean::link
