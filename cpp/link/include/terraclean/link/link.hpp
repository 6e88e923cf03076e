#pragma once
/// A byte link to the robot: the transport under the frame codec. The
/// transports are UDP (udp_link.hpp) and serial lines, USB or Bluetooth SPP
/// (serial_link.hpp); make_link (link_url.hpp) picks one from a URL.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace terraclean::link {

/// A link could not be opened, or failed while in use. The message names
/// the link and the system error.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Link {
 public:
  virtual ~Link() = default;
  Link() = default;
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  /// Sends `bytes` (for UDP: as one datagram, so pass whole frames).
  /// Throws LinkError.
  virtual void send(std::span<const std::uint8_t> bytes) = 0;

  /// Waits up to `timeout` [ms] for received bytes, copies up to
  /// `buffer.size()` of them and returns how many; 0 when none came in
  /// time. Bytes not taken stay for the next call. Throws LinkError.
  virtual std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) = 0;

  /// The link as a URL, e.g. "udp://127.0.0.1:14550".
  virtual std::string describe() const = 0;
};

}  // namespace terraclean::link
