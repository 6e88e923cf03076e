// UDP transport over real loopback sockets.

#include <gtest/gtest.h>

#include <array>
#include <chrono>

#include "firmware_frames.hpp"
#include "terraclean/link/udp_link.hpp"

namespace {

using namespace terraclean::link;
using namespace std::chrono_literals;
using terraclean::test::Bytes;

Bytes receive_all(Link& link, std::size_t want, std::chrono::milliseconds timeout) {
  Bytes out;
  std::array<std::uint8_t, 256> buffer{};
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (out.size() < want && std::chrono::steady_clock::now() < deadline) {
    const std::size_t got = link.receive(buffer, 50ms);
    out.insert(out.end(), buffer.begin(), buffer.begin() + static_cast<long>(got));
  }
  return out;
}

TEST(UdpLink, ConnectAndListenExchangeDatagramsBothWays) {
  const auto robot = UdpLink::listen("127.0.0.1", 0);
  const std::uint16_t port = robot->local_port();
  ASSERT_NE(port, 0);
  EXPECT_FALSE(robot->has_peer());
  const auto pc = UdpLink::connect("127.0.0.1", port);

  const Bytes command = {0xD5, 1, 2, 3};
  pc->send(command);
  EXPECT_EQ(receive_all(*robot, command.size(), 2000ms), command);
  EXPECT_TRUE(robot->has_peer());

  const Bytes reply = {9, 8, 7};
  robot->send(reply);
  EXPECT_EQ(receive_all(*pc, reply.size(), 2000ms), reply);
}

TEST(UdpLink, ReceiveTimesOutWithoutData) {
  const auto link = UdpLink::listen("127.0.0.1", 0);
  std::array<std::uint8_t, 16> buffer{};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(link->receive(buffer, 100ms), 0u);
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, 90ms);
  EXPECT_LT(waited, 1000ms);
}

TEST(UdpLink, ADatagramLargerThanTheBufferIsHandedOutInPieces) {
  const auto robot = UdpLink::listen("127.0.0.1", 0);
  const auto pc = UdpLink::connect("127.0.0.1", robot->local_port());
  Bytes big(200);
  for (std::size_t i = 0; i < big.size(); ++i) {
    big[i] = static_cast<std::uint8_t>(i);
  }
  pc->send(big);
  std::array<std::uint8_t, 64> buffer{};
  Bytes got;
  while (got.size() < big.size()) {
    const std::size_t n = robot->receive(buffer, 2000ms);
    ASSERT_GT(n, 0u);
    EXPECT_LE(n, buffer.size());
    got.insert(got.end(), buffer.begin(), buffer.begin() + static_cast<long>(n));
  }
  EXPECT_EQ(got, big);
}

TEST(UdpLink, ListenerCannotSendBeforeAPeerSpeaks) {
  const auto robot = UdpLink::listen("127.0.0.1", 0);
  const Bytes bytes = {1};
  EXPECT_THROW(robot->send(bytes), LinkError);
}

TEST(UdpLink, SendingToAClosedPortIsNotAnError) {
  std::uint16_t port = 0;
  {
    const auto gone = UdpLink::listen("127.0.0.1", 0);
    port = gone->local_port();
  }
  const auto pc = UdpLink::connect("127.0.0.1", port);
  const Bytes bytes = {1, 2};
  EXPECT_NO_THROW(pc->send(bytes));
  std::array<std::uint8_t, 8> buffer{};
  EXPECT_EQ(pc->receive(buffer, 50ms), 0u);  // the ICMP error is swallowed
  EXPECT_NO_THROW(pc->send(bytes));
}

TEST(UdpLink, BindingATakenPortFailsNamingIt) {
  const auto first = UdpLink::listen("127.0.0.1", 0);
  const std::uint16_t port = first->local_port();
  try {
    UdpLink::listen("127.0.0.1", port);
    FAIL() << "bound a taken port";
  } catch (const LinkError& error) {
    EXPECT_NE(std::string(error.what()).find(std::to_string(port)), std::string::npos) << error.what();
  }
}

}  // namespace
