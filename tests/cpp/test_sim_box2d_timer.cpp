// Box2D's profiling timer is replaced by one that never reads the clock
// (cpp/sim/src/box2d_timer.cpp): a simulation must not pay for a profile
// that nothing reads.

#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <chrono>
#include <thread>

#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/sim/simulator.hpp"

namespace {

using terraclean::scenario::find_example;
using terraclean::scenario::parse_scenario;
using terraclean::sim::Simulator;

TEST(SimBox2dTimer, ReadsZeroHoweverLongItRuns) {
  // A simulator in this program, as in every program that simulates.
  Simulator sim(parse_scenario(find_example("kegelring")->json, "kegelring"));
  sim.step({0.1, 0.1});
  b2Timer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(timer.GetMilliseconds(), 0.0F);
  timer.Reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(timer.GetMilliseconds(), 0.0F);
}

TEST(SimBox2dTimer, WorldStillSimulatesWithAnEmptyProfile) {
  b2World world(b2Vec2(0.0F, 0.0F));
  b2BodyDef def;
  def.type = b2_dynamicBody;
  b2Body* body = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = 0.03F;
  body->CreateFixture(&circle, 1.0F);
  body->SetLinearVelocity(b2Vec2(1.0F, 0.0F));
  for (int k = 0; k < 60; ++k) {
    world.Step(1.0F / 60.0F, 8, 3);
  }
  EXPECT_NEAR(body->GetPosition().x, 1.0F, 1e-4F);  // one second at 1 m/s
  const b2Profile& profile = world.GetProfile();
  EXPECT_EQ(profile.step, 0.0F);
  EXPECT_EQ(profile.collide, 0.0F);
  EXPECT_EQ(profile.solve, 0.0F);
  EXPECT_EQ(profile.broadphase, 0.0F);
}

}  // namespace
