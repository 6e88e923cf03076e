// The executive through its two interfaces alone: worlds and robots that are
// not the simulator.

#include <gtest/gtest.h>

#include "scenario_fixtures.hpp"
#include "terraclean/behavior/executive.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::behavior {
namespace {

using sim_loop::SimDriver;
using sim_loop::SimPerception;
using sim_loop::simulate;

using geometry::ConvexRegion;

/// A world that never changes, and a robot that only counts its commands.
class FixedWorld final : public Perception, public RobotDriver {
 public:
  explicit FixedWorld(WorldView view) : view_(std::move(view)) {}
  WorldView observe() override { return view_; }
  void drive(const control::WheelSpeeds&) override {
    ++commands;
    view_.time += period();
  }
  double period() const override { return 0.05; }
  int commands = 0;

 private:
  WorldView view_;
};

TEST(ExecutiveInterfaces, EmptyWorldIsClearedWithoutMoving) {
  const auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.0, 0.0, {});
  FixedWorld world({0.0, scenario.robot.pose, {}, {}, 0.0});
  const RunResult run = Executive(scenario).run(world, world);
  EXPECT_EQ(run.outcome, RunOutcome::cleared);
  EXPECT_EQ(world.commands, 0);
}

TEST(ExecutiveInterfaces, ClosedRingIsImpossibleWithoutMoving) {
  const auto ring = scenario::load_scenario("fig10");
  FixedWorld world({0.0, ring.robot.pose, ring.objects, {}, 0.0});
  const RunResult run = Executive(ring).run(world, world);
  EXPECT_EQ(run.outcome, RunOutcome::impossible);
  EXPECT_EQ(world.commands, 0);
}

TEST(ExecutiveInterfaces, ARobotThatNeverMovesTimesOut) {
  auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), -0.2, 0.0, {{"can", 0.25, 0.1}});
  scenario.time_limit = 70.0;  // past two path time limits (30 s)
  FixedWorld world({0.0, scenario.robot.pose, scenario.objects, {}, 0.0});
  const RunResult run = Executive(scenario).run(world, world);
  EXPECT_EQ(run.outcome, RunOutcome::timeout);
  EXPECT_GE(run.replans, 1u) << "the path time limit should have made it plan again";
}

TEST(ExecutiveInterfaces, LongTimeOutsideFailsTheRun) {
  const auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), -0.2, 0.0, {{"can", 0.25, 0.1}});
  FixedWorld world({0.0, scenario.robot.pose, scenario.objects, {}, 6.0});
  const RunResult run = Executive(scenario).run(world, world);
  EXPECT_EQ(run.outcome, RunOutcome::failed);
  EXPECT_NE(run.reason.find("outside"), std::string::npos) << run.reason;
}

/// The simulator's view, with one object reported 5 cm away from where it is
/// once a second has passed: the executive must notice and plan again.
class NudgedView final : public Perception {
 public:
  explicit NudgedView(const sim::Simulator& simulator) : truth_(simulator) {}
  WorldView observe() override {
    WorldView view = truth_.observe();
    if (view.time > 1.0 && !view.objects.empty()) {
      view.objects[0].position.x() += 0.05;
    }
    return view;
  }

 private:
  SimPerception truth_;
};

TEST(ExecutiveInterfaces, MovedObjectsArePlannedAgain) {
  const auto scenario = scenario::load_scenario("kegelring");
  sim::Simulator simulator(scenario);
  NudgedView perception(simulator);
  SimDriver driver(simulator);
  const RunResult run = Executive(scenario).run(perception, driver, [](double time) { return time < 3.0; });
  EXPECT_GE(run.replans, 1u);
}

TEST(ExecutiveInterfaces, ProgressSayingStopEndsTheRunAsStoppedByOperator) {
  const auto scenario = scenario::load_scenario("kegelring");
  sim::Simulator simulator(scenario);
  SimPerception perception(simulator);
  SimDriver driver(simulator);
  const RunResult run = Executive(scenario).run(perception, driver, [](double time) { return time < 2.0; });
  EXPECT_EQ(run.outcome, RunOutcome::stopped_by_operator);
  EXPECT_EQ(to_string(run.outcome), "stopped_by_operator");
  EXPECT_GE(run.sim_time, 2.0);
  EXPECT_LT(run.sim_time, 2.1);
  EXPECT_LT(run.pushes_succeeded, scenario.objects.size());
}

}  // namespace
}  // namespace terraclean::behavior
