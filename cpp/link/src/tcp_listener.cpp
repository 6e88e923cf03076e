// Listening, accepting, writing and reading request heads on TCP sockets.

#include "terraclean/link/tcp_listener.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "terraclean/link/link.hpp"

namespace terraclean::link {

std::string endpoint(const std::string& host, std::uint16_t port) {
  const bool ipv6 = host.find(':') != std::string::npos;
  return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

FileDescriptor listen_tcp(const std::string& host, std::uint16_t port, const std::string& what) {
  const std::string where = what + " on " + endpoint(host, port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* addresses = nullptr;
  const std::string service = std::to_string(port);
  const int status = getaddrinfo(host.empty() ? nullptr : host.c_str(), service.c_str(), &hints, &addresses);
  if (status != 0) {
    throw LinkError(where + ": cannot resolve host \"" + host + "\": " + gai_strerror(status));
  }
  std::string last_error = "no address";
  FileDescriptor listener;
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
    listener = std::move(fd);
    break;
  }
  freeaddrinfo(addresses);
  if (!listener.valid()) {
    throw LinkError(where + ": cannot listen: " + last_error);
  }
  return listener;
}

std::uint16_t bound_port(const FileDescriptor& socket) {
  sockaddr_storage local{};
  socklen_t length = sizeof local;
  ::getsockname(socket.get(), reinterpret_cast<sockaddr*>(&local), &length);
  return local.ss_family == AF_INET6 ? ntohs(reinterpret_cast<const sockaddr_in6*>(&local)->sin6_port)
                                     : ntohs(reinterpret_cast<const sockaddr_in*>(&local)->sin_port);
}

FileDescriptor accept_client(const FileDescriptor& listener, std::string* peer_address) {
  sockaddr_storage peer{};
  socklen_t length = sizeof peer;
  FileDescriptor socket(::accept4(listener.get(), reinterpret_cast<sockaddr*>(&peer), &length, SOCK_CLOEXEC));
  if (!socket.valid()) {
    return socket;
  }
  const int yes = 1;
  ::setsockopt(socket.get(), IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  if (peer_address != nullptr) {
    char text[INET6_ADDRSTRLEN] = {};
    if (peer.ss_family == AF_INET6) {
      const auto* address = reinterpret_cast<const sockaddr_in6*>(&peer);
      ::inet_ntop(AF_INET6, &address->sin6_addr, text, sizeof text);
      *peer_address = endpoint(text, ntohs(address->sin6_port));
    } else {
      const auto* address = reinterpret_cast<const sockaddr_in*>(&peer);
      ::inet_ntop(AF_INET, &address->sin_addr, text, sizeof text);
      *peer_address = endpoint(text, ntohs(address->sin_port));
    }
  }
  return socket;
}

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

std::string read_request_head(int fd, std::size_t max_bytes, int timeout_ms) {
  std::string head;
  char buffer[1024];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (head.find("\r\n\r\n") == std::string::npos && head.find("\n\n") == std::string::npos &&
         head.size() < max_bytes) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0 || !wait_ready(fd, static_cast<int>(left), false, "HTTP client")) {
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

}  // namespace terraclean::link
