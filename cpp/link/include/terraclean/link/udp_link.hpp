#pragma once
/// The robot link over UDP (e.g. an ESP32 on Wi-Fi): one frame per
/// datagram. The connecting side sends to a fixed address; the listening
/// side answers whoever sent the last datagram.

#include <sys/socket.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "terraclean/link/file_descriptor.hpp"
#include "terraclean/link/link.hpp"

namespace terraclean::link {

class UdpLink final : public Link {
 public:
  /// A link that sends to `host`:`port` (name or numeric address) and
  /// receives only from there. Throws LinkError if the host does not
  /// resolve or the socket cannot be made.
  static std::unique_ptr<UdpLink> connect(const std::string& host, std::uint16_t port);

  /// A link bound to `host`:`port` (empty host: every interface; port 0:
  /// any free port, see local_port) that replies to the sender of the last
  /// datagram received. Throws LinkError if the address is taken.
  static std::unique_ptr<UdpLink> listen(const std::string& host, std::uint16_t port);

  /// Sends one datagram. A listening link throws LinkError until a peer
  /// has sent to it. An ICMP "port unreachable" from a peer that is not up
  /// yet is not an error: the datagram is lost, as on a radio link.
  void send(std::span<const std::uint8_t> bytes) override;
  std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  std::string describe() const override;

  /// The bound local port.
  std::uint16_t local_port() const;
  /// True when a listening link knows whom to answer (always for connect).
  bool has_peer() const { return peer_length_ != 0; }

 private:
  UdpLink(FileDescriptor socket, bool listening, std::string url);

  FileDescriptor socket_;
  bool listening_;
  std::string url_;
  sockaddr_storage peer_{};
  socklen_t peer_length_ = 0;
  /// Bytes of the last datagram not yet handed out.
  std::vector<std::uint8_t> pending_;
  std::size_t pending_offset_ = 0;
};

}  // namespace terraclean::link
