// UDP transport over POSIX sockets.

#include "terraclean/link/udp_link.hpp"

#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace terraclean::link {
namespace {

constexpr std::size_t kMaxDatagram = 65536;

std::string host_port(const std::string& host, std::uint16_t port) {
  const bool ipv6 = host.find(':') != std::string::npos;
  return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

struct AddressList {
  addrinfo* first = nullptr;
  ~AddressList() {
    if (first != nullptr) {
      freeaddrinfo(first);
    }
  }
};

void resolve(const std::string& host, std::uint16_t port, bool passive, AddressList& out, const std::string& url) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_protocol = IPPROTO_UDP;
  hints.ai_flags = passive ? AI_PASSIVE : 0;
  const std::string service = std::to_string(port);
  const int status = getaddrinfo(host.empty() ? nullptr : host.c_str(), service.c_str(), &hints, &out.first);
  if (status != 0) {
    throw LinkError(url + ": cannot resolve host \"" + host + "\": " + gai_strerror(status));
  }
}

/// The first of `addresses` that a UDP socket can be opened on and `attach`
/// (connect or bind) accepts, with that address. Throws LinkError naming
/// `url`, `what` the attaching is, and the system's last reason.
template <typename Attach>
std::pair<FileDescriptor, const addrinfo*> open_first(const AddressList& addresses, Attach attach,
                                                      const std::string& url, const char* what) {
  std::string last_error = "no address";
  for (const addrinfo* address = addresses.first; address != nullptr; address = address->ai_next) {
    FileDescriptor fd(::socket(address->ai_family, address->ai_socktype | SOCK_CLOEXEC, address->ai_protocol));
    if (!fd.valid()) {
      last_error = std::strerror(errno);
      continue;
    }
    if (attach(fd.get(), address->ai_addr, address->ai_addrlen) != 0) {
      last_error = std::strerror(errno);
      continue;
    }
    return {std::move(fd), address};
  }
  throw LinkError(url + ": cannot " + what + ": " + last_error);
}

}  // namespace

UdpLink::UdpLink(FileDescriptor socket, bool listening, std::string url)
    : socket_(std::move(socket)), listening_(listening), url_(std::move(url)) {}

std::unique_ptr<UdpLink> UdpLink::connect(const std::string& host, std::uint16_t port) {
  const std::string url = "udp://" + host_port(host, port);
  AddressList addresses;
  resolve(host, port, false, addresses, url);
  auto [fd, address] = open_first(addresses, ::connect, url, "connect");
  std::unique_ptr<UdpLink> link(new UdpLink(std::move(fd), false, url));
  std::memcpy(&link->peer_, address->ai_addr, address->ai_addrlen);
  link->peer_length_ = address->ai_addrlen;
  return link;
}

std::unique_ptr<UdpLink> UdpLink::listen(const std::string& host, std::uint16_t port) {
  const std::string url = "udp-listen://" + host_port(host, port);
  AddressList addresses;
  resolve(host, port, true, addresses, url);
  auto [fd, address] = open_first(addresses, ::bind, url, "bind");
  return std::unique_ptr<UdpLink>(new UdpLink(std::move(fd), true, url));
}

void UdpLink::send(std::span<const std::uint8_t> bytes) {
  if (peer_length_ == 0) {
    throw LinkError(url_ + ": cannot send yet: no peer has sent a datagram to this port");
  }
  for (;;) {
    const ssize_t sent = listening_ ? ::sendto(socket_.get(), bytes.data(), bytes.size(), 0,
                                               reinterpret_cast<const sockaddr*>(&peer_), peer_length_)
                                    : ::send(socket_.get(), bytes.data(), bytes.size(), 0);
    if (sent >= 0) {
      return;
    }
    if (errno == EINTR) {
      continue;
    }
    if (errno == ECONNREFUSED) {
      return;  // peer not up (yet): lost, like a datagram over the air
    }
    throw LinkError(url_ + ": send failed: " + std::strerror(errno));
  }
}

std::size_t UdpLink::receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + timeout;
  while (pending_offset_ >= pending_.size()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (!wait_ready(socket_.get(), left < 0 ? 0 : static_cast<int>(left), false, url_.c_str())) {
      return 0;
    }
    pending_.resize(kMaxDatagram);
    sockaddr_storage from{};
    socklen_t from_length = sizeof from;
    const ssize_t got = ::recvfrom(socket_.get(), pending_.data(), pending_.size(), MSG_DONTWAIT,
                                   reinterpret_cast<sockaddr*>(&from), &from_length);
    if (got < 0) {
      pending_.clear();
      pending_offset_ = 0;
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNREFUSED) {
        if (Clock::now() >= deadline) {
          return 0;
        }
        continue;
      }
      throw LinkError(url_ + ": receive failed: " + std::strerror(errno));
    }
    pending_.resize(static_cast<std::size_t>(got));
    pending_offset_ = 0;
    if (listening_) {
      std::memcpy(&peer_, &from, from_length);
      peer_length_ = from_length;
    }
  }
  const std::size_t count = std::min(buffer.size(), pending_.size() - pending_offset_);
  std::copy_n(pending_.begin() + static_cast<std::ptrdiff_t>(pending_offset_), count, buffer.begin());
  pending_offset_ += count;
  return count;
}

std::string UdpLink::describe() const { return url_; }

std::uint16_t UdpLink::local_port() const {
  sockaddr_storage local{};
  socklen_t length = sizeof local;
  if (::getsockname(socket_.get(), reinterpret_cast<sockaddr*>(&local), &length) != 0) {
    throw LinkError(url_ + ": getsockname failed: " + std::strerror(errno));
  }
  if (local.ss_family == AF_INET6) {
    return ntohs(reinterpret_cast<const sockaddr_in6*>(&local)->sin6_port);
  }
  return ntohs(reinterpret_cast<const sockaddr_in*>(&local)->sin_port);
}

}  // namespace terraclean::link
