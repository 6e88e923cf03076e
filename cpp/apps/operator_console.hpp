#pragma once
// The operator console of `control` and `simulate --realtime` (--ui PORT,
// --ui-bind ADDR; docs/console.md): the options, and the glue between a
// run's loop and the console server. The loop calls publish() once per
// period and offer_frame() with each camera frame; neither waits for a
// browser.

#include <CLI/CLI.hpp>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "terraclean/console/console_server.hpp"
#include "terraclean/console/event_tracker.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/vision/frame_source.hpp"

namespace terraclean::apps {

struct ConsoleArguments {
  int port = -1;                   ///< --ui; -1: no console, 0: any free port.
  std::string bind = "127.0.0.1";  ///< --ui-bind.
  bool enabled() const { return port >= 0; }
};

/// Adds --ui and --ui-bind to `command`.
void add_console_options(CLI::App& command, ConsoleArguments& arguments);
/// Throws std::invalid_argument naming the option for a port outside
/// 0..65535, or --ui-bind without --ui.
void validate_console_options(const ConsoleArguments& arguments, bool ui_bind_given);

class OperatorConsole {
 public:
  using Clock = console::Clock;
  /// Starts the console server; `calibration` when the run has camera frames.
  /// Throws link::LinkError if it cannot listen (open_operator_console() names the option).
  OperatorConsole(const ConsoleArguments& arguments, const scenario::Scenario& scenario,
                  std::optional<vision::Calibration> calibration, Clock::time_point began);

  /// The address to open, with the run's control token.
  std::string url() const { return server_.url(); }

  /// One period's state: fills in the elapsed time and the loop periods,
  /// derives the events, and hands it to the server.
  void publish(console::Snapshot snapshot, Clock::time_point now);
  /// Hands the server a copy of `frame` with what to draw on it, when a
  /// browser watches and the last one is old enough; otherwise does nothing.
  void offer_frame(const vision::Frame& frame, const vision::Detections& detections,
                   const planning::Push* push, const console::Snapshot* objects_from, double maneuver_radius);
  /// The next operator action, without waiting.
  std::optional<console::OperatorCommand> take_command() { return server_.take_command(); }
  /// Waits up to `timeout` until the open streams have had the last
  /// snapshot, so that a browser sees how the run ended.
  void flush(std::chrono::milliseconds timeout);

 private:
  console::ConsoleServer server_;
  console::EventTracker events_;
  Clock::time_point began_;
  std::optional<Clock::time_point> last_publish_;
  std::deque<double> periods_;  // the recent loop periods [s]
};

/// The console of `arguments`, or nullptr without --ui. Throws
/// std::invalid_argument naming --ui and the address if it cannot listen.
std::unique_ptr<OperatorConsole> open_operator_console(const ConsoleArguments& arguments,
                                                       const scenario::Scenario& scenario,
                                                       std::optional<vision::Calibration> calibration,
                                                       OperatorConsole::Clock::time_point began);

}  // namespace terraclean::apps
