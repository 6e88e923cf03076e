#pragma once
// Exit statuses of `terraclean` (docs/architecture.md, "The command-line
// contract"), and the one place that turns exceptions into them.

#include <functional>

namespace terraclean::apps {

inline constexpr int kSuccess = 0;
inline constexpr int kTaskFailed = 1;  ///< The task could not be done (impossible, timeout).
inline constexpr int kBadInput = 2;    ///< Bad input; the message names the problem.
inline constexpr int kInternal = 3;    ///< A bug: please report it.

/// Runs `command`, printing any error to stderr, and returns its status:
/// ScenarioError and other input errors give kBadInput, anything else
/// kInternal.
int run_reporting_errors(const std::function<int()>& command);

}  // namespace terraclean::apps
