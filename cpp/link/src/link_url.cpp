// Link URL parsing and the transport factory.

#include "terraclean/link/link_url.hpp"

#include <charconv>

#include "terraclean/link/serial_link.hpp"
#include "terraclean/link/udp_link.hpp"

namespace terraclean::link {
namespace {

[[noreturn]] void fail(std::string_view url, const std::string& problem) {
  throw LinkError("link URL \"" + std::string(url) + "\": " + problem);
}

bool parse_int(std::string_view text, long long& value) {
  if (text.empty()) {
    return false;
  }
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

void parse_host_port(std::string_view url, std::string_view authority, bool listening, LinkUrl& out) {
  std::string_view host;
  std::string_view port_text;
  if (!authority.empty() && authority.front() == '[') {
    const std::size_t close = authority.find(']');
    if (close == std::string_view::npos) {
      fail(url, "unclosed '[' in host \"" + std::string(authority) + "\"");
    }
    host = authority.substr(1, close - 1);
    const std::string_view rest = authority.substr(close + 1);
    if (rest.empty() || rest.front() != ':') {
      fail(url, "expected \":PORT\" after \"" + std::string(authority.substr(0, close + 1)) + "\"");
    }
    port_text = rest.substr(1);
  } else {
    const std::size_t colon = authority.rfind(':');
    if (colon == std::string_view::npos) {
      fail(url, "missing \":PORT\" in \"" + std::string(authority) + "\"");
    }
    host = authority.substr(0, colon);
    if (host.find(':') != std::string_view::npos) {
      fail(url, "an IPv6 host needs brackets, got \"" + std::string(host) + "\"");
    }
    port_text = authority.substr(colon + 1);
  }
  if (host.empty() && !listening) {
    fail(url, "missing host before \":" + std::string(port_text) + "\"");
  }
  if (host.find_first_of("/?#@ ") != std::string_view::npos) {
    fail(url, "bad host \"" + std::string(host) + "\"");
  }
  long long port = 0;
  const long long lowest = listening ? 0 : 1;
  if (!parse_int(port_text, port) || port < lowest || port > 65535) {
    fail(url, std::string("port must be ") + (listening ? "0" : "1") + "..65535, got \"" + std::string(port_text) +
                  "\"");
  }
  out.host = std::string(host);
  out.port = static_cast<std::uint16_t>(port);
}

void parse_serial(std::string_view url, std::string_view rest, LinkUrl& out) {
  const std::size_t query = rest.find('?');
  const std::string_view path = rest.substr(0, query);
  if (path.empty()) {
    fail(url, "missing device path after \"serial:\"");
  }
  if (path.front() != '/') {
    fail(url, "device path must be absolute, got \"" + std::string(path) + "\"");
  }
  out.path = std::string(path);
  out.baud = kDefaultBaud;
  if (query == std::string_view::npos) {
    return;
  }
  std::string_view options = rest.substr(query + 1);
  while (!options.empty()) {
    const std::size_t amp = options.find('&');
    const std::string_view option = options.substr(0, amp);
    options = amp == std::string_view::npos ? std::string_view() : options.substr(amp + 1);
    const std::size_t equals = option.find('=');
    const std::string_view key = option.substr(0, equals);
    const std::string_view value = equals == std::string_view::npos ? std::string_view() : option.substr(equals + 1);
    if (key != "baud") {
      fail(url, "unknown option \"" + std::string(key) + "\" (known: baud)");
    }
    long long baud = 0;
    if (!parse_int(value, baud) || baud <= 0 || baud > 100000000 || !is_supported_baud(static_cast<int>(baud))) {
      fail(url, "unsupported baud rate \"" + std::string(value) +
                    "\" (use 9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 921600, 1000000 or "
                    "2000000)");
    }
    out.baud = static_cast<int>(baud);
  }
}

}  // namespace

LinkUrl parse_link_url(std::string_view url) {
  LinkUrl out;
  constexpr std::string_view kUdp = "udp://";
  constexpr std::string_view kUdpListen = "udp-listen://";
  constexpr std::string_view kSerial = "serial:";
  if (url.starts_with(kUdp)) {
    out.kind = LinkUrl::Kind::kUdpConnect;
    parse_host_port(url, url.substr(kUdp.size()), false, out);
  } else if (url.starts_with(kUdpListen)) {
    out.kind = LinkUrl::Kind::kUdpListen;
    parse_host_port(url, url.substr(kUdpListen.size()), true, out);
  } else if (url.starts_with(kSerial)) {
    out.kind = LinkUrl::Kind::kSerial;
    parse_serial(url, url.substr(kSerial.size()), out);
  } else {
    fail(url, "unknown scheme (use udp://HOST:PORT, udp-listen://HOST:PORT or serial:/dev/DEVICE?baud=N)");
  }
  return out;
}

std::unique_ptr<Link> make_link(std::string_view url) {
  const LinkUrl parsed = parse_link_url(url);
  switch (parsed.kind) {
    case LinkUrl::Kind::kUdpConnect:
      return UdpLink::connect(parsed.host, parsed.port);
    case LinkUrl::Kind::kUdpListen:
      return UdpLink::listen(parsed.host, parsed.port);
    case LinkUrl::Kind::kSerial:
      return std::make_unique<SerialLink>(parsed.path, parsed.baud);
  }
  fail(url, "unhandled link kind");
}

}  // namespace terraclean::link
