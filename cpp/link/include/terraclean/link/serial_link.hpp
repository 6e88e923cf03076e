#pragma once
/// The robot link over a serial line: a USB serial adapter (/dev/ttyUSB0,
/// /dev/ttyACM0) or a Bluetooth SPP port bound with rfcomm (/dev/rfcomm0).
/// Raw 8N1, no flow control, set up with termios.

#include <string>

#include "terraclean/link/file_descriptor.hpp"
#include "terraclean/link/link.hpp"

namespace terraclean::link {

/// Baud rate when a URL names none [bit/s].
inline constexpr int kDefaultBaud = 115200;

/// True when `baud` [bit/s] is one of the rates SerialLink can set:
/// 9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 921600,
/// 1000000, 2000000.
bool is_supported_baud(int baud);

class SerialLink final : public Link {
 public:
  /// Opens the serial device at `path` at `baud` [bit/s]. Throws LinkError
  /// naming the path if it cannot be opened or configured, or the rate is
  /// not supported.
  SerialLink(const std::string& path, int baud = kDefaultBaud);

  void send(std::span<const std::uint8_t> bytes) override;
  std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  std::string describe() const override;

 private:
  FileDescriptor device_;
  std::string path_;
  int baud_;
};

}  // namespace terraclean::link
