// Serial transport: termios raw mode on a tty (USB serial, rfcomm).

#include "terraclean/link/serial_link.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace terraclean::link {
namespace {

struct BaudRate {
  int bits_per_second;
  speed_t code;
};

constexpr BaudRate kBaudRates[] = {
    {9600, B9600},     {19200, B19200},   {38400, B38400},     {57600, B57600},
    {115200, B115200}, {230400, B230400}, {460800, B460800},   {500000, B500000},
    {921600, B921600}, {1000000, B1000000}, {2000000, B2000000},
};

/// Time a blocked write may wait for the line to drain [ms].
constexpr int kWriteTimeoutMs = 2000;

}  // namespace

bool is_supported_baud(int baud) {
  for (const BaudRate& rate : kBaudRates) {
    if (rate.bits_per_second == baud) {
      return true;
    }
  }
  return false;
}

SerialLink::SerialLink(const std::string& path, int baud) : path_(path), baud_(baud) {
  speed_t speed = 0;
  bool found = false;
  for (const BaudRate& rate : kBaudRates) {
    if (rate.bits_per_second == baud) {
      speed = rate.code;
      found = true;
    }
  }
  if (!found) {
    throw LinkError(describe() + ": unsupported baud rate " + std::to_string(baud));
  }
  device_ = FileDescriptor(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!device_.valid()) {
    throw LinkError(describe() + ": cannot open " + path + ": " + std::strerror(errno));
  }
  termios settings{};
  if (::tcgetattr(device_.get(), &settings) != 0) {
    throw LinkError(describe() + ": " + path + " is not a serial device: " + std::strerror(errno));
  }
  ::cfmakeraw(&settings);
  settings.c_cflag |= CLOCAL | CREAD;
  settings.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  settings.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  settings.c_cc[VMIN] = 0;
  settings.c_cc[VTIME] = 0;
  if (::cfsetispeed(&settings, speed) != 0 || ::cfsetospeed(&settings, speed) != 0 ||
      ::tcsetattr(device_.get(), TCSANOW, &settings) != 0) {
    throw LinkError(describe() + ": cannot configure " + path + ": " + std::strerror(errno));
  }
  ::tcflush(device_.get(), TCIOFLUSH);
}

void SerialLink::send(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(device_.get(), bytes.data() + done, bytes.size() - done);
    if (wrote > 0) {
      done += static_cast<std::size_t>(wrote);
      continue;
    }
    if (wrote < 0 && errno == EINTR) {
      continue;
    }
    if (wrote < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (!wait_ready(device_.get(), kWriteTimeoutMs, true, path_.c_str())) {
        throw LinkError(describe() + ": write timed out (is the line flow-controlled?)");
      }
      continue;
    }
    throw LinkError(describe() + ": write failed: " + std::strerror(errno));
  }
}

std::size_t SerialLink::receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (!wait_ready(device_.get(), left < 0 ? 0 : static_cast<int>(left), false, path_.c_str())) {
      return 0;
    }
    const ssize_t got = ::read(device_.get(), buffer.data(), buffer.size());
    if (got > 0) {
      return static_cast<std::size_t>(got);
    }
    if (got < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (Clock::now() >= deadline) {
        return 0;
      }
      continue;
    }
    if (got == 0 || errno == EIO) {
      // Hang-up: the far end closed (a pty master, a dropped rfcomm link).
      throw LinkError(describe() + ": the line hung up");
    }
    throw LinkError(describe() + ": read failed: " + std::strerror(errno));
  }
}

std::string SerialLink::describe() const { return "serial:" + path_ + "?baud=" + std::to_string(baud_); }

}  // namespace terraclean::link
