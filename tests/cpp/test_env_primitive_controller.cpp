// The primitive model driving the velocity-mode environment step by step.

#include <gtest/gtest.h>

#include "terraclean/env/primitive_controller.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::env {
namespace {

/// Steps `env` (already reset) with `controller` until the episode ends.
StepResult run_episode(Env& env, PrimitiveController& controller) {
  controller.reset(env);
  StepResult result;
  while (!result.terminated && !result.truncated) {
    const auto action = controller.act(env);
    result = env.step(action[0], action[1]);
  }
  return result;
}

TEST(PrimitiveController, ClearsKegelringWithinTheTimeLimitForNearlyEverySeed) {
  Env env({{scenario::load_scenario("kegelring")}, std::nullopt}, {});
  PrimitiveController controller;
  int cleared = 0;
  std::string failures;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    env.reset(seed);
    const StepResult result = run_episode(env, controller);
    if (result.terminated) {
      ++cleared;
    } else {
      failures += " seed " + std::to_string(seed) + ": " + std::to_string(result.removed) + " removed, " +
                  std::string(behavior::to_string(controller.result().outcome)) + " " + controller.result().reason + ";";
    }
  }
  RecordProperty("cleared_of_20", cleared);
  EXPECT_GE(cleared, 19) << failures;
}

TEST(PrimitiveController, TheNaiveStrategyDrivesStraightAtTheNearestObject) {
  // One can: the naive baseline clears it like the model does.
  const auto scenario = scenario::load_scenario("fig7");
  Env env({{scenario}, std::nullopt}, {});
  behavior::ExecutiveConfig naive;
  naive.strategy = behavior::Strategy::naive;
  PrimitiveController controller(naive);
  int removed = 0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    env.reset(seed);
    removed += static_cast<int>(run_episode(env, controller).removed);
  }
  RecordProperty("fig7_naive_removed_of_" + std::to_string(3 * scenario.objects.size()), removed);
  EXPECT_GT(removed, 0);
  EXPECT_GT(controller.result().pushes_attempted, 0u);
}

TEST(PrimitiveController, SameSeedSameActions) {
  Env first({{scenario::load_scenario("kegelring")}, std::nullopt}, {});
  Env second({{scenario::load_scenario("kegelring")}, std::nullopt}, {});
  PrimitiveController a;
  PrimitiveController b;
  first.reset(4);
  second.reset(4);
  a.reset(first);
  b.reset(second);
  for (int k = 0; k < 200; ++k) {
    const auto action = a.act(first);
    ASSERT_EQ(action, b.act(second)) << "step " << k;
    ASSERT_EQ(first.step(action[0], action[1]).observation, second.step(action[0], action[1]).observation);
  }
}

TEST(PrimitiveController, NeedsReset) {
  Env env({{scenario::load_scenario("kegelring")}, std::nullopt}, {});
  env.reset(0);
  PrimitiveController controller;
  EXPECT_THROW(controller.act(env), std::logic_error);
}

}  // namespace
}  // namespace terraclean::env
