// The console's HTTP server: routes, the event stream, frames, control actions.

#include "terraclean/console/console_server.hpp"

#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <stdexcept>

#include "terraclean/console/access_token.hpp"
#include "terraclean/console/http_request.hpp"
#include "terraclean/console/snapshot_json.hpp"
#include "terraclean/console/web_assets.hpp"
#include "terraclean/link/link.hpp"
#include "terraclean/link/tcp_listener.hpp"

namespace terraclean::console {

namespace {

/// Longest request head read [bytes], and how long a client may take to send it [ms].
constexpr std::size_t kMaxRequest = 8192;
constexpr int kRequestTimeoutMs = 2000;
/// A client that takes no bytes for this long is dropped [s].
constexpr int kSendTimeoutSeconds = 2;
/// Event messages kept for clients that connect later.
constexpr std::size_t kEventBacklog = 200;
/// An idle stream gets a comment this often, so that a dead client is noticed.
constexpr auto kKeepAlive = std::chrono::seconds(2);

const char* reason_phrase(int status) {
  switch (status) {
    case 200: return "OK";
    case 202: return "Accepted";
    case 400: return "Bad Request";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 431: return "Request Header Fields Too Large";
    case 503: return "Service Unavailable";
    default: return "Error";
  }
}

std::string head_of(int status, const std::string& type, std::size_t length, const std::string& extra = {}) {
  return "HTTP/1.1 " + std::to_string(status) + " " + reason_phrase(status) +
         "\r\nConnection: close\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n"
         "Content-Type: " + type + "\r\nContent-Length: " + std::to_string(length) + "\r\n" + extra + "\r\n";
}

std::string sse(const std::string& json) { return "data: " + json + "\n\n"; }

void set_send_timeout(int fd, int seconds) {
  timeval timeout{};
  timeout.tv_sec = seconds;
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
}

/// Lowers the calling thread's priority by `niceness` (Linux: per thread). Best effort.
void be_nice(int niceness) {
  if (niceness > 0) {
    ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), std::min(19, ::getpriority(PRIO_PROCESS, 0) + niceness));
  }
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

}  // namespace

const char* to_string(OperatorAction action) {
  switch (action) {
    case OperatorAction::pause: return "pause";
    case OperatorAction::resume: return "resume";
    case OperatorAction::stop: return "stop";
  }
  return "stop";
}

struct ConsoleServer::Encoded {
  std::uint64_t generation = 0;
  std::uint64_t index = 0;
  std::vector<std::uint8_t> jpeg;
};

ConsoleServer::ConsoleServer(const ConsoleConfig& config, nlohmann::ordered_json scene,
                             std::optional<vision::Calibration> calibration)
    : config_(config), token_(config.token.empty() ? make_access_token() : config.token),
      calibration_(std::move(calibration)) {
  if (config.jpeg_quality < 1 || config.jpeg_quality > 100) {
    throw std::invalid_argument("console jpeg_quality must be 1..100, got " + std::to_string(config.jpeg_quality));
  }
  if (!(config.status_rate > 0.0)) {
    throw std::invalid_argument("console status_rate must be > 0 Hz, got " + std::to_string(config.status_rate));
  }
  if (!(config.frame_rate > 0.0)) {
    throw std::invalid_argument("console frame_rate must be > 0 Hz, got " + std::to_string(config.frame_rate));
  }
  if (config.frame_width < 16) {
    throw std::invalid_argument("console frame_width must be >= 16 px, got " + std::to_string(config.frame_width));
  }
  if (config.niceness < 0 || config.niceness > 19) {
    throw std::invalid_argument("console niceness must be 0..19, got " + std::to_string(config.niceness));
  }
  if (config.max_clients == 0) {
    throw std::invalid_argument("console max_clients must be >= 1, got 0");
  }
  scene_message_ = sse(nlohmann::ordered_json{{"type", "scene"}, {"scenario", std::move(scene)},
                                              {"camera", calibration_.has_value()}}
                           .dump());
  connections_ = std::make_unique<link::ConnectionServer>(
      link::listen_tcp(config.host, config.port, "console"), "console",
      [this](const link::Connection& connection) { serve(connection); },
      [this](const link::Connection& connection, std::size_t open) { return admit(connection, open); },
      [niceness = config.niceness] { be_nice(niceness); });  // the client threads inherit it
}

ConsoleServer::~ConsoleServer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  snapshots_.close();  // wakes the streams waiting for news
  frames_.close();
  connections_->stop();
}

std::uint16_t ConsoleServer::port() const { return connections_->port(); }

std::string ConsoleServer::view_url() const {
  const std::string host = config_.host.empty() || config_.host == "0.0.0.0" || config_.host == "::"
                               ? "127.0.0.1"
                               : config_.host;
  return "http://" + link::endpoint(host, port()) + "/";
}

std::string ConsoleServer::url() const { return view_url() + "?token=" + token_; }

ConsoleStats ConsoleServer::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ConsoleStats stats = stats_;
  stats.streams_now = watchers_.load();
  return stats;
}

void ConsoleServer::publish(Snapshot snapshot) {
  snapshots_.publish(std::make_shared<const Snapshot>(std::move(snapshot)));
}

bool ConsoleServer::wants_frame() const {
  if (watchers_.load() == 0) {
    return false;
  }
  const auto interval = static_cast<std::int64_t>(1e9 / config_.frame_rate);
  return now_ns() - last_frame_ns_.load() >= interval;
}

void ConsoleServer::publish_frame(CameraFrame frame) {
  last_frame_ns_.store(now_ns());
  frames_.publish(std::make_shared<const CameraFrame>(std::move(frame)));
}

void ConsoleServer::post_events(const std::vector<ConsoleEvent>& events) {
  if (events.empty()) {
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (const ConsoleEvent& event : events) {
    const nlohmann::ordered_json message = {
        {"type", "event"}, {"number", next_event_}, {"elapsed", event.elapsed}, {"kind", event.kind}, {"text", event.text}};
    events_.emplace_back(next_event_++, sse(message.dump()));
    if (events_.size() > kEventBacklog) {
      events_.pop_front();
    }
  }
}

std::optional<OperatorCommand> ConsoleServer::take_command() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (commands_.empty()) {
    return std::nullopt;
  }
  OperatorCommand command = std::move(commands_.front());
  commands_.pop_front();
  return command;
}

bool ConsoleServer::admit(const link::Connection& connection, std::size_t open) {
  set_send_timeout(connection.socket.get(), kSendTimeoutSeconds);
  if (open < config_.max_clients) {
    return true;
  }
  const std::string body = "busy: at most " + std::to_string(config_.max_clients) + " connections\n";
  respond(connection.socket.get(), 503, "text/plain; charset=utf-8", body);
  return false;
}

void ConsoleServer::respond(int fd, int status, const std::string& type, const std::string& body) {
  link::send_text(fd, head_of(status, type, body.size()) + body);
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.requests;
  if (status >= 400) {
    ++stats_.refused;
  }
}

void ConsoleServer::refuse(int fd, int status, const std::string& text) {
  respond(fd, status, "application/json", nlohmann::ordered_json{{"error", text}}.dump() + "\n");
}

void ConsoleServer::serve(const link::Connection& connection) {
  const int fd = connection.socket.get();
  const std::string head = link::read_request_head(fd, kMaxRequest, kRequestTimeoutMs);
  try {
    if (head.size() >= kMaxRequest && head.find("\r\n\r\n") == std::string::npos) {
      refuse(fd, 431, "request head longer than " + std::to_string(kMaxRequest) + " bytes");
    } else {
      const HttpRequest request = parse_request(head);
      const bool get = request.method == "GET";
      if (request.path.rfind("/api/", 0) == 0 && request.path != "/api/state") {
        std::optional<OperatorAction> action;
        if (request.path == "/api/pause") action = OperatorAction::pause;
        if (request.path == "/api/resume") action = OperatorAction::resume;
        if (request.path == "/api/stop") action = OperatorAction::stop;
        if (!action) {
          refuse(fd, 404, "no such action: " + request.path + " (pause, resume, stop)");
        } else if (request.method != "POST") {
          refuse(fd, 405, request.path + " needs POST, got " + request.method);
        } else {
          const std::string offered = request.parameter("token").value_or(request.header("x-console-token").value_or(""));
          if (!token_matches(token_, offered)) {
            refuse(fd, 403, offered.empty() ? "control actions need the run's token (the URL the program printed)"
                                            : "wrong token");
          } else {
            {
              std::lock_guard<std::mutex> lock(mutex_);
              commands_.push_back({*action, connection.peer});
            }
            respond(fd, 202, "application/json",
                    nlohmann::ordered_json{{"action", to_string(*action)}, {"accepted", true}, {"client", connection.peer}}
                            .dump() + "\n");
          }
        }
      } else if (!get) {
        refuse(fd, 405, request.path + " needs GET, got " + request.method);
      } else if (request.path == "/events") {
        stream_events(fd);
      } else if (request.path == "/frame.jpg") {
        serve_frame(fd);
      } else if (request.path == "/api/state") {
        const auto [snapshot, generation] = snapshots_.latest();
        if (!snapshot) {
          refuse(fd, 503, "no status yet");
        } else {
          respond(fd, 200, "application/json", status_message(*snapshot, std::nullopt, 0.0).dump() + "\n");
        }
      } else if (const std::optional<WebAsset> asset = web_asset(request.path)) {
        respond(fd, 200, std::string(asset->content_type), std::string(asset->content));
      } else {
        refuse(fd, 404, "not found: " + request.path);
      }
    }
  } catch (const BadRequest& error) {
    refuse(fd, 400, error.what());
  }
  ::shutdown(fd, SHUT_WR);
}

void ConsoleServer::serve_frame(int fd) {
  const auto [frame, generation] = frames_.latest();
  if (!frame) {
    refuse(fd, 503, "no camera frame yet");
    return;
  }
  std::shared_ptr<const Encoded> encoded;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    encoded = encoded_;
  }
  if (!encoded || encoded->generation != generation) {
    cv::Mat picture = frame->image.clone();
    if (calibration_) {
      draw_frame_overlay(picture, frame->detections, frame->push, *calibration_);
    }
    if (picture.cols > config_.frame_width) {
      cv::Mat smaller;
      const double scale = static_cast<double>(config_.frame_width) / picture.cols;
      cv::resize(picture, smaller, cv::Size(), scale, scale, cv::INTER_AREA);
      picture = smaller;
    }
    auto fresh = std::make_shared<Encoded>();
    fresh->generation = generation;
    fresh->index = frame->index;
    cv::imencode(".jpg", picture, fresh->jpeg, {cv::IMWRITE_JPEG_QUALITY, config_.jpeg_quality});
    encoded = fresh;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!encoded_ || encoded_->generation < generation) {
      encoded_ = fresh;
    }
  }
  const double age = std::chrono::duration<double>(Clock::now() - frame->captured).count();
  const bool sent = link::send_text(fd, head_of(200, "image/jpeg", encoded->jpeg.size(),
                                                "X-Frame-Index: " + std::to_string(encoded->index) +
                                                    "\r\nX-Frame-Age: " + std::to_string(age) + "\r\n")) &&
                    link::send_all(fd, encoded->jpeg.data(), encoded->jpeg.size());
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.requests;
  if (sent) {
    ++stats_.frames_served;
  }
}

void ConsoleServer::stream_events(int fd) {
  bool open = link::send_text(fd,
                              "HTTP/1.1 200 OK\r\nConnection: close\r\nCache-Control: no-store\r\n"
                              "Content-Type: text/event-stream\r\nX-Accel-Buffering: no\r\n\r\n"
                              "retry: 1000\n\n") &&
              link::send_text(fd, scene_message_);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.requests;
  }
  ++watchers_;
  const auto interval = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.status_rate));
  std::uint64_t seen = 0;
  std::uint64_t next_event = 0;
  Clock::time_point last_sent = Clock::now() - interval;
  Clock::time_point last_write = Clock::now();
  while (open) {
    auto [snapshot, generation] = snapshots_.wait_newer(seen, std::chrono::milliseconds(250));
    if (snapshot) {
      // At most status_rate messages a second: wait out the interval, then send the newest.
      const Clock::time_point due = last_sent + interval;
      if (Clock::now() < due) {
        std::this_thread::sleep_until(due);
        std::tie(snapshot, generation) = snapshots_.latest();
      }
    }
    // The events after the snapshot is taken: every event posted before it was published goes out with it.
    std::string out;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) break;
      for (const auto& [number, message] : events_) {
        if (number >= next_event) out += message;
      }
      next_event = next_event_;
    }
    if (snapshot) {
      const auto [frame, frame_generation] = frames_.latest();
      const double frame_age = frame ? std::chrono::duration<double>(Clock::now() - frame->captured).count() : 0.0;
      out += sse(status_message(*snapshot, frame ? std::optional<std::uint64_t>(frame->index) : std::nullopt, frame_age)
                     .dump());
      seen = generation;
      last_sent = Clock::now();
    }
    if (out.empty() && Clock::now() - last_write >= kKeepAlive) {
      out = ": keep-alive\n\n";
    }
    if (!out.empty()) {
      open = link::send_text(fd, out);
      last_write = Clock::now();
      if (open && snapshot) {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.status_messages;
      }
    }
  }
  --watchers_;
}

}  // namespace terraclean::console
