#pragma once
/// An MJPEG-over-HTTP camera server, as network cameras serve their video:
/// `GET /stream.mjpg` answers `multipart/x-mixed-replace; boundary=...`
/// with one `Content-Type: image/jpeg` part (with its `Content-Length`) per
/// frame; `GET /snapshot.jpg` answers the latest frame alone. Any number of
/// clients; each gets the newest frame whenever one is published, and a
/// slow client skips frames rather than falling behind. OpenCV's
/// cv::VideoCapture (FFmpeg backend) reads the stream URL, so
/// vision::CaptureSource does too.
///
/// It lives beside the robot link: both are the network paths of the
/// real-robot setup (robot <-> PC, camera -> PC).

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "terraclean/link/connection_server.hpp"

namespace terraclean::link {

struct MjpegServerConfig {
  /// Address to bind: a numeric IPv4 or IPv6 address or a name; empty: every interface.
  std::string host = "127.0.0.1";
  /// TCP port; 0 picks a free one (see port()).
  std::uint16_t port = 0;
  /// JPEG quality of published images, 1..100.
  int jpeg_quality = 80;
};

/// Counts of what the server did.
struct MjpegStats {
  std::uint64_t frames_published = 0;
  std::uint64_t clients_served = 0;  ///< Connections that asked for the stream or a snapshot.
  std::uint64_t parts_sent = 0;      ///< JPEG parts written, over all clients.
  std::size_t clients_now = 0;       ///< Streams open now.
};

class MjpegServer {
 public:
  /// Binds and starts serving on a background thread. Throws LinkError
  /// naming the address if it cannot bind, std::invalid_argument for a
  /// quality outside 1..100.
  explicit MjpegServer(const MjpegServerConfig& config = {});
  /// Closes every connection and joins the threads.
  ~MjpegServer();
  MjpegServer(const MjpegServer&) = delete;
  MjpegServer& operator=(const MjpegServer&) = delete;

  /// Encodes `image` (CV_8UC1 or CV_8UC3 BGR) as JPEG and makes it the
  /// frame every client gets next. Thread-safe.
  void publish(const cv::Mat& image);
  /// Makes `jpeg` (a complete JPEG file) the next frame. Thread-safe.
  void publish_jpeg(std::vector<std::uint8_t> jpeg);

  /// The bound port.
  std::uint16_t port() const;
  /// The stream's URL, e.g. http://127.0.0.1:8080/stream.mjpg.
  std::string url() const;
  MjpegStats stats() const;

 private:
  void serve(const Connection& connection);

  MjpegServerConfig config_;

  mutable std::mutex mutex_;
  std::condition_variable frame_ready_;
  std::shared_ptr<const std::vector<std::uint8_t>> frame_;  ///< Latest JPEG.
  std::uint64_t generation_ = 0;                            ///< Bumped by every publish.
  bool stopping_ = false;
  MjpegStats stats_;
  /// Accepts and serves the clients; made last, after everything serve() uses.
  std::unique_ptr<ConnectionServer> connections_;
};

}  // namespace terraclean::link
