// How long the extended planner takes (docs/planning.md, "Beyond the paper"):
//  - per decision, median and longest, on 20-object hard layouts (rings with
//    cans inside, clusters against the line), each decision planned from
//    the state the previous pushes left;
//  - per whole plan on the same layouts, with the outcome;
//  - a layout that no push or relocation can clear (the robot boxed in a
//    ring with no room), to the "impossible" answer;
//  - a 1000-object field (a 22 m square), with both Algorithm 3 and the
//    extended planner;
//  - per decision of the "ordered" policy's planner (the extended one with
//    a look-ahead of three pushes), on Kegelring-like clutter (6-9 cans in a
//    1 m ring) and on the same hard layouts.
//
//   build/.../bench/bench_extended_planner_timing [--layouts N]
//
// Wall-clock times on this machine: medians are robust, a longest time is
// what one noisy moment makes of it.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/generator.hpp"

namespace {

using namespace terraclean;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point began) {
  return std::chrono::duration<double, std::milli>(Clock::now() - began).count();
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto k = static_cast<std::size_t>(std::lround(p * static_cast<double>(values.size() - 1)));
  return values[k];
}

/// The 20-object hard families, on held-out seeds.
std::vector<scenario::GeneratorOptions> hard_families() {
  std::vector<scenario::GeneratorOptions> families;
  scenario::GeneratorOptions base;
  base.robot_gap = 0.02;
  {
    scenario::GeneratorOptions ring = base;  // 16 on a ring, 4 inside
    ring.layout = scenario::Layout::ring;
    ring.objects = 16;
    ring.inside = 4;
    ring.ring_gap = 0.5 * 2.0 * ring.robot.maneuver_radius;
    ring.territory_size = 0.85;
    families.push_back(ring);
  }
  {
    scenario::GeneratorOptions ring = base;  // 20 on a tight ring
    ring.layout = scenario::Layout::ring;
    ring.objects = 20;
    ring.ring_gap = 0.35 * 2.0 * ring.robot.maneuver_radius;
    ring.territory_size = 0.8;
    families.push_back(ring);
  }
  {
    scenario::GeneratorOptions clusters = base;  // two clusters of 10 against the line
    clusters.layout = scenario::Layout::cluster;
    clusters.clusters = 2;
    clusters.cluster_size = 10;
    clusters.gap_fraction = 0.3;
    clusters.against_line = true;
    clusters.territory_size = 0.85;
    families.push_back(clusters);
  }
  {
    scenario::GeneratorOptions cluster = base;  // one cluster of 20 in the open
    cluster.layout = scenario::Layout::cluster;
    cluster.clusters = 1;
    cluster.cluster_size = 20;
    cluster.gap_fraction = 0.4;
    cluster.territory_size = 0.85;
    families.push_back(cluster);
  }
  return families;
}

/// Decision times of a whole run of next_push() decisions, the world
/// carried forward under the kinematic model as plan_all() does.
std::vector<double> decision_times(const scenario::Scenario& scenario, planning::Planner& planner) {
  std::vector<scenario::Object> objects = scenario.objects;
  scenario::Robot robot = scenario.robot;
  std::vector<double> times;
  planner.begin_run();
  for (std::size_t step = 0; step < 4 * objects.size() + 4; ++step) {
    std::vector<scenario::Object> on;
    for (const auto& object : objects) {
      if (!scenario.territory.disc_outside(object.disc())) on.push_back(object);
    }
    if (on.empty()) break;
    const auto began = Clock::now();
    const planning::Decision decision = planner.next_push({scenario.territory, on}, robot);
    times.push_back(ms_since(began));
    if (!decision.push) break;
    const planning::Push& push = *decision.push;
    for (auto& object : objects) {
      const bool pushed = object.id == push.object;
      const bool carried = std::find(push.carried.begin(), push.carried.end(), object.id) != push.carried.end();
      if (pushed) object.position = push.object_final;
      if (carried) object.position = push.object_final + geometry::Vec2(1e3, 1e3);  // gone, far outside
    }
    robot.pose.position = push.robot_final;
    robot.pose.heading = push.direction;
  }
  return times;
}

scenario::Scenario boxed_in() {
  // The robot inside a ring of 12 cans with no room to turn behind any of them.
  scenario::Scenario scenario;
  scenario.name = "boxed-in";
  scenario.territory = geometry::ConvexRegion::circle({0.0, 0.0}, 0.5);
  scenario.robot.pose = {{0.0, 0.0}, 0.0};
  constexpr int kCans = 12;
  for (int k = 0; k < kCans; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / kCans;
    scenario::Object can;
    can.id = "c" + std::to_string(k + 1);
    can.position = {0.185 * std::cos(angle), 0.185 * std::sin(angle)};
    can.radius = 0.035;
    scenario.objects.push_back(can);
  }
  return scenario;
}

scenario::Scenario large_field() {
  scenario::GeneratorOptions options;
  options.seed = 1;
  options.objects = 1000;
  options.territory = scenario::TerritoryShape::square;
  options.territory_size = 22.0;
  return scenario::generate(options);
}

}  // namespace

int main(int argc, char** argv) {
  int layouts = 10;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--layouts") == 0) layouts = std::max(1, std::atoi(argv[i + 1]));
  }
  planning::PlannerConfig extended;
  extended.algorithm = planning::Algorithm::extended;

  std::vector<double> decisions;
  std::vector<double> plans;
  int cleared = 0;
  int total = 0;
  for (const scenario::GeneratorOptions& family : hard_families()) {
    for (int k = 0; k < layouts; ++k) {
      scenario::GeneratorOptions options = family;
      options.seed = 90000 + static_cast<std::uint64_t>(k);
      const scenario::Scenario layout = scenario::generate(options);
      planning::Planner planner(extended);
      const std::vector<double> times = decision_times(layout, planner);
      decisions.insert(decisions.end(), times.begin(), times.end());
      planning::Planner whole(extended);
      const auto began = Clock::now();
      const planning::Plan plan = whole.plan_all(layout);
      plans.push_back(ms_since(began));
      cleared += plan.outcome == planning::Outcome::cleared ? 1 : 0;
      ++total;
    }
  }
  std::printf("20-object hard layouts: %d, %d cleared by the plan (the rest have no push that meets the conditions)\n",
              total, cleared);
  std::printf("  decision: median %.2f ms, p90 %.2f ms, longest %.2f ms over %zu decisions\n",
              percentile(decisions, 0.5), percentile(decisions, 0.9), percentile(decisions, 1.0), decisions.size());
  std::printf("  whole plan: median %.1f ms, longest %.1f ms\n", percentile(plans, 0.5), percentile(plans, 1.0));

  {
    // The ordered policy's planner (behavior/policy.hpp): the extended one
    // with a look-ahead of three pushes.
    planning::PlannerConfig ordered = extended;
    ordered.extended.lookahead = 3;
    std::vector<double> clutter;
    for (int k = 0; k < 10 * layouts; ++k) {
      scenario::GeneratorOptions options;
      options.seed = 91000 + static_cast<std::uint64_t>(k);
      options.objects = 6 + static_cast<std::size_t>(k % 4);
      options.territory_size = 0.5;
      options.robot_gap = 0.02;
      planning::Planner planner(ordered);
      const std::vector<double> times = decision_times(scenario::generate(options), planner);
      clutter.insert(clutter.end(), times.begin(), times.end());
    }
    std::vector<double> hard;
    for (const scenario::GeneratorOptions& family : hard_families()) {
      for (int k = 0; k < layouts; ++k) {
        scenario::GeneratorOptions options = family;
        options.seed = 90000 + static_cast<std::uint64_t>(k);
        planning::Planner planner(ordered);
        const std::vector<double> times = decision_times(scenario::generate(options), planner);
        hard.insert(hard.end(), times.begin(), times.end());
      }
    }
    std::printf("ordered (look-ahead 3), Kegelring clutter: decision median %.2f ms, p90 %.2f ms, longest %.2f ms over %zu\n",
                percentile(clutter, 0.5), percentile(clutter, 0.9), percentile(clutter, 1.0), clutter.size());
    std::printf("ordered (look-ahead 3), 20-object hard: decision median %.2f ms, p90 %.2f ms, longest %.2f ms over %zu\n",
                percentile(hard, 0.5), percentile(hard, 0.9), percentile(hard, 1.0), hard.size());
  }
  {
    const scenario::Scenario boxed = boxed_in();
    planning::Planner planner(extended);
    const auto began = Clock::now();
    const planning::Plan plan = planner.plan_all(boxed);
    std::printf("boxed in (12 cans round the robot): %s in %.2f ms, %zu search states, bound %s\n",
                std::string(planning::to_string(plan.outcome)).c_str(), ms_since(began), plan.stats.search_nodes,
                plan.stats.bound ? plan.stats.bound->c_str() : "none (nothing is legal)");
  }
  {
    const scenario::Scenario field = large_field();
    for (const auto algorithm : {planning::Algorithm::primitive, planning::Algorithm::extended}) {
      planning::PlannerConfig config;
      config.algorithm = algorithm;
      std::vector<double> runs;
      planning::Plan plan;
      for (int repeat = 0; repeat < 3; ++repeat) {
        planning::Planner planner(config);
        const auto began = Clock::now();
        plan = planner.plan_all(field);
        runs.push_back(ms_since(began));
      }
      std::printf("1000 objects, 22 m square, %s: median %.0f ms of 3 (%s, %zu pushes, %zu decisions)\n",
                  std::string(planning::to_string(algorithm)).c_str(), percentile(runs, 0.5),
                  std::string(planning::to_string(plan.outcome)).c_str(), plan.pushes.size(), plan.stats.decisions);
    }
  }
  return 0;
}
