#pragma once
/// The per-run secret that control actions must carry: anyone who can reach
/// the console's port sees the view, only whoever has the URL the program
/// printed can pause or stop the robot.

#include <string>
#include <string_view>

namespace terraclean::console {

/// 32 lower-case hex digits (128 bits) from the system's random source.
std::string make_access_token();

/// True when `offered` equals `token`, compared in time independent of
/// where they differ.
bool token_matches(std::string_view token, std::string_view offered);

}  // namespace terraclean::console
