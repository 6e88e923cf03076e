// MJPEG over HTTP: a multipart/x-mixed-replace stream of JPEG parts.

#include "terraclean/link/mjpeg_server.hpp"

#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string_view>

#include "terraclean/link/tcp_listener.hpp"

namespace terraclean::link {

namespace {

constexpr std::string_view kBoundary = "terracleanframe";
/// Longest request head read [bytes], and how long a client may take to send it.
constexpr std::size_t kMaxRequest = 8192;
constexpr int kRequestTimeoutMs = 2000;
/// How long a snapshot request waits for the first frame.
constexpr auto kSnapshotWait = std::chrono::seconds(2);

/// The request target of an HTTP request head ("GET /x?y HTTP/1.1" -> "/x"),
/// or empty when the head is not a GET.
std::string request_path(std::string_view head) {
  if (head.substr(0, 4) != "GET ") {
    return {};
  }
  const std::size_t end = head.find(' ', 4);
  std::string_view target = head.substr(4, end == std::string_view::npos ? std::string_view::npos : end - 4);
  target = target.substr(0, target.find_first_of("?#"));
  return std::string(target);
}

}  // namespace

MjpegServer::MjpegServer(const MjpegServerConfig& config) : config_(config) {
  if (config.jpeg_quality < 1 || config.jpeg_quality > 100) {
    throw std::invalid_argument("JPEG quality must be 1..100, got " + std::to_string(config.jpeg_quality));
  }
  connections_ = std::make_unique<ConnectionServer>(listen_tcp(config.host, config.port, "MJPEG server"),
                                                    "MJPEG server",
                                                    [this](const Connection& connection) { serve(connection); });
}

MjpegServer::~MjpegServer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  frame_ready_.notify_all();  // wakes the streams waiting for a frame
  connections_->stop();
}

std::uint16_t MjpegServer::port() const { return connections_->port(); }

std::string MjpegServer::url() const {
  const std::string host = config_.host.empty() ? "127.0.0.1" : config_.host;
  return "http://" + endpoint(host, port()) + "/stream.mjpg";
}

MjpegStats MjpegServer::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void MjpegServer::publish(const cv::Mat& image) {
  std::vector<std::uint8_t> jpeg;
  if (!cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, config_.jpeg_quality})) {
    throw std::invalid_argument("MJPEG server: cannot encode a " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + " image as JPEG");
  }
  publish_jpeg(std::move(jpeg));
}

void MjpegServer::publish_jpeg(std::vector<std::uint8_t> jpeg) {
  auto frame = std::make_shared<const std::vector<std::uint8_t>>(std::move(jpeg));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    frame_ = std::move(frame);
    ++generation_;
    ++stats_.frames_published;
  }
  frame_ready_.notify_all();
}

void MjpegServer::serve(const Connection& connection) {
  const int fd = connection.socket.get();
  const std::string path = request_path(read_request_head(fd, kMaxRequest, kRequestTimeoutMs));
  if (path == "/snapshot.jpg") {
    std::shared_ptr<const std::vector<std::uint8_t>> frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ++stats_.clients_served;
      frame_ready_.wait_for(lock, kSnapshotWait, [&] { return stopping_ || frame_ != nullptr; });
      frame = frame_;
    }
    if (frame) {
      send_text(fd, "HTTP/1.0 200 OK\r\nConnection: close\r\nCache-Control: no-cache\r\nContent-Type: image/jpeg\r\n"
                    "Content-Length: " + std::to_string(frame->size()) + "\r\n\r\n");
      send_all(fd, frame->data(), frame->size());
    } else {
      send_text(fd, "HTTP/1.0 503 Service Unavailable\r\nConnection: close\r\nContent-Length: 0\r\n\r\n");
    }
    ::shutdown(fd, SHUT_WR);
    return;
  }
  if (path != "/stream.mjpg" && path != "/") {
    send_text(fd, "HTTP/1.0 404 Not Found\r\nConnection: close\r\nContent-Type: text/plain\r\n\r\n"
                  "not found: the stream is /stream.mjpg, a single frame /snapshot.jpg\n");
    ::shutdown(fd, SHUT_WR);
    return;
  }
  bool open = send_text(fd, "HTTP/1.0 200 OK\r\nConnection: close\r\nCache-Control: no-cache, no-store\r\n"
                            "Pragma: no-cache\r\nContent-Type: multipart/x-mixed-replace; boundary=" +
                                std::string(kBoundary) + "\r\n\r\n");
  std::uint64_t sent_generation = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.clients_served;
    ++stats_.clients_now;
  }
  while (open) {
    std::shared_ptr<const std::vector<std::uint8_t>> frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      frame_ready_.wait(lock, [&] { return stopping_ || (frame_ && generation_ != sent_generation); });
      if (stopping_) {
        break;
      }
      frame = frame_;
      sent_generation = generation_;
    }
    const std::string head = "--" + std::string(kBoundary) + "\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                             std::to_string(frame->size()) + "\r\n\r\n";
    open = send_text(fd, head) && send_all(fd, frame->data(), frame->size()) && send_text(fd, "\r\n");
    if (open) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.parts_sent;
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  --stats_.clients_now;
}

}  // namespace terraclean::link
