#pragma once
/// The PC's signing clock: the signing timestamp [10 us since 2015-01-01
/// 00:00 UTC] of a wall-clock time.

#include <chrono>
#include <cstdint>

namespace terraclean::link {

/// Signing timestamp of `time` [10 us since 2015-01-01 00:00:00 UTC].
std::uint64_t signing_timestamp(std::chrono::system_clock::time_point time);

/// Signing timestamp of now.
inline std::uint64_t signing_timestamp_now() { return signing_timestamp(std::chrono::system_clock::now()); }

}  // namespace terraclean::link
