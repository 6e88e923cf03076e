// The PC end (RobotConnection) against the firmware's RobotCore, over real
// loopback UDP and a real pseudo-terminal, plain and signed.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <thread>

#include "firmware_frames.hpp"
#include "terraclean/firmware/robot_core.hpp"
#include "terraclean/link/robot_connection.hpp"
#include "terraclean/link/serial_link.hpp"
#include "terraclean/link/signing_clock.hpp"
#include "terraclean/link/udp_link.hpp"

namespace {

using namespace terraclean;
using namespace terraclean::link;
using namespace std::chrono_literals;

/// Robot side over a Link: pumps received bytes into a RobotCore, ticks it
/// every 10 ms of simulated time per step, sends what it queues.
struct LinkedRobot {
  LinkedRobot(Link& robot_end, firmware::RobotConfig config = {}) : link(robot_end), core(config) {}
  void step() {
    std::array<std::uint8_t, 256> bytes{};
    for (;;) {
      const std::size_t n = link.receive(bytes, 0ms);
      if (n == 0) {
        break;
      }
      for (std::size_t i = 0; i < n; ++i) {
        core.receive_byte(bytes[i]);
      }
    }
    now_ms += 10;
    output = core.tick(now_ms, sensors);
    std::uint8_t frame[firmware::kMaxFrameSize];
    while (std::size_t size = core.next_tx_frame(frame, sizeof frame)) {
      link.send(std::span<const std::uint8_t>(frame, size));
    }
  }
  Link& link;
  firmware::RobotCore core;
  firmware::RobotSensors sensors;
  firmware::WheelSpeeds output;
  std::uint32_t now_ms = 0;
};

/// Steps the robot until it has seen a command (or a timeout).
void step_until(LinkedRobot& robot, const auto& done) {
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    robot.step();
    std::this_thread::sleep_for(1ms);
  }
}

template <class T>
std::optional<T> receive_kind(RobotConnection& pc, LinkedRobot& robot) {
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  while (std::chrono::steady_clock::now() < deadline) {
    robot.step();
    if (auto message = pc.receive(5ms)) {
      if (const T* wanted = std::get_if<T>(&message->message)) {
        return *wanted;
      }
    }
  }
  return std::nullopt;
}

TEST(RobotConnection, DrivesTheRobotOverUdpAndReadsTelemetry) {
  auto robot_link = UdpLink::listen("127.0.0.1", 0);
  RobotConnection pc(UdpLink::connect("127.0.0.1", robot_link->local_port()));
  firmware::RobotConfig config;
  config.max_acceleration = 100.0f;
  LinkedRobot robot(*robot_link, config);

  pc.send_wheel_speeds(0.2f, 0.15f);
  step_until(robot, [&] { return robot.core.target().left != 0.0f; });
  EXPECT_FLOAT_EQ(robot.core.target().left, 0.2f);
  EXPECT_FLOAT_EQ(robot.core.target().right, 0.15f);

  robot.sensors.left_ticks = 400;
  robot.sensors.right_ticks = 400;
  const auto telemetry = receive_kind<firmware::Telemetry>(pc, robot);
  ASSERT_TRUE(telemetry.has_value());
  EXPECT_EQ(telemetry->last_command_seq, 0);

  const std::uint8_t stop_seq = pc.send_stop();
  const auto ack = receive_kind<firmware::Acknowledgement>(pc, robot);
  ASSERT_TRUE(ack.has_value());
  EXPECT_EQ(ack->message_id, static_cast<std::uint8_t>(firmware::MessageId::kStop));
  EXPECT_EQ(ack->sequence, stop_seq);
  EXPECT_EQ(pc.counters().rejected(), 0u);
}

TEST(RobotConnection, SignedSessionOverAPseudoTerminal) {
  FileDescriptor master(::posix_openpt(O_RDWR | O_NOCTTY));
  ASSERT_TRUE(master.valid());
  ASSERT_EQ(::grantpt(master.get()), 0);
  ASSERT_EQ(::unlockpt(master.get()), 0);
  const std::string slave = ::ptsname(master.get());

  /// The robot's end of the wire: the pty master, as a Link.
  struct MasterLink final : Link {
    explicit MasterLink(int master_fd) : fd(master_fd) {}
    void send(std::span<const std::uint8_t> bytes) override {
      ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    }
    std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override {
      if (!wait_ready(fd, static_cast<int>(timeout.count()), false, "pty master")) {
        return 0;
      }
      const ssize_t n = ::read(fd, buffer.data(), buffer.size());
      return n > 0 ? static_cast<std::size_t>(n) : 0;
    }
    std::string describe() const override { return "pty master"; }
    int fd;
  } robot_link(master.get());

  firmware::SigningKey key;
  for (std::size_t i = 0; i < firmware::kSigningKeySize; ++i) {
    key.bytes[i] = static_cast<std::uint8_t>(3 * i + 1);
  }
  ConnectionConfig config;
  config.signing_key = key;
  config.link_id = 2;
  RobotConnection pc(std::make_unique<SerialLink>(slave, 115200), config);
  firmware::RobotConfig robot_config;
  robot_config.max_acceleration = 100.0f;
  LinkedRobot robot(robot_link, robot_config);
  robot.core.enable_signing(key, 5);

  pc.send_wheel_speeds(0.1f, 0.1f);
  step_until(robot, [&] { return robot.core.target().left != 0.0f; });
  EXPECT_FLOAT_EQ(robot.core.target().left, 0.1f);
  const auto telemetry = receive_kind<firmware::Telemetry>(pc, robot);
  ASSERT_TRUE(telemetry.has_value());
  EXPECT_TRUE(telemetry->status & firmware::status::kSigning);
  EXPECT_EQ(pc.counters().bad_signature, 0u);
  EXPECT_EQ(robot.core.counters().bad_signature, 0u);

  // A PC without the key is refused by the robot.
  const std::uint32_t refused_before = robot.core.counters().unsigned_refused;
  RobotConnection stranger(std::make_unique<SerialLink>(slave, 115200));
  stranger.send_wheel_speeds(0.3f, 0.3f);
  step_until(robot, [&] { return robot.core.counters().unsigned_refused > refused_before; });
  EXPECT_EQ(robot.core.counters().unsigned_refused, refused_before + 1);
  EXPECT_FLOAT_EQ(robot.core.target().left, 0.1f);
}

TEST(SigningClock, CountsTenMicrosecondUnitsSince2015) {
  const auto epoch = std::chrono::system_clock::time_point(std::chrono::seconds(1420070400));
  EXPECT_EQ(signing_timestamp(epoch), 0u);
  EXPECT_EQ(signing_timestamp(epoch + 1s), 100000u);
  EXPECT_GT(signing_timestamp_now(), (2024ull - 2015ull) * 365ull * 86400ull * 100000ull);
}

}  // namespace
