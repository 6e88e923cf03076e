// CameraStreamer renders the scenes it is handed on its own thread and
// publishes them on its MJPEG server.

#include "terraclean/link/camera_streamer.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "terraclean/sim_loop/sim_camera.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::link {
namespace {

/// Waits, with a bound generous for a loaded machine, until done().
template <class Done>
bool eventually(const Done& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return done();
}

TEST(LinkCameraStreamer, RendersAndPublishesWhatItIsHanded) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  const sim::Simulator simulator(ring);
  CameraStreamer streamer(ring, sim_loop::framing_camera(ring), vision::CameraNoise::moderate(), {});
  EXPECT_NE(streamer.url().find("/stream.mjpg"), std::string::npos);
  EXPECT_EQ(streamer.rendered(), 0u);  // nothing handed, nothing drawn
  streamer.capture(sim_loop::scene_of(simulator));
  ASSERT_TRUE(eventually([&] { return streamer.stats().frames_published == 1; }));
  EXPECT_EQ(streamer.rendered(), 1u);
  for (int k = 0; k < 5; ++k) {
    streamer.capture(sim_loop::scene_of(simulator));
  }
  // At least the newest is drawn; scenes handed faster than drawn are skipped.
  ASSERT_TRUE(eventually([&] { return streamer.stats().frames_published >= 2; }));
  EXPECT_LE(streamer.rendered(), 6u);
  streamer.capture(sim_loop::scene_of(simulator));  // still pending when the streamer goes: it joins all the same
}

}  // namespace
}  // namespace terraclean::link
