// Planner::first_of on candidate sets of every kind (planner.hpp), as the
// extended macro env asks for them: each push it gives, replayed alone by the
// independent checker; the quickest out push no slower than any other of its
// set; a relocation's distance checked.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "planning_fixtures.hpp"
#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/push_time.hpp"
#include "terraclean/scenario/generator.hpp"

namespace terraclean::planning {
namespace {

PlannerConfig extended() {
  PlannerConfig config;
  config.algorithm = Algorithm::extended;
  return config;
}

/// Kegelring clutter, rings and tight clusters: layouts with out, group and
/// relocation pushes.
std::vector<scenario::Scenario> layouts() {
  std::vector<scenario::Scenario> result;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    scenario::GeneratorOptions clutter;
    clutter.seed = seed;
    clutter.objects = 6 + static_cast<int>(seed);
    clutter.robot_gap = 0.02;
    result.push_back(scenario::generate(clutter));

    scenario::GeneratorOptions ring;
    ring.seed = seed;
    ring.layout = scenario::Layout::ring;
    ring.objects = 9 + static_cast<int>(seed);
    ring.ring_gap = 0.5 * 2.0 * ring.robot.maneuver_radius;
    ring.territory_size = 0.6;
    ring.robot_gap = 0.02;
    result.push_back(scenario::generate(ring));

    scenario::GeneratorOptions cluster;
    cluster.seed = seed;
    cluster.layout = scenario::Layout::cluster;
    cluster.clusters = 2;
    cluster.cluster_size = 4;
    cluster.gap_fraction = 0.3;
    cluster.against_line = seed % 2 == 0;
    cluster.territory_size = 0.6;
    cluster.robot_gap = 0.02;
    result.push_back(scenario::generate(cluster));
  }
  return result;
}

/// `push` as the only push of a plan from `scenario`: as if planning had
/// stopped after it, the objects it leaves on the territory not examined.
Plan one_push_plan(const scenario::Scenario& scenario, const Push& push) {
  Plan plan;
  plan.algorithm = Algorithm::extended;
  plan.pushes = {push};
  std::set<std::string> removed;
  if (push.kind != PushKind::relocate) {
    removed.insert(push.object);
    removed.insert(push.carried.begin(), push.carried.end());
  }
  for (const scenario::Object& object : scenario.objects) {
    if (!removed.contains(object.id)) {
      plan.remaining.push_back({object.id, FailureReason::not_examined});
    }
  }
  plan.outcome = plan.remaining.empty() ? Outcome::cleared : Outcome::cancelled;
  return plan;
}

TEST(PlannerCandidates, EveryPushOfEveryKindPassesTheChecker) {
  const PlannerConfig config = extended();
  const std::vector<double> out_rotations = rotation_order(config.angle_step);
  const std::vector<double> relocation_rotations =
      rotation_order(2.0 * std::numbers::pi / static_cast<double>(config.extended.relocation_headings));
  std::size_t outs = 0;
  std::size_t groups = 0;
  std::size_t relocations = 0;
  for (const scenario::Scenario& scenario : layouts()) {
    const World world{scenario.territory, scenario.objects};
    std::vector<CandidateSet> sets;
    for (std::size_t i = 0; i < scenario.objects.size(); ++i) {
      sets.push_back({i, out_rotations, CandidateKind::out});
      for (const double multiple : config.extended.relocation_distances) {
        sets.push_back({i, relocation_rotations, CandidateKind::relocate, multiple * scenario.robot.maneuver_radius});
      }
    }
    Planner planner(config);
    for (const bool quickest : {false, true}) {
      const auto results = planner.first_of(world, scenario.robot, sets, {.paths = true, .quickest = quickest});
      ASSERT_EQ(results.size(), sets.size());
      for (std::size_t k = 0; k < results.size(); ++k) {
        if (!results[k].push) {
          continue;
        }
        const Push& push = *results[k].push;
        EXPECT_EQ(push.object, scenario.objects[sets[k].object_index].id);
        EXPECT_EQ(test::plan_violations(scenario, one_push_plan(scenario, push)), "")
            << scenario.name << " set " << k << " (" << to_string(push.kind) << ")";
        outs += push.kind == PushKind::out ? 1 : 0;
        groups += push.kind == PushKind::group ? 1 : 0;
        relocations += push.kind == PushKind::relocate ? 1 : 0;
        if (sets[k].kind == CandidateKind::relocate) {
          EXPECT_EQ(push.kind, PushKind::relocate);
          EXPECT_NEAR(push.distance, sets[k].distance, 1e-12);
        } else {
          EXPECT_NE(push.kind, PushKind::relocate);
        }
      }
    }
  }
  RecordProperty("outs", static_cast<int>(outs));
  RecordProperty("groups", static_cast<int>(groups));
  RecordProperty("relocations", static_cast<int>(relocations));
  EXPECT_GT(outs, 20u);
  EXPECT_GT(groups, 0u);
  EXPECT_GT(relocations, 20u);
}

/// The estimate the quickest out push is chosen by, written out here.
double estimated_time(const PlannerConfig& config, const scenario::Scenario& scenario, const Push& push,
                      double radius) {
  const PushTimeModel& model = config.extended.time;
  const scenario::Pose& pose = scenario.robot.pose;
  return straight_drive_time(model, pose.heading, pose.position, push.start, push.direction) +
         push_time(model, push, radius, 0.5 * scenario.robot.footprint.length) -
         config.extended.carried_credit * static_cast<double>(push.carried.size());
}

TEST(PlannerCandidates, TheQuickestOutPushIsNoSlowerThanAnyOtherOfItsSet) {
  const PlannerConfig config = extended();
  const std::vector<double> rotations = rotation_order(config.angle_step);
  std::size_t compared = 0;
  std::size_t faster = 0;
  for (const scenario::Scenario& scenario : layouts()) {
    const World world{scenario.territory, scenario.objects};
    Planner planner(config);
    for (std::size_t i = 0; i < scenario.objects.size(); ++i) {
      const CandidateSet whole{i, rotations, CandidateKind::out};
      const auto quickest = planner.first_of(world, scenario.robot, {&whole, 1}, {.paths = true, .quickest = true});
      const auto first = planner.first_of(world, scenario.robot, {&whole, 1}, {.paths = true});
      ASSERT_EQ(quickest[0].push.has_value(), first[0].push.has_value()) << scenario.name << " object " << i;
      if (!quickest[0].push) {
        continue;
      }
      const double radius = scenario.objects[i].radius;
      const double best = estimated_time(config, scenario, *quickest[0].push, radius);
      for (const double rotation : rotations) {
        const CandidateSet one{i, {&rotation, 1}, CandidateKind::out};
        const auto result = planner.first_of(world, scenario.robot, {&one, 1}, {.paths = true});
        if (result[0].push) {
          EXPECT_LE(best, estimated_time(config, scenario, *result[0].push, radius) + 1e-9)
              << scenario.name << " object " << i << " rotation " << rotation;
          ++compared;
        }
      }
      faster += best < estimated_time(config, scenario, *first[0].push, radius) - 1e-9 ? 1 : 0;
    }
  }
  RecordProperty("compared", static_cast<int>(compared));
  RecordProperty("faster_than_the_first", static_cast<int>(faster));
  EXPECT_GT(compared, 50u);
  EXPECT_GT(faster, 0u) << "the quickest push should sometimes differ from the rotating search's first";
}

TEST(PlannerCandidates, ARelocationNeedsAPositiveDistance) {
  const scenario::Scenario scenario = scenario::load_scenario("kegelring");
  const World world{scenario.territory, scenario.objects};
  const std::vector<double> rotations{0.0};
  Planner planner(extended());
  for (const double distance : {0.0, -0.1, std::nan("")}) {
    const CandidateSet set{0, rotations, CandidateKind::relocate, distance};
    EXPECT_THROW(planner.first_of(world, scenario.robot, {&set, 1}), std::invalid_argument) << distance;
  }
}

}  // namespace
}  // namespace terraclean::planning
