// Serial transport over a real pseudo-terminal pair: SerialLink opens the
// slave side as it would /dev/ttyUSB0 or /dev/rfcomm0; the test holds the
// master side, as the robot would.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <string>

#include "firmware_frames.hpp"
#include "terraclean/link/file_descriptor.hpp"
#include "terraclean/link/link_url.hpp"
#include "terraclean/link/serial_link.hpp"

namespace {

using namespace terraclean::link;
using namespace std::chrono_literals;
using terraclean::test::Bytes;

/// A pseudo-terminal: the master end and the slave's device path.
struct PseudoTerminal {
  PseudoTerminal() {
    master = FileDescriptor(::posix_openpt(O_RDWR | O_NOCTTY));
    if (!master.valid() || ::grantpt(master.get()) != 0 || ::unlockpt(master.get()) != 0) {
      return;
    }
    const char* name = ::ptsname(master.get());
    if (name != nullptr) {
      slave_path = name;
    }
  }
  void write_all(const Bytes& bytes) const {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(master.get(), bytes.data() + done, bytes.size() - done);
      ASSERT_GT(n, 0);
      done += static_cast<std::size_t>(n);
    }
  }
  Bytes read_some(std::size_t want, int timeout_ms) const {
    Bytes out;
    std::array<std::uint8_t, 256> buffer{};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (out.size() < want && std::chrono::steady_clock::now() < deadline) {
      if (!wait_ready(master.get(), 50, false, "pty master")) {
        continue;
      }
      const ssize_t n = ::read(master.get(), buffer.data(), buffer.size());
      if (n > 0) {
        out.insert(out.end(), buffer.begin(), buffer.begin() + n);
      }
    }
    return out;
  }
  FileDescriptor master;
  std::string slave_path;
};

TEST(SerialLink, BytesTravelBothWaysUnaltered) {
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty()) << "no pseudo-terminal available";
  SerialLink link(pty.slave_path, 115200);
  EXPECT_EQ(link.describe(), "serial:" + pty.slave_path + "?baud=115200");

  // Every byte value, including the ones a cooked tty would eat or
  // translate (CR, LF, XON/XOFF, ^C, ^D, DEL).
  Bytes all(256);
  for (std::size_t i = 0; i < all.size(); ++i) {
    all[i] = static_cast<std::uint8_t>(i);
  }
  link.send(all);
  EXPECT_EQ(pty.read_some(all.size(), 2000), all);

  pty.write_all(all);
  Bytes got;
  std::array<std::uint8_t, 100> buffer{};
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (got.size() < all.size() && std::chrono::steady_clock::now() < deadline) {
    const std::size_t n = link.receive(buffer, 100ms);
    got.insert(got.end(), buffer.begin(), buffer.begin() + static_cast<long>(n));
  }
  EXPECT_EQ(got, all);
}

TEST(SerialLink, ReceiveTimesOut) {
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty());
  SerialLink link(pty.slave_path, 9600);
  std::array<std::uint8_t, 8> buffer{};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(link.receive(buffer, 100ms), 0u);
  EXPECT_GE(std::chrono::steady_clock::now() - start, 90ms);
}

TEST(SerialLink, MakeLinkOpensASerialUrl) {
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty());
  const auto link = make_link("serial:" + pty.slave_path + "?baud=57600");
  const Bytes hello = {0xD5, 0x00};
  link->send(hello);
  EXPECT_EQ(pty.read_some(2, 2000), hello);
}

TEST(SerialLink, RejectsAnUnsupportedBaudRate) {
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty());
  EXPECT_THROW(SerialLink(pty.slave_path, 12345), LinkError);
}

TEST(SerialLink, HangUpIsAnError) {
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty());
  SerialLink link(pty.slave_path, 115200);
  pty.master.close();
  std::array<std::uint8_t, 8> buffer{};
  EXPECT_THROW(link.receive(buffer, 500ms), LinkError);
}

}  // namespace
