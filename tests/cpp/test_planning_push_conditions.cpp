// Conditions 1 and 2 of out, group and relocation pushes on hand-built
// layouts: a 0.5 m circle, the Kegelring robot (R_MR 0.11 m, footprint
// 0.15 m x 0.13 m, so a 0.0992 m body circle) and cans of radius 0.035 m.
// Pushes go along +x (minimal heading 0, rotation 0) unless said otherwise,
// so the corridor of a can at (0.2, 0) runs to (0.5, 0) with width 0.22 m,
// and its start place is (0.055, 0). Lengths in metres, angles in radians.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "eigen_near.hpp"
#include "scenario_fixtures.hpp"
#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/kinematic_push.hpp"
#include "terraclean/planning/planning_state.hpp"
#include "terraclean/planning/push_conditions.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;
using test::PlacedObject;

constexpr double kManeuver = 0.11;  // R_MR [m]
constexpr double kCan = 0.035;      // can radius [m]

/// A valid scenario on the 0.5 m circle with the default robot at `robot`
/// and round objects, and a planning state over it.
struct Layout {
  scenario::Scenario scenario;
  PlanningState state;

  explicit Layout(const std::vector<PlacedObject>& objects, const Vec2& robot = {-0.3, -0.2}) {
    scenario = test::make_scenario(ConvexRegion::circle({0.0, 0.0}, 0.5), robot.x(), robot.y(), {});
    for (const PlacedObject& placed : objects) {
      scenario::Object object;
      object.id = placed.id;
      object.position = {placed.x, placed.y};
      object.radius = placed.radius;
      scenario.objects.push_back(object);
    }
    scenario::require_valid(scenario, "layout");
    state.reset(scenario.territory, scenario.objects, scenario.robot, 0.01);
  }
};

TEST(PushConditions, TheKegelringRobotAsThePlannerSeesIt) {
  const Layout layout({{"a", 0.2, 0.0}});
  EXPECT_EQ(layout.state.maneuver_radius(), kManeuver);
  EXPECT_NEAR(layout.state.pusher().body_radius, std::hypot(0.075, 0.065), 1e-12);
  EXPECT_NEAR(layout.state.pusher().nose, 0.075, 1e-12);
}

TEST(PushConditions, ACanAheadInTheFrontBandIsCarried) {
  // "ahead" is 0.12 ahead and 0.03 to the side: within the band
  // (|0.03| <= R_MR - r = 0.075).
  Layout layout({{"pushed", 0.2, 0.0}, {"ahead", 0.32, 0.03}});
  OutCandidate candidate = examine_push(layout.state, 0, 0.0, 0.0, true);
  ASSERT_TRUE(candidate.feasible) << "failure " << to_string(candidate.failure);
  EXPECT_TRUE(candidate.clear);
  EXPECT_TRUE(candidate.blockers.empty());
  EXPECT_EQ(candidate.carried, std::vector<std::size_t>{1});
  const Push& push = candidate.push;
  EXPECT_EQ(push.kind, PushKind::group);
  EXPECT_EQ(push.object, "pushed");
  EXPECT_EQ(push.carried, std::vector<std::string>{"ahead"});
  EXPECT_NEAR(push.direction, 0.0, 1e-15);
  EXPECT_EIGEN_NEAR(push.start, Vec2(0.2 - kCan - kManeuver, 0.0), 1e-15);
  EXPECT_NEAR(push.corridor_length, 0.3, 1e-12);
  EXPECT_NEAR(push.corridor_width, 2 * kManeuver, 1e-15);
  // Both end fully outside under the kinematic model; the robot inside.
  const ConvexRegion& territory = layout.state.territory();
  EXPECT_TRUE(territory.disc_outside({push.object_final, kCan}));
  const Vec2 u(1.0, 0.0);
  const double travel = (push.object_final - layout.state.disc(0).center).dot(u);
  EXPECT_TRUE(territory.disc_outside({carried_final(layout.state.disc(0), layout.state.disc(1), u, travel), kCan}));
  EXPECT_TRUE(territory.contains_disc({push.robot_final, layout.state.pusher().body_radius}));
  // Carrying it out removes both.
  layout.state.apply(0, push);
  EXPECT_EQ(layout.state.alive_count(), 0u);
  EXPECT_EIGEN_NEAR(layout.state.position(), push.robot_final, 0.0);
}

TEST(PushConditions, WithoutGroupPushesTheCanAheadBlocks) {
  Layout layout({{"pushed", 0.2, 0.0}, {"ahead", 0.32, 0.03}});
  const OutCandidate candidate = examine_push(layout.state, 0, 0.0, 0.0, false);
  EXPECT_FALSE(candidate.clear);
  EXPECT_FALSE(candidate.feasible);
  EXPECT_EQ(candidate.failure, FailureReason::no_clear_corridor);
  EXPECT_EQ(candidate.blockers, std::vector<std::size_t>{1});
  EXPECT_TRUE(candidate.carried.empty());
}

TEST(PushConditions, ACanBesideTheBandBlocksTheCorridor) {
  // 0.09 to the side: in the corridor (half width 0.11 + r) but outside the
  // front band (0.075), so it is not carried.
  Layout layout({{"pushed", 0.2, 0.0}, {"beside", 0.33, 0.09}});
  const OutCandidate candidate = examine_push(layout.state, 0, 0.0, 0.0, true);
  EXPECT_FALSE(candidate.clear);
  EXPECT_FALSE(candidate.feasible);
  EXPECT_EQ(candidate.failure, FailureReason::no_clear_corridor);
  EXPECT_EQ(candidate.blockers, std::vector<std::size_t>{1});
  EXPECT_TRUE(candidate.carried.empty());
}

TEST(PushConditions, ACanOnTheStartPlacesManeuverAreaBlocksTheStart) {
  // (0, 0.12) is 0.132 from the start place (0.055, 0): inside F_MR plus r,
  // and behind the object, off its corridor.
  Layout layout({{"pushed", 0.2, 0.0}, {"behind", 0.0, 0.12}});
  const OutCandidate candidate = examine_push(layout.state, 0, 0.0, 0.0, true);
  EXPECT_FALSE(candidate.clear);
  EXPECT_EQ(candidate.failure, FailureReason::start_blocked);
  EXPECT_EQ(candidate.blockers, std::vector<std::size_t>{1});
  // The same can 0.15 from the start place no longer blocks.
  Layout apart({{"pushed", 0.2, 0.0}, {"behind", -0.05, 0.12}});
  EXPECT_TRUE(examine_push(apart.state, 0, 0.0, 0.0, true).feasible);
}

TEST(PushConditions, AStartPlaceOutsideCannotBeHelped) {
  // Pushed inwards from near the line: its start place lies beyond it.
  Layout layout({{"pushed", 0.3, 0.0}, {"other", -0.1, 0.2}});
  const OutCandidate candidate = examine_push(layout.state, 0, 0.0, std::numbers::pi, true, 2);
  EXPECT_FALSE(candidate.clear);
  EXPECT_EQ(candidate.failure, FailureReason::start_outside);
  EXPECT_EQ(candidate.blockers, std::vector<std::size_t>(kMaxBlockers + 1, 0)) << "moving others never helps";
}

TEST(PushConditions, BlockersRecordedUpToTheWantedNumberPlusOne) {
  // The can at (-0.2, 0) pushed along +x has a corridor to (0.5, 0); `count`
  // cans stand in it, alternately 0.09 left and right of the axis (outside
  // the front band, so never carried).
  const std::vector<PlacedObject> in_corridor{
      {"b0", -0.05, 0.09}, {"b1", 0.07, -0.09}, {"b2", 0.19, 0.09}, {"b3", 0.31, -0.09}};
  for (std::size_t count = 0; count <= in_corridor.size(); ++count) {
    std::vector<PlacedObject> objects{{"pushed", -0.2, 0.0}};
    objects.insert(objects.end(), in_corridor.begin(), in_corridor.begin() + static_cast<long>(count));
    Layout layout(objects, {0.0, -0.38});
    PlanningState& state = layout.state;
    for (std::size_t wanted = 0; wanted <= 3; ++wanted) {
      for (const bool group : {false, true}) {
        const OutCandidate candidate = examine_out(state, 0, 0.0, 0.0, group, wanted);
        const std::string what = std::to_string(count) + " in the way, " + std::to_string(wanted) + " wanted";
        if (count == 0) {
          EXPECT_TRUE(candidate.clear) << what;
          continue;
        }
        EXPECT_FALSE(candidate.clear) << what;
        EXPECT_EQ(candidate.failure, FailureReason::no_clear_corridor) << what;
        EXPECT_EQ(candidate.blockers.size(), std::min(count, wanted + 1)) << what;
        std::vector<std::size_t> unique = candidate.blockers;
        std::sort(unique.begin(), unique.end());
        EXPECT_EQ(std::unique(unique.begin(), unique.end()), unique.end()) << what << ": named twice";
        for (const std::size_t j : candidate.blockers) {
          EXPECT_GE(j, 1u) << what;
          EXPECT_LE(j, count) << what;
        }
      }
    }
  }
}

TEST(PushConditions, BlockersOfTheStartComeFirst) {
  // One can on F_MR and two in the corridor, two wanted: all three named
  // (two plus one more), and the corridor makes it no_clear_corridor.
  Layout layout({{"pushed", 0.2, 0.0}, {"behind", 0.0, 0.12}, {"c1", 0.33, 0.09}, {"c2", 0.45, -0.09}});
  const OutCandidate candidate = examine_out(layout.state, 0, 0.0, 0.0, true, 2);
  EXPECT_FALSE(candidate.clear);
  EXPECT_EQ(candidate.failure, FailureReason::no_clear_corridor);
  ASSERT_EQ(candidate.blockers.size(), 3u);
  EXPECT_EQ(candidate.blockers.front(), 1u);
  std::vector<std::size_t> sorted = candidate.blockers;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::size_t>{1, 2, 3}));
  // Only one wanted: the start's blocker and one more.
  EXPECT_EQ(examine_out(layout.state, 0, 0.0, 0.0, true, 1).blockers.size(), 2u);
}

TEST(PushConditions, ARelocationOntoAnotherObjectIsRefusedForEveryLongerDistance) {
  // "other" at (0.16, 0): relocating "moved" from (-0.1, 0) by 0.2 puts it at
  // (0.1, 0), 0.06 from "other" (< 2 r) though its corridor, ending at
  // x = 0.1, stays 0.06 - r clear of it.
  Layout layout({{"moved", -0.1, 0.0}, {"other", 0.16, 0.0}});
  bool farther_fails = false;
  EXPECT_FALSE(examine_relocation(layout.state, 0, 0.0, 0.0, 0.2, farther_fails));
  EXPECT_TRUE(farther_fails);
  // Shorter, it fits.
  const auto push = examine_relocation(layout.state, 0, 0.0, 0.0, 0.1, farther_fails);
  ASSERT_TRUE(push);
  EXPECT_FALSE(farther_fails);
}

TEST(PushConditions, AValidRelocationEndsWhereTheModelSays) {
  Layout layout({{"moved", -0.1, 0.0}, {"other", 0.1, 0.3}});
  for (const double rotation : {0.0, 0.7, -1.2, 2.5}) {
    const double distance = 0.12;
    bool farther_fails = true;
    const auto push = examine_relocation(layout.state, 0, 0.0, rotation, distance, farther_fails);
    ASSERT_TRUE(push) << "rotation " << rotation;
    EXPECT_FALSE(farther_fails);
    const Vec2 c = layout.state.disc(0).center;
    const Vec2 u = geometry::unit_vector(rotation);
    EXPECT_EQ(push->kind, PushKind::relocate);
    EXPECT_EQ(push->object, "moved");
    EXPECT_NEAR(push->direction, rotation, 1e-15);
    EXPECT_NEAR(push->rotation, rotation, 1e-15);
    EXPECT_NEAR(push->distance, distance, 1e-15);
    EXPECT_EIGEN_NEAR(push->start, c - u * (kCan + kManeuver), 1e-15);
    EXPECT_EIGEN_NEAR(push->object_final, c + u * distance, 1e-15);
    EXPECT_EIGEN_NEAR(push->robot_final, push->object_final - u * (kCan + kManeuver), 1e-15);
    const ConvexRegion& territory = layout.state.territory();
    EXPECT_TRUE(territory.contains_disc({push->robot_final, kManeuver})) << "F_MR at robot_final inside";
    EXPECT_TRUE(territory.contains_disc({push->object_final, kCan}));
    EXPECT_GE((push->robot_final - layout.state.disc(1).center).norm(), kManeuver + kCan);
  }
  // Moving it applies the relocation: the object is at object_final.
  bool farther_fails = false;
  const auto push = examine_relocation(layout.state, 0, 0.0, 0.0, 0.12, farther_fails);
  ASSERT_TRUE(push);
  layout.state.apply(0, *push);
  EXPECT_TRUE(layout.state.alive(0));
  EXPECT_EIGEN_NEAR(layout.state.disc(0).center, push->object_final, 0.0);
  EXPECT_EQ(layout.state.index().disc_meets({push->object_final, 0.01}), std::optional<std::size_t>(0));
}

TEST(PushConditions, ARelocationOutOfTheTerritoryIsRefused) {
  Layout layout({{"moved", 0.2, 0.0}});
  bool farther_fails = false;
  EXPECT_FALSE(examine_relocation(layout.state, 0, 0.0, 0.0, 0.28, farther_fails)) << "0.48 + r > 0.5";
  EXPECT_TRUE(farther_fails);
  EXPECT_TRUE(examine_relocation(layout.state, 0, 0.0, 0.0, 0.2, farther_fails));
}

/// True if an object of `state` other than `i` meets `disc`.
bool meets_other(const PlanningState& state, std::size_t i, const geometry::Disc& disc) {
  for (std::size_t j = 0; j < state.size(); ++j) {
    if (j != i && state.alive(j) && (state.disc(j).center - disc.center).norm() < state.disc(j).radius + disc.radius) {
      return true;
    }
  }
  return false;
}

TEST(PushConditions, RelocationsAgreeWithTheirConditionsAndFartherFailsHolds) {
  // A crowded layout: every heading and distance the relocation returns
  // meets the conditions, tested object by object here, and once
  // farther_fails is set no longer distance along that heading works.
  Layout layout({{"m", 0.0, 0.0},
                 {"a", 0.2, 0.1},
                 {"b", -0.15, 0.25},
                 {"c", -0.1, -0.25},
                 {"d", 0.1, -0.3},
                 {"e", 0.35, -0.1}});
  const ConvexRegion& territory = layout.state.territory();
  const Vec2 c = layout.state.disc(0).center;
  int valid = 0;
  int stopped = 0;
  for (int k = 0; k < 72; ++k) {
    const double rotation = wrap_angle(2.0 * std::numbers::pi * k / 72.0);
    const Vec2 u = geometry::unit_vector(rotation);
    bool failed_for_good = false;
    for (double distance = 0.01; distance < 0.9; distance += 0.01) {
      bool farther_fails = false;
      const auto push = examine_relocation(layout.state, 0, 0.0, rotation, distance, farther_fails);
      if (failed_for_good) {
        EXPECT_FALSE(push) << "rotation " << rotation << ", distance " << distance
                           << ": a shorter distance said farther fails";
      }
      if (push) {
        ++valid;
        EXPECT_EIGEN_NEAR(push->object_final, c + u * distance, 1e-15);
        EXPECT_TRUE(territory.contains_disc({push->object_final, kCan}));
        EXPECT_FALSE(meets_other(layout.state, 0, {push->object_final, kCan}));
        EXPECT_TRUE(territory.contains_disc({push->start, kManeuver}));
        EXPECT_FALSE(meets_other(layout.state, 0, {push->start, kManeuver}));
        EXPECT_TRUE(territory.contains_disc({push->robot_final, kManeuver}));
        EXPECT_FALSE(meets_other(layout.state, 0, {push->robot_final, kManeuver}));
        const auto corridor = geometry::OrientedRect::from_axis(c, push->object_final, 2 * kManeuver);
        for (std::size_t j = 1; j < layout.state.size(); ++j) {
          EXPECT_FALSE(corridor.intersects(layout.state.disc(j))) << "corridor meets " << layout.state.id(j);
        }
      }
      if (farther_fails && !failed_for_good) {
        ++stopped;
        failed_for_good = true;
      }
    }
  }
  EXPECT_GT(valid, 50);
  EXPECT_GT(stopped, 36);
}

}  // namespace
}  // namespace terraclean::planning
