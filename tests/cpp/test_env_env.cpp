// The C++ environment: layout, seeding, rewards and episode ends.

#include <gtest/gtest.h>

#include "scenario_fixtures.hpp"
#include "terraclean/env/env.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::env {
namespace {

using geometry::ConvexRegion;

ScenarioSource kegelring() { return {{scenario::load_scenario("kegelring")}, std::nullopt}; }

TEST(Env, LayoutHasNamesAndBoundsForEveryEntry) {
  Env env(kegelring(), {});
  const ObservationLayout& layout = env.layout();
  EXPECT_EQ(layout.size(), 6u + 16u * 5u + 4u);
  EXPECT_EQ(layout.low.size(), layout.size());
  EXPECT_EQ(layout.names.front(), "robot_x");
  const std::vector<float> observation = env.reset(0);
  ASSERT_EQ(observation.size(), layout.size());
  for (std::size_t i = 0; i < observation.size(); ++i) {
    EXPECT_GE(observation[i], layout.low[i]) << layout.names[i];
    EXPECT_LE(observation[i], layout.high[i]) << layout.names[i];
  }
}

TEST(Env, SameSeedAndActionsGiveTheSameObservations) {
  Env first(kegelring(), {});
  Env second(kegelring(), {});
  EXPECT_EQ(first.reset(3), second.reset(3));
  for (int k = 0; k < 300; ++k) {
    const double left = std::sin(0.1 * k);
    const double right = std::cos(0.07 * k);
    const StepResult a = first.step(left, right);
    const StepResult b = second.step(left, right);
    ASSERT_EQ(a.observation, b.observation) << "step " << k;
    ASSERT_EQ(a.reward, b.reward);
  }
}

TEST(Env, GeneratedEpisodesDependOnTheSeed) {
  scenario::GeneratorOptions options;
  options.objects = 4;
  Env env({{}, options}, {});
  const std::vector<float> a = env.reset(1);
  const std::vector<float> b = env.reset(2);
  EXPECT_NE(a, b);
  EXPECT_EQ(env.reset(1), a);
}

TEST(Env, PushingACanOutIsRewardedAndEndsTheEpisode) {
  // One can straight ahead of the robot, close to the line.
  const auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.1, 0.0, {{"can", 0.32, 0.0}});
  EnvConfig config;
  config.start_heading_jitter = 0.0;
  config.start_position_jitter = 0.0;
  Env env({{scenario}, std::nullopt}, config);
  env.reset(0);
  double total = 0.0;
  StepResult result;
  for (int k = 0; k < 100 && !result.terminated; ++k) {
    result = env.step(0.6, 0.6);
    total += result.reward;
  }
  EXPECT_TRUE(result.terminated);
  EXPECT_EQ(result.removed, 1u);
  EXPECT_GT(total, 10.0);  // +1 for the can, +10 when clear, minus a little time
}

TEST(Env, TheSeedJittersTheStartPose) {
  const auto scenario = scenario::load_scenario("kegelring");
  Env env({{scenario}, std::nullopt}, {});
  env.reset(1);
  const scenario::Pose first = env.simulator().robot().pose;
  env.reset(2);
  const scenario::Pose second = env.simulator().robot().pose;
  EXPECT_NE(first.heading, second.heading);
  for (const auto& pose : {first, second}) {
    EXPECT_LE((pose.position - scenario.robot.pose.position).norm(), 0.02 + 1e-12);
  }
  env.reset(1);
  EXPECT_EQ(env.simulator().robot().pose.heading, first.heading);

  EnvConfig still;
  still.start_heading_jitter = 0.0;
  still.start_position_jitter = 0.0;
  Env fixed({{scenario}, std::nullopt}, still);
  fixed.reset(5);
  // Box2D keeps poses in single precision.
  EXPECT_LT((fixed.simulator().robot().pose.position - scenario.robot.pose.position).norm(), 1e-6);
  EXPECT_NEAR(fixed.simulator().robot().pose.heading, scenario.robot.pose.heading, 1e-6);
}

TEST(Env, TimeLimitTruncates) {
  auto scenario = scenario::load_scenario("kegelring");
  scenario.time_limit = 1.0;
  Env env({{scenario}, std::nullopt}, {});
  env.reset(0);
  StepResult result;
  int steps = 0;
  while (!result.truncated && steps < 100) {
    result = env.step(0.0, 0.0);
    ++steps;
  }
  EXPECT_TRUE(result.truncated);
  EXPECT_EQ(steps, 10);
}

TEST(Env, BadSettingsAreNamed) {
  EXPECT_THROW(Env({}, {}), std::invalid_argument);
  EnvConfig config;
  config.control_period = 0.0;
  EXPECT_THROW(Env(kegelring(), config), std::invalid_argument);
  EnvConfig no_bins;
  no_bins.direction_bins = 0;
  EXPECT_THROW(Env(kegelring(), no_bins), std::invalid_argument);
  EnvConfig tiny_image;
  tiny_image.image_width = 8;
  EXPECT_THROW(Env(kegelring(), tiny_image), std::invalid_argument);
  EnvConfig negative_jitter;
  negative_jitter.start_position_jitter = -1.0;
  EXPECT_THROW(Env(kegelring(), negative_jitter), std::invalid_argument);
  Env env(kegelring(), {});
  EXPECT_THROW(env.step(0.0, 0.0), std::logic_error);
}

}  // namespace
}  // namespace terraclean::env
