#pragma once
/// Link URLs, as given on a command line:
///
///   udp://HOST:PORT          send to HOST:PORT, receive only from it
///   udp-listen://HOST:PORT   bind HOST:PORT (HOST may be empty: every
///                            interface), answer the last sender
///   serial:PATH[?baud=N]     serial device PATH (absolute), N bit/s
///                            (default 115200), e.g. serial:/dev/rfcomm0
///
/// HOST may be a name, an IPv4 address, or an IPv6 address in brackets.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "terraclean/link/link.hpp"

namespace terraclean::link {

struct LinkUrl {
  enum class Kind { kUdpConnect, kUdpListen, kSerial };
  Kind kind = Kind::kUdpConnect;
  /// UDP host, without brackets (may be empty for kUdpListen).
  std::string host;
  /// UDP port, 1..65535 (0 allowed for kUdpListen: any free port).
  std::uint16_t port = 0;
  /// Serial device path.
  std::string path;
  /// Serial rate [bit/s].
  int baud = 0;
};

/// Parses `url`. Throws LinkError with a message naming the URL, the part
/// at fault and its value, e.g.
/// `link URL "udp://robot:99999": port must be 1..65535, got "99999"`.
LinkUrl parse_link_url(std::string_view url);

/// Opens the link `url` names. Throws LinkError for a bad URL (as
/// parse_link_url) or a link that cannot be opened.
std::unique_ptr<Link> make_link(std::string_view url);

}  // namespace terraclean::link
