#include "terraclean/link/counters_json.hpp"

namespace terraclean::link {

nlohmann::ordered_json counters_json(const firmware::LinkCounters& counters) {
  return {{"frames_ok", counters.frames_ok},
          {"bad_crc", counters.bad_crc},
          {"bad_length", counters.bad_length},
          {"bad_flags", counters.bad_flags},
          {"unknown_message", counters.unknown_message},
          {"bad_signature", counters.bad_signature},
          {"replayed", counters.replayed},
          {"unsigned_refused", counters.unsigned_refused},
          {"sequence_lost", counters.sequence_lost},
          {"garbage_bytes", counters.garbage_bytes}};
}

}  // namespace terraclean::link
