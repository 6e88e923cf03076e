// Wall clock to signing timestamp, through the firmware's conversion.

#include "terraclean/link/signing_clock.hpp"

#include "terraclean/firmware/signing.hpp"

namespace terraclean::link {

std::uint64_t signing_timestamp(std::chrono::system_clock::time_point time) {
  const auto micros = std::chrono::duration_cast<std::chrono::microseconds>(time.time_since_epoch()).count();
  return firmware::signing_timestamp_from_unix_micros(micros < 0 ? 0 : static_cast<std::uint64_t>(micros));
}

}  // namespace terraclean::link
