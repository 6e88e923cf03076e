// The MJPEG-over-HTTP camera server, read back by OpenCV's VideoCapture
// (vision::CaptureSource, FFmpeg backend) and by plain HTTP requests.

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <arpa/inet.h>

#include <atomic>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>
#include <thread>

#include "support/loopback_client.hpp"
#include "terraclean/link/frame_grabber.hpp"
#include "terraclean/link/mjpeg_server.hpp"
#include "terraclean/vision/frame_source.hpp"

namespace {

using namespace terraclean;
using namespace std::chrono_literals;

/// Grey level of published frame `i`: 40, 60, ..., 220, 40, ...
int level_of(int i) { return 40 + 20 * (i % 10); }

/// Publishes 320x240 frames of one grey level each, 50 per second.
class Publisher {
 public:
  explicit Publisher(link::MjpegServer& server) : thread_([this, &server] {
      for (int i = 0; running_; ++i) {
        cv::Mat image(240, 320, CV_8UC3, cv::Scalar::all(level_of(i)));
        cv::putText(image, std::to_string(i), {20, 120}, cv::FONT_HERSHEY_SIMPLEX, 1.0, cv::Scalar::all(0));
        server.publish(image);
        std::this_thread::sleep_for(20ms);
      }
    }) {}
  ~Publisher() {
    running_ = false;
    thread_.join();
  }

 private:
  std::atomic<bool> running_{true};
  std::thread thread_;
};

/// A raw HTTP exchange: sends `request`, reads until the server closes,
/// `limit` bytes came, or nothing came for half a second.
std::string http(std::uint16_t port, const std::string& request, std::size_t limit = 1 << 20) {
  const int fd = test::connect_loopback(port, 500);
  EXPECT_EQ(::send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  return test::read_until_closed(fd, limit);
}

TEST(MjpegServer, CaptureSourceReadsTheStream) {
  link::MjpegServer server;
  Publisher publisher(server);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/stream.mjpg");
  vision::CaptureSource camera(server.url());
  std::set<int> levels;
  for (int i = 0; i < 15; ++i) {
    const std::optional<vision::Frame> frame = camera.next();
    ASSERT_TRUE(frame.has_value()) << "frame " << i;
    ASSERT_EQ(frame->image.cols, 320);
    ASSERT_EQ(frame->image.rows, 240);
    ASSERT_EQ(frame->image.type(), CV_8UC3);
    // A corner far from the text: the published grey level, up to JPEG's error.
    const cv::Scalar corner = cv::mean(frame->image(cv::Rect(250, 10, 60, 40)));
    const int level = static_cast<int>(std::lround(corner[0]));
    EXPECT_EQ((level - 40 + 2) % 20 <= 4, true) << "grey " << corner[0] << " is no published level";
    levels.insert((level - 30) / 20);
  }
  EXPECT_GE(levels.size(), 5u) << "the frames should change as they are published";
  EXPECT_GE(server.stats().clients_served, 1u);
  // A part is counted once its closing CRLF is out, which can be after the
  // client has decoded its JPEG: wait for the count to catch up.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (server.stats().parts_sent < 15u && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GE(server.stats().parts_sent, 15u);
}

TEST(MjpegServer, ServesSeveralClientsAtOnce) {
  link::MjpegServer server;
  Publisher publisher(server);
  vision::CaptureSource first(server.url());
  vision::CaptureSource second(server.url());
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(first.next().has_value());
    ASSERT_TRUE(second.next().has_value());
  }
  EXPECT_EQ(server.stats().clients_now, 2u);
}

TEST(MjpegServer, TheGrabberHandsOutTheNewestFrameAndNoticesTheServerGoing) {
  auto server = std::make_unique<link::MjpegServer>();
  auto publisher = std::make_unique<Publisher>(*server);
  link::FrameGrabber grabber(std::make_unique<vision::CaptureSource>(server->url()), 500ms);
  ASSERT_TRUE(grabber.next().has_value());
  std::this_thread::sleep_for(200ms);  // ~10 frames published meanwhile
  const std::optional<vision::Frame> newest = grabber.next();
  ASSERT_TRUE(newest.has_value());
  EXPECT_EQ(newest->index, 1u);  // renumbered in the order handed out
  EXPECT_GE(grabber.skipped(), 3u);
  publisher.reset();
  server.reset();
  const auto began = std::chrono::steady_clock::now();
  std::optional<vision::Frame> frame;
  do {
    frame = grabber.next();
  } while (frame && std::chrono::steady_clock::now() - began < 5s);
  EXPECT_FALSE(frame.has_value()) << "no frames once the server is gone";
  EXPECT_LT(std::chrono::steady_clock::now() - began, 2s);
}

TEST(MjpegServer, ServesASnapshotAndTheMultipartHeaders) {
  link::MjpegServer server;
  cv::Mat image(48, 64, CV_8UC3, cv::Scalar(10, 200, 30));
  server.publish(image);
  const std::string snapshot = http(server.port(), "GET /snapshot.jpg HTTP/1.1\r\nHost: x\r\n\r\n");
  ASSERT_EQ(snapshot.rfind("HTTP/1.0 200 OK\r\n", 0), 0u) << snapshot.substr(0, 80);
  EXPECT_NE(snapshot.find("Content-Type: image/jpeg\r\n"), std::string::npos);
  const std::size_t body = snapshot.find("\r\n\r\n") + 4;
  const std::vector<std::uint8_t> jpeg(snapshot.begin() + static_cast<std::ptrdiff_t>(body), snapshot.end());
  const cv::Mat decoded = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  ASSERT_EQ(decoded.cols, 64);
  EXPECT_NEAR(cv::mean(decoded)[1], 200.0, 4.0);

  const std::string stream = http(server.port(), "GET /stream.mjpg?type=.mjpg HTTP/1.1\r\n\r\n", 2000);
  EXPECT_NE(stream.find("Content-Type: multipart/x-mixed-replace; boundary=terracleanframe\r\n"), std::string::npos);
  EXPECT_NE(stream.find("\r\n\r\n--terracleanframe\r\nContent-Type: image/jpeg\r\nContent-Length: "),
            std::string::npos);

  const std::string missing = http(server.port(), "GET /nothing HTTP/1.1\r\n\r\n");
  EXPECT_EQ(missing.rfind("HTTP/1.0 404", 0), 0u);
}

TEST(MjpegServer, ShutsDownWithAClientThatStoppedReading) {
  const auto began = std::chrono::steady_clock::now();
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  {
    link::MjpegServer server;
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(server.port());
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    const std::string request = "GET /stream.mjpg HTTP/1.1\r\n\r\n";
    ::send(fd, request.data(), request.size(), 0);
    cv::Mat big(720, 1280, CV_8UC3);
    cv::randu(big, cv::Scalar::all(0), cv::Scalar::all(255));  // incompressible: fills the socket buffers
    for (int i = 0; i < 40; ++i) {
      server.publish(big);
      std::this_thread::sleep_for(5ms);
    }
    // The server is destroyed here, its client thread blocked in send().
  }
  ::close(fd);
  EXPECT_LT(std::chrono::steady_clock::now() - began, 5s);
}

TEST(MjpegServer, RejectsABadQuality) {
  link::MjpegServerConfig config;
  config.jpeg_quality = 0;
  EXPECT_THROW(link::MjpegServer{config}, std::invalid_argument);
}

}  // namespace
