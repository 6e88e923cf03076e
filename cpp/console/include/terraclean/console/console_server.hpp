#pragma once
/// The live operator console: an HTTP server on POSIX sockets, on a
/// background thread, serving one page (embedded in the program; no
/// network access needed), a server-sent event stream of JSON messages, the
/// newest camera frame as JPEG, and the operator's control actions
/// (docs/console.md). The control loop publishes into latest-value slots
/// and never waits for a client; the console's threads do every encoding,
/// drawing and sending.
///
/// Control actions (POST /api/pause, /api/resume, /api/stop) need the
/// run's token, from the URL url() gives; without it they are refused (403).
/// Anything malformed gets a 4xx answer and the server goes on.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "terraclean/console/event_tracker.hpp"
#include "terraclean/console/frame_overlay.hpp"
#include "terraclean/console/latest_slot.hpp"
#include "terraclean/console/snapshot.hpp"
#include "terraclean/link/connection_server.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::console {

using Clock = std::chrono::steady_clock;

struct ConsoleConfig {
  /// Address to bind: a numeric IPv4 or IPv6 address or a name; empty: every interface.
  std::string host = "127.0.0.1";
  /// TCP port; 0 picks a free one (see port()).
  std::uint16_t port = 0;
  /// The control token; empty: a fresh random one (make_access_token()).
  std::string token;
  /// JPEG quality of the frames served, 1..100.
  int jpeg_quality = 75;
  /// Most status messages a client gets per second [Hz], > 0.
  double status_rate = 15.0;
  /// Most camera frames taken from the loop per second [Hz], > 0 (see wants_frame()).
  double frame_rate = 10.0;
  /// Frames wider than this are scaled down to it before they are sent [px], >= 16.
  int frame_width = 800;
  /// The console's threads run this much nicer than the loop (setpriority), 0..19,
  /// so that on a busy machine the loop gets the processor first.
  int niceness = 10;
  /// Most connections served at once; more are answered 503.
  std::size_t max_clients = 16;
};

/// One camera frame and what to draw on it.
struct CameraFrame {
  cv::Mat image;                 ///< CV_8UC3 BGR; the console's own copy.
  vision::Detections detections;
  std::optional<PushOverlay> push;
  std::uint64_t index = 0;       ///< The camera's frame number.
  Clock::time_point captured;    ///< When the frame was taken, on the steady clock.
};

enum class OperatorAction { pause, resume, stop };
const char* to_string(OperatorAction action);

/// A control action someone pressed, for the loop to carry out.
struct OperatorCommand {
  OperatorAction action = OperatorAction::stop;
  std::string client;  ///< The client's address, "host:port".
};

/// What the console did, for tests and the bench.
struct ConsoleStats {
  std::uint64_t requests = 0;         ///< Requests answered, any status.
  std::uint64_t refused = 0;          ///< Of them answered 4xx or 5xx.
  std::uint64_t status_messages = 0;  ///< Status messages sent, over all clients.
  std::uint64_t frames_served = 0;    ///< JPEG frames sent.
  std::size_t streams_now = 0;        ///< Event streams open now.
};

class ConsoleServer {
 public:
  /// Binds and starts serving. `scene` is the run's scenario as a
  /// terraclean-scenario document (sent first to every client);
  /// `calibration` maps the floor into camera frames, when there are any.
  /// Throws LinkError naming the address if it cannot bind,
  /// std::invalid_argument naming the field for a bad config.
  ConsoleServer(const ConsoleConfig& config, nlohmann::ordered_json scene,
                std::optional<vision::Calibration> calibration = std::nullopt);
  /// Closes every connection and joins the threads.
  ~ConsoleServer();
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  /// Makes `snapshot` what clients get next. Never waits for a client.
  void publish(Snapshot snapshot);
  /// True when publish_frame() would be used: a client is watching and the
  /// last frame is older than 1/frame_rate. Lets the loop skip copying frames.
  bool wants_frame() const;
  /// Makes `frame` the newest camera frame. Never waits for a client.
  void publish_frame(CameraFrame frame);
  /// Adds `events` to the event log every client gets.
  void post_events(const std::vector<ConsoleEvent>& events);
  /// The oldest control action not yet taken, without waiting.
  std::optional<OperatorCommand> take_command();

  std::uint16_t port() const;
  const std::string& token() const { return token_; }
  /// The page's address with the token: what the operator opens.
  std::string url() const;
  /// The page's address without the token: view only.
  std::string view_url() const;
  ConsoleStats stats() const;

 private:
  struct Encoded;
  /// Whether a new connection is served: not beyond max_clients (503).
  bool admit(const link::Connection& connection, std::size_t open);
  void serve(const link::Connection& connection);
  void stream_events(int fd);
  void serve_frame(int fd);
  void refuse(int fd, int status, const std::string& text);
  void respond(int fd, int status, const std::string& type, const std::string& body);

  ConsoleConfig config_;
  std::string token_;
  std::string scene_message_;
  std::optional<vision::Calibration> calibration_;

  LatestSlot<Snapshot> snapshots_;
  LatestSlot<CameraFrame> frames_;
  std::atomic<std::size_t> watchers_{0};
  std::atomic<std::int64_t> last_frame_ns_{0};

  mutable std::mutex mutex_;  // guards everything below
  std::deque<std::pair<std::uint64_t, std::string>> events_;  ///< Recent event messages by number.
  std::uint64_t next_event_ = 0;
  std::deque<OperatorCommand> commands_;
  std::shared_ptr<const Encoded> encoded_;  ///< The newest frame as JPEG.
  ConsoleStats stats_;
  bool stopping_ = false;

  /// Accepts and serves the clients; made last, after everything serve() uses.
  std::unique_ptr<link::ConnectionServer> connections_;
};

}  // namespace terraclean::console
