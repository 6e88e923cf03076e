#pragma once
// SIGINT and SIGTERM as a request to stop, for the long-running commands
// (robot-sim, control): the handler only sets a flag that their loops check
// every period, so they can stop the robot and write their reports.

namespace terraclean::apps {

/// Installs the handlers (without SA_RESTART: a blocking wait returns early).
void install_stop_signals();
/// True once SIGINT or SIGTERM arrived.
bool stop_requested();
/// The signal that asked to stop (SIGINT, SIGTERM), or 0.
int stop_signal();

}  // namespace terraclean::apps
