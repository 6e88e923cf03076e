#pragma once
// A TCP client on loopback for the tests of the servers (camera stream,
// connection server): connect, and read until the server closes.

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <arpa/inet.h>

#include <cstdint>
#include <string>

namespace terraclean::test {

/// A socket connected to 127.0.0.1:`port` whose reads give up after
/// `receive_timeout_ms` [ms] without data.
inline int connect_loopback(std::uint16_t port, int receive_timeout_ms) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  timeval wait{receive_timeout_ms / 1000, (receive_timeout_ms % 1000) * 1000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  return fd;
}

/// What arrives on `fd` until the server closes it, `limit` bytes came or a
/// read timed out; closes `fd`.
inline std::string read_until_closed(int fd, std::size_t limit = 1 << 20) {
  std::string reply;
  char buffer[4096];
  while (reply.size() < limit) {
    const ssize_t got = ::recv(fd, buffer, sizeof buffer, 0);
    if (got <= 0) break;
    reply.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(fd);
  return reply;
}

}  // namespace terraclean::test
