// The accept loop and per-connection threads that the camera stream and the
// operator console share, exercised over loopback with plain sockets.

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "support/loopback_client.hpp"
#include "terraclean/link/connection_server.hpp"
#include "terraclean/link/tcp_listener.hpp"

namespace {

using namespace terraclean;
using namespace std::chrono_literals;

/// A client connected to the server on `port`, reads timing out after 2 s.
int connect_to(std::uint16_t port) { return test::connect_loopback(port, 2000); }

/// Everything the server sends until it closes the connection.
std::string read_all(int fd) { return test::read_until_closed(fd); }

link::FileDescriptor loopback_listener() { return link::listen_tcp("127.0.0.1", 0, "test server"); }

TEST(ConnectionServer, ServesEachConnectionAndClosesItAfterwards) {
  link::ConnectionServer server(loopback_listener(), "test server", [](const link::Connection& connection) {
    link::send_text(connection.socket.get(), "hello " + connection.peer.substr(0, connection.peer.find(':')));
  });
  ASSERT_NE(server.port(), 0);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(read_all(connect_to(server.port())), "hello 127.0.0.1");
  }
}

TEST(ConnectionServer, ServesConnectionsAtTheSameTime) {
  // Each handler waits until three are in at once: served one after the
  // other, none would finish.
  std::mutex mutex;
  std::condition_variable all_in;
  int inside = 0;
  link::ConnectionServer server(loopback_listener(), "test server", [&](const link::Connection& connection) {
    std::unique_lock<std::mutex> lock(mutex);
    ++inside;
    all_in.notify_all();
    const bool together = all_in.wait_for(lock, 5s, [&] { return inside >= 3; });
    link::send_text(connection.socket.get(), together ? "together" : "alone");
  });
  std::vector<int> clients;
  for (int i = 0; i < 3; ++i) {
    clients.push_back(connect_to(server.port()));
  }
  for (const int fd : clients) {
    EXPECT_EQ(read_all(fd), "together");
  }
}

TEST(ConnectionServer, AdmitSeesTheOpenCountAndMayRefuse) {
  std::atomic<bool> release{false};
  std::vector<std::size_t> seen;  // written on the accepting thread only
  link::ConnectionServer server(
      loopback_listener(), "test server",
      [&](const link::Connection& connection) {
        while (!release) std::this_thread::sleep_for(5ms);
        link::send_text(connection.socket.get(), "served");
      },
      [&](const link::Connection& connection, std::size_t open) {
        seen.push_back(open);
        if (open >= 1) {
          link::send_text(connection.socket.get(), "busy");
          return false;
        }
        return true;
      });
  const int first = connect_to(server.port());
  // The first is held open; wait until the server has taken it.
  for (int i = 0; i < 400 && server.open() == 0; ++i) std::this_thread::sleep_for(5ms);
  ASSERT_EQ(server.open(), 1u);
  EXPECT_EQ(read_all(connect_to(server.port())), "busy");
  release = true;
  EXPECT_EQ(read_all(first), "served");
  server.stop();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], 0u);
  EXPECT_EQ(seen[1], 1u);
}

TEST(ConnectionServer, StopEndsAHandlerBlockedOnAClientThatStoppedReading) {
  std::atomic<bool> ended{false};
  auto server = std::make_unique<link::ConnectionServer>(
      loopback_listener(), "test server", [&](const link::Connection& connection) {
        const std::string chunk(1 << 16, 'x');
        while (link::send_text(connection.socket.get(), chunk)) {
        }
        ended = true;
      });
  const int client = connect_to(server->port());  // never reads
  for (int i = 0; i < 400 && server->open() == 0; ++i) std::this_thread::sleep_for(5ms);
  ASSERT_EQ(server->open(), 1u);
  server->stop();  // returns only once the handler has
  EXPECT_TRUE(ended);
  EXPECT_EQ(server->open(), 0u);
  server->stop();  // again: nothing left to do
  ::close(client);
}

TEST(ConnectionServer, RunsItsStartHookOnTheAcceptingThread) {
  std::atomic<bool> ran{false};
  std::thread::id hook_thread;
  {
    link::ConnectionServer server(
        loopback_listener(), "test server", [](const link::Connection&) {}, nullptr,
        [&] {
          hook_thread = std::this_thread::get_id();
          ran = true;
        });
    for (int i = 0; i < 400 && !ran; ++i) std::this_thread::sleep_for(5ms);
  }
  EXPECT_TRUE(ran);
  EXPECT_NE(hook_thread, std::this_thread::get_id());
}

}  // namespace
