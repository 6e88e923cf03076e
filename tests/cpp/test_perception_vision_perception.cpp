// The executive's Perception from camera frames: the synthetic camera on a
// simulator, read back by the detector and tracker, gives the loop what the
// ground truth would, within the camera's accuracy; a lost camera stops it.

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "terraclean/behavior/policy.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/sim_camera.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/perception/vision_perception.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::perception {
namespace {

using namespace behavior;
using namespace sim_loop;

/// A camera that delivers `frames` frames of the simulator, then none.
class FailingCamera final : public vision::FrameSource {
 public:
  FailingCamera(const sim::Simulator& simulator, int frames)
      : camera_(simulator, framing_camera(simulator.scenario())), left_(frames) {}
  std::optional<vision::Frame> next() override {
    if (left_-- <= 0) return std::nullopt;
    return camera_.next();
  }

 private:
  SimCamera camera_;
  int left_;
};

TEST(VisionPerception, SeesWhatTheSimulatorHolds) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  sim::Simulator simulator(ring);
  const vision::PinholeCamera camera = framing_camera(ring);
  SimCamera frames(simulator, camera);
  VisionPerception perception(ring, frames, vision::Calibration::of(camera));
  const WorldView view = perception.observe();
  SimPerception truth(simulator);
  const WorldView expected = truth.observe();
  EXPECT_FALSE(view.robot_lost);
  EXPECT_LT((view.robot.position - expected.robot.position).norm(), 0.003);
  ASSERT_EQ(view.objects.size(), expected.objects.size());
  for (const scenario::Object& seen : view.objects) {
    double nearest = 1e9;
    for (const scenario::Object& object : expected.objects) {
      nearest = std::min(nearest, (object.position - seen.position).norm());
    }
    EXPECT_LT(nearest, 0.003) << seen.id;
    EXPECT_EQ(seen.id.substr(0, 1), "t");
  }
  EXPECT_TRUE(view.gone.empty());
}

TEST(VisionPerception, ALostCameraStopsTheLoop) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  sim::Simulator simulator(ring);
  FailingCamera frames(simulator, 2);
  VisionPerception perception(ring, frames, vision::Calibration::of(framing_camera(ring)));
  EXPECT_FALSE(perception.observe().robot_lost);
  EXPECT_FALSE(perception.observe().robot_lost);
  const WorldView lost = perception.observe();
  EXPECT_TRUE(lost.robot_lost);
  EXPECT_TRUE(perception.camera_lost());
}

TEST(VisionPerception, KegelringIsClearedFromPixelsTheSameWayTwice) {
  const scenario::Scenario ring = scenario::load_scenario("kegelring");
  SimulateOptions options;
  options.perception = PerceptionKind::vision;
  options.seed = 4;
  const RunResult first = simulate(ring, options);
  ASSERT_EQ(first.outcome, RunOutcome::cleared) << first.reason << "\n" << summarize(first);
  EXPECT_LE(first.sim_time, 120.0);
  RunResult second = simulate(ring, options);
  RunResult a = first;
  a.wall_time = second.wall_time = 0.0;
  EXPECT_EQ(dump_run(a), dump_run(second));
}

TEST(VisionPerception, TheExtendedPolicyClearsThePapersExampleTwoFromPixels) {
  // A ring of ten cans: group pushes carry them out in threes and fours,
  // cans pushed together leave the ring touching, and the detector must
  // still tell them apart; no ghost may block the robot.
  const scenario::Scenario ring = scenario::load_scenario("fig10");
  SimulateOptions options;
  options.perception = PerceptionKind::vision;
  options.executive = policy_config("extended");
  options.policy = "extended";
  const RunResult run = simulate(ring, options);
  ASSERT_EQ(run.outcome, RunOutcome::cleared) << run.reason << "\n" << summarize(run);
  EXPECT_EQ(run.pushes_unchecked, 0u);
}

TEST(VisionPerception, TouchingCansAreSeenAsTwo) {
  // A can touching the Kegelring's first can on its inner side: the second
  // can (another colour), or a ninth one (the palette's eight colours
  // round, the same colour).
  for (const bool same_colour : {false, true}) {
    scenario::Scenario scene = scenario::load_scenario("kegelring");
    const scenario::Object& first = scene.objects[0];
    const Vec2 inward = -first.position.normalized();
    scenario::Object partner = same_colour ? first : scene.objects[1];
    partner.id = same_colour ? "can9" : partner.id;
    partner.position = first.position + inward * (first.radius + partner.radius + 0.001);
    if (same_colour) {
      scene.objects.push_back(partner);
    } else {
      scene.objects[1] = partner;
    }
    sim::Simulator simulator(scene);
    const vision::PinholeCamera camera = framing_camera(scene);
    SimCamera frames(simulator, camera);
    VisionPerception perception(scene, frames, vision::Calibration::of(camera));
    const WorldView view = perception.observe();
    ASSERT_EQ(view.objects.size(), scene.objects.size()) << (same_colour ? "same colour" : "two colours");
    for (const Vec2& truth : {first.position, partner.position}) {
      double nearest = 1.0;
      for (const auto& seen : view.objects) nearest = std::min(nearest, (seen.position - truth).norm());
      EXPECT_LT(nearest, 0.005) << (same_colour ? "same colour" : "two colours");
    }
  }
}

}  // namespace
}  // namespace terraclean::perception
