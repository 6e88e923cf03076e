// MJPEG over HTTP: a multipart/x-mixed-replace stream of JPEG parts.

#include "terraclean/link/mjpeg_server.hpp"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string_view>

#include "terraclean/link/link.hpp"

namespace terraclean::link {

namespace {

constexpr std::string_view kBoundary = "terracleanframe";
/// Longest request head read [bytes], and how long a client may take to send it.
constexpr std::size_t kMaxRequest = 8192;
constexpr int kRequestTimeoutMs = 2000;
/// How long a snapshot request waits for the first frame.
constexpr auto kSnapshotWait = std::chrono::seconds(2);

std::string endpoint(const std::string& host, std::uint16_t port) {
  const bool ipv6 = host.find(':') != std::string::npos;
  return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

/// Writes all of `bytes`; false once the peer is gone.
bool send_all(int fd, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t sent = ::send(fd, bytes, size, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) {
        continue;
      }
      return false;
    }
    bytes += sent;
    size -= static_cast<std::size_t>(sent);
  }
  return true;
}

bool send_text(int fd, std::string_view text) { return send_all(fd, text.data(), text.size()); }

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

/// Reads the request head, up to the blank line.
std::string read_request(int fd) {
  std::string head;
  char buffer[1024];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kRequestTimeoutMs);
  while (head.find("\r\n\r\n") == std::string::npos && head.find("\n\n") == std::string::npos &&
         head.size() < kMaxRequest) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0 || !wait_ready(fd, static_cast<int>(left), false, "MJPEG client")) {
      break;
    }
    const ssize_t got = ::recv(fd, buffer, sizeof buffer, 0);
    if (got < 0 && errno == EINTR) {
      continue;
    }
    if (got <= 0) {
      break;
    }
    head.append(buffer, static_cast<std::size_t>(got));
  }
  return head;
}

}  // namespace

struct MjpegServer::Client {
  FileDescriptor socket;
  std::thread thread;
  bool finished = false;  ///< Guarded by the server's mutex.
};

MjpegServer::MjpegServer(const MjpegServerConfig& config) : config_(config) {
  if (config.jpeg_quality < 1 || config.jpeg_quality > 100) {
    throw std::invalid_argument("JPEG quality must be 1..100, got " + std::to_string(config.jpeg_quality));
  }
  const std::string where = "MJPEG server on " + endpoint(config.host, config.port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* addresses = nullptr;
  const std::string service = std::to_string(config.port);
  const int status =
      getaddrinfo(config.host.empty() ? nullptr : config.host.c_str(), service.c_str(), &hints, &addresses);
  if (status != 0) {
    throw LinkError(where + ": cannot resolve host \"" + config.host + "\": " + gai_strerror(status));
  }
  std::string last_error = "no address";
  for (addrinfo* address = addresses; address != nullptr; address = address->ai_next) {
    FileDescriptor fd(::socket(address->ai_family, address->ai_socktype | SOCK_CLOEXEC, address->ai_protocol));
    if (!fd.valid()) {
      last_error = std::strerror(errno);
      continue;
    }
    const int yes = 1;
    ::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(fd.get(), address->ai_addr, address->ai_addrlen) != 0 || ::listen(fd.get(), 16) != 0) {
      last_error = std::strerror(errno);
      continue;
    }
    listener_ = std::move(fd);
    break;
  }
  freeaddrinfo(addresses);
  if (!listener_.valid()) {
    throw LinkError(where + ": cannot listen: " + last_error);
  }
  sockaddr_storage local{};
  socklen_t length = sizeof local;
  ::getsockname(listener_.get(), reinterpret_cast<sockaddr*>(&local), &length);
  port_ = local.ss_family == AF_INET6 ? ntohs(reinterpret_cast<const sockaddr_in6*>(&local)->sin6_port)
                                      : ntohs(reinterpret_cast<const sockaddr_in*>(&local)->sin_port);
  acceptor_ = std::thread([this] { accept_loop(); });
}

MjpegServer::~MjpegServer() {
  std::vector<std::shared_ptr<Client>> clients;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    clients = clients_;
    for (const auto& client : clients) {
      ::shutdown(client->socket.get(), SHUT_RDWR);  // unblocks a send to a client that stopped reading
    }
  }
  frame_ready_.notify_all();
  if (acceptor_.joinable()) {
    acceptor_.join();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    clients = clients_;  // the acceptor may have added one before it saw the flag
    for (const auto& client : clients) {
      ::shutdown(client->socket.get(), SHUT_RDWR);
    }
  }
  frame_ready_.notify_all();
  for (const auto& client : clients) {
    if (client->thread.joinable()) {
      client->thread.join();
    }
  }
}

std::string MjpegServer::url() const {
  const std::string host = config_.host.empty() ? "127.0.0.1" : config_.host;
  return "http://" + endpoint(host, port_) + "/stream.mjpg";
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

void MjpegServer::accept_loop() {
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) {
        return;
      }
      // Join the threads of clients that have gone.
      for (auto it = clients_.begin(); it != clients_.end();) {
        if ((*it)->finished) {
          (*it)->thread.join();
          it = clients_.erase(it);
        } else {
          ++it;
        }
      }
    }
    bool readable = false;
    try {
      readable = wait_ready(listener_.get(), 100, false, "MJPEG server");
    } catch (const LinkError&) {
      return;
    }
    if (!readable) {
      continue;
    }
    FileDescriptor socket(::accept4(listener_.get(), nullptr, nullptr, SOCK_CLOEXEC));
    if (!socket.valid()) {
      continue;  // the client gave up already, or a transient error
    }
    const int yes = 1;
    ::setsockopt(socket.get(), IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    auto client = std::make_shared<Client>();
    client->socket = std::move(socket);
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) {
      return;
    }
    clients_.push_back(client);
    client->thread = std::thread([this, client] { serve(client); });
  }
}

void MjpegServer::serve(const std::shared_ptr<Client>& client) {
  const int fd = client->socket.get();
  const std::string path = request_path(read_request(fd));
  const auto finish = [&] {
    std::lock_guard<std::mutex> lock(mutex_);
    client->finished = true;
  };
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
    finish();
    return;
  }
  if (path != "/stream.mjpg" && path != "/") {
    send_text(fd, "HTTP/1.0 404 Not Found\r\nConnection: close\r\nContent-Type: text/plain\r\n\r\n"
                  "not found: the stream is /stream.mjpg, a single frame /snapshot.jpg\n");
    ::shutdown(fd, SHUT_WR);
    finish();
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
  client->finished = true;
}

}  // namespace terraclean::link
