// LinkRobotDriver against the firmware's RobotCore on the other end of a
// loopback UDP pair, the robot running on its own thread in real time.

#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "terraclean/firmware/robot_core.hpp"
#include "terraclean/link/link_robot_driver.hpp"
#include "terraclean/link/udp_link.hpp"

namespace {

using namespace terraclean;
using namespace terraclean::link;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// A RobotCore behind a listening UDP link, ticked every 10 ms on a thread.
class RobotOnThread {
 public:
  RobotOnThread() : link_(UdpLink::listen("127.0.0.1", 0)), core_(config()) {
    thread_ = std::thread([this] { run(); });
  }
  ~RobotOnThread() { halt(); }

  static firmware::RobotConfig config() {
    firmware::RobotConfig config;
    config.max_acceleration = 100.0f;  // the target shows at once in the output
    return config;
  }
  std::uint16_t port() const { return link_->local_port(); }
  /// Stops ticking and answering: the link goes quiet.
  void halt() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  struct Snapshot {
    firmware::WheelSpeeds target;
    std::uint16_t status = 0;
    std::uint32_t wheel_commands_ok = 0;
    firmware::LinkCounters counters;
  };
  Snapshot snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return snapshot_;
  }

 private:
  void run() {
    std::array<std::uint8_t, 512> bytes{};
    std::uint32_t now_ms = 0;
    auto next = Clock::now();
    while (running_) {
      next += 10ms;
      while (Clock::now() < next) {
        const std::size_t n = link_->receive(bytes, 1ms);
        for (std::size_t i = 0; i < n; ++i) core_.receive_byte(bytes[i]);
      }
      now_ms += 10;
      core_.tick(now_ms, {});
      std::uint8_t frame[firmware::kMaxFrameSize];
      while (const std::size_t size = core_.next_tx_frame(frame, sizeof frame)) {
        if (link_->has_peer()) link_->send(std::span<const std::uint8_t>(frame, size));
      }
      std::lock_guard<std::mutex> lock(mutex_);
      snapshot_.target = core_.target();
      snapshot_.status = core_.status();
      snapshot_.counters = core_.counters();
    }
  }

  std::unique_ptr<UdpLink> link_;
  firmware::RobotCore core_;
  std::atomic<bool> running_{true};
  mutable std::mutex mutex_;
  Snapshot snapshot_;
  std::thread thread_;
};

TEST(LinkRobotDriver, SendsOneCommandPerPeriodAtAFixedRateAndReadsTelemetry) {
  RobotOnThread robot;
  RobotConnection connection(UdpLink::connect("127.0.0.1", robot.port()));
  LinkDriverConfig config;
  config.period = 0.02;
  LinkRobotDriver driver(connection, config);
  ASSERT_TRUE(driver.wait_for_robot(2000ms));

  std::vector<Clock::time_point> sent;
  driver.set_command_observer([&](const SentCommand& command) { sent.push_back(command.sent); });
  const auto began = Clock::now();
  for (int i = 0; i < 25; ++i) {
    // Some work between periods, less than one period: it must not stretch them.
    std::this_thread::sleep_for(5ms);
    driver.drive({0.2, 0.1});
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - began).count();
  ASSERT_EQ(sent.size(), 25u);
  // The first command went out at once, and began the fixed-rate schedule:
  // command i goes out when drive() is called, which is no earlier than i
  // periods after the first (drive() returns at the end of its period), the
  // caller's 5 ms of work after that. A late one is followed by a shorter
  // gap, as the schedule catches up. How late depends on the machine's load,
  // so only the median gap is held to the period
  // (bench/robot_link_latency.py measures the spread).
  std::vector<double> gaps;
  for (std::size_t i = 2; i < sent.size(); ++i) {
    gaps.push_back(std::chrono::duration<double>(sent[i] - sent[i - 1]).count());
    EXPECT_GE(std::chrono::duration<double>(sent[i] - sent[0]).count(), static_cast<double>(i) * 0.02 - 0.001)
        << "command " << i;
  }
  EXPECT_GE(elapsed, 24 * 0.02 - 0.001);
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
  EXPECT_NEAR(gaps[gaps.size() / 2], 0.02, 0.005);
  EXPECT_EQ(driver.health().commands_sent, 25u);
  // Telemetry every 50 ms over 0.5 s.
  EXPECT_GE(driver.health().telemetry_received, 7u);
  ASSERT_TRUE(driver.health().last_telemetry.has_value());
  EXPECT_FLOAT_EQ(driver.health().last_telemetry->left_speed, 0.2f);
  EXPECT_FLOAT_EQ(driver.health().last_telemetry->right_speed, 0.1f);
  EXPECT_FALSE(driver.link_lost());
  EXPECT_LT(driver.since_telemetry(), 0.1);
  const auto seen = robot.snapshot();
  EXPECT_FLOAT_EQ(seen.target.left, 0.2f);
  EXPECT_FLOAT_EQ(seen.target.right, 0.1f);
  EXPECT_EQ(seen.counters.rejected(), 0u);
  EXPECT_EQ(seen.counters.sequence_lost, 0u);
}

TEST(LinkRobotDriver, StopsTheRobotWhenDestroyed) {
  RobotOnThread robot;
  RobotConnection connection(UdpLink::connect("127.0.0.1", robot.port()));
  {
    LinkDriverConfig config;
    config.period = 0.02;
    LinkRobotDriver driver(connection, config);
    ASSERT_TRUE(driver.wait_for_robot(2000ms));
    for (int i = 0; i < 5; ++i) driver.drive({0.3, 0.3});
    EXPECT_FLOAT_EQ(robot.snapshot().target.left, 0.3f);
  }
  std::this_thread::sleep_for(30ms);
  const auto seen = robot.snapshot();
  EXPECT_TRUE(seen.status & firmware::status::kStopped);
  EXPECT_FALSE(seen.status & firmware::status::kWatchdogStop);  // stopped by STOP, not by the watchdog
  EXPECT_FLOAT_EQ(seen.target.left, 0.0f);
  EXPECT_FLOAT_EQ(seen.target.right, 0.0f);
}

TEST(LinkRobotDriver, StopIsAcknowledged) {
  RobotOnThread robot;
  RobotConnection connection(UdpLink::connect("127.0.0.1", robot.port()));
  LinkRobotDriver driver(connection, {});
  ASSERT_TRUE(driver.wait_for_robot(2000ms));
  driver.drive({0.1, 0.1});
  EXPECT_TRUE(driver.stop(firmware::StopReason::kEmergency));
  EXPECT_EQ(driver.health().stops_sent, 1u);
  EXPECT_GE(driver.health().acknowledgements, 1u);
}

TEST(LinkRobotDriver, TheLinkIsLostWhenTelemetryStops) {
  RobotOnThread robot;
  RobotConnection connection(UdpLink::connect("127.0.0.1", robot.port()));
  LinkDriverConfig config;
  config.period = 0.02;
  config.link_timeout = 0.15;
  LinkRobotDriver driver(connection, config);
  ASSERT_TRUE(driver.wait_for_robot(2000ms));
  for (int i = 0; i < 5; ++i) driver.drive({0.1, 0.1});
  EXPECT_FALSE(driver.link_lost());
  robot.halt();
  const auto cut = Clock::now();
  while (!driver.link_lost() && Clock::now() - cut < 2s) driver.drive({0.1, 0.1});
  EXPECT_TRUE(driver.link_lost());
  const double noticed = std::chrono::duration<double>(Clock::now() - cut).count();
  // Within the timeout after the last telemetry (at most 50 ms before the cut), plus a period.
  EXPECT_LT(noticed, 0.15 + 0.02 + 0.03);
  EXPECT_GT(driver.since_telemetry(), 0.15);
}

TEST(LinkRobotDriver, WaitForRobotGivesUpWhenNoneAnswers) {
  auto nobody = UdpLink::listen("127.0.0.1", 0);  // bound, never answers
  RobotConnection connection(UdpLink::connect("127.0.0.1", nobody->local_port()));
  LinkRobotDriver driver(connection, {});
  const auto began = Clock::now();
  EXPECT_FALSE(driver.wait_for_robot(200ms));
  // It waits the whole 200 ms, and not much more (how much depends on the load).
  const double waited = std::chrono::duration<double>(Clock::now() - began).count();
  EXPECT_GE(waited, 0.2 - 0.001);
  EXPECT_LT(waited, 1.0);
  EXPECT_GE(driver.health().heartbeats_sent, 2u);
  EXPECT_TRUE(driver.link_lost() || driver.since_telemetry() > 0.19);
}

TEST(LinkRobotDriver, CountsAnOverrunWhenTheCallerIsAWholePeriodLate) {
  RobotOnThread robot;
  RobotConnection connection(UdpLink::connect("127.0.0.1", robot.port()));
  LinkDriverConfig config;
  config.period = 0.02;
  LinkRobotDriver driver(connection, config);
  driver.drive({0.0, 0.0});
  std::this_thread::sleep_for(50ms);
  driver.drive({0.0, 0.0});
  driver.drive({0.0, 0.0});
  EXPECT_EQ(driver.health().overruns, 1u);
}

TEST(LinkRobotDriver, RejectsABadPeriod) {
  auto nobody = UdpLink::listen("127.0.0.1", 0);
  RobotConnection connection(UdpLink::connect("127.0.0.1", nobody->local_port()));
  LinkDriverConfig config;
  config.period = 0.0;
  EXPECT_THROW(LinkRobotDriver(connection, config), std::invalid_argument);
}

}  // namespace
