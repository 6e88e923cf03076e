// The operator console's options and its feed from a run's loop.

#include "operator_console.hpp"

#include <algorithm>
#include <thread>
#include <vector>

#include "terraclean/link/link.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::apps {

namespace {

/// Periods kept for the console's median [count]: 3 s at 30 Hz.
constexpr std::size_t kRecentPeriods = 90;

}  // namespace

void add_console_options(CLI::App& command, ConsoleArguments& arguments) {
  command.add_option("--ui", arguments.port,
                     "Serve the live operator console on this TCP port (0: any free one); the URL with the "
                     "run's control token is printed");
  command.add_option("--ui-bind", arguments.bind,
                     "Address the console listens on; anyone who reaches it sees the view, only the printed URL "
                     "controls the robot")
      ->capture_default_str();
}

void validate_console_options(const ConsoleArguments& arguments, bool ui_bind_given) {
  if (arguments.port < -1 || arguments.port > 65535) {
    throw std::invalid_argument("--ui must be a TCP port 0..65535 (0: any free one), got " +
                                std::to_string(arguments.port));
  }
  if (ui_bind_given && !arguments.enabled()) {
    throw std::invalid_argument("--ui-bind needs --ui PORT");
  }
}

OperatorConsole::OperatorConsole(const ConsoleArguments& arguments, const scenario::Scenario& scenario,
                                 std::optional<vision::Calibration> calibration, Clock::time_point began)
    : server_(
          [&] {
            console::ConsoleConfig config;
            config.host = arguments.bind;
            config.port = static_cast<std::uint16_t>(arguments.port);
            return config;
          }(),
          scenario::scenario_to_json(scenario), std::move(calibration)),
      began_(began) {}

std::unique_ptr<OperatorConsole> open_operator_console(const ConsoleArguments& arguments,
                                                       const scenario::Scenario& scenario,
                                                       std::optional<vision::Calibration> calibration,
                                                       OperatorConsole::Clock::time_point began) {
  if (!arguments.enabled()) {
    return nullptr;
  }
  try {
    return std::make_unique<OperatorConsole>(arguments, scenario, std::move(calibration), began);
  } catch (const link::LinkError& error) {
    throw std::invalid_argument(std::string("--ui ") + std::to_string(arguments.port) + " --ui-bind " + arguments.bind +
                                ": " + error.what());
  }
}

void OperatorConsole::publish(console::Snapshot snapshot, Clock::time_point now) {
  snapshot.elapsed = std::chrono::duration<double>(now - began_).count();
  if (last_publish_) {
    periods_.push_back(std::chrono::duration<double>(now - *last_publish_).count());
    if (periods_.size() > kRecentPeriods) periods_.pop_front();
  }
  last_publish_ = now;
  if (!periods_.empty()) {
    std::vector<double> sorted(periods_.begin(), periods_.end());
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    snapshot.loop_period = periods_.back();
    snapshot.loop_period_median = sorted[sorted.size() / 2];
  }
  server_.post_events(events_.update(snapshot));
  server_.publish(std::move(snapshot));
}

void OperatorConsole::offer_frame(const vision::Frame& frame, const vision::Detections& detections,
                                  const planning::Push* push, const console::Snapshot* objects_from,
                                  double maneuver_radius) {
  if (!server_.wants_frame()) {
    return;
  }
  console::CameraFrame copy;
  copy.image = frame.image.clone();  // the source may reuse its buffer
  copy.detections = detections;
  copy.index = frame.index;
  // From the camera's delivery where there was one: the page's latency
  // then includes the wait for the loop and the detection.
  copy.captured = frame.arrived != Clock::time_point{} ? frame.arrived : Clock::now();
  if (push != nullptr) {
    console::PushOverlay overlay{*push, push->start, maneuver_radius};
    const auto is_pushed = [&](const vision::TrackedObject& object) { return object.id == push->object; };
    const auto tracked = std::find_if(detections.objects.begin(), detections.objects.end(), is_pushed);
    if (tracked != detections.objects.end()) {
      overlay.object_center = tracked->position;
    } else if (objects_from != nullptr) {
      for (const console::ObjectMark& mark : objects_from->objects) {
        if (mark.id == push->object) overlay.object_center = mark.position;
      }
    }
    copy.push = overlay;
  }
  server_.publish_frame(std::move(copy));
}

void OperatorConsole::flush(std::chrono::milliseconds timeout) {
  const console::ConsoleStats before = server_.stats();
  if (before.streams_now == 0) {
    return;
  }
  const Clock::time_point deadline = Clock::now() + timeout;
  // Two messages a stream: one may have been on its way with an older snapshot when this began.
  while (Clock::now() < deadline &&
         server_.stats().status_messages < before.status_messages + 2 * before.streams_now) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace terraclean::apps
