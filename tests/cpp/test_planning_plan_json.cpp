// The plan file format: enum names, bit-exact round trips, canonical bytes of
// version 2, version 1 still read, every reading problem named by its JSON
// path, malformed text with line and column, and atomic saving.

#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "terraclean/planning/plan_json.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/problem.hpp"

namespace terraclean::planning {
namespace {

using Json = nlohmann::ordered_json;
using scenario::Problem;
using scenario::ScenarioError;

/// Same double to the bit: tells -0.0 from 0.0 and compares NaN payloads.
::testing::AssertionResult same_bits(double a, double b) {
  if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::hexfloat << a << " != " << b;
}

void expect_same_point(const Vec2& a, const Vec2& b) {
  EXPECT_TRUE(same_bits(a.x(), b.x()));
  EXPECT_TRUE(same_bits(a.y(), b.y()));
}

void expect_same_plan(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.algorithm, b.algorithm);
  EXPECT_EQ(a.outcome, b.outcome);
  ASSERT_EQ(a.pushes.size(), b.pushes.size());
  for (std::size_t i = 0; i < a.pushes.size(); ++i) {
    SCOPED_TRACE("push " + std::to_string(i));
    const Push& p = a.pushes[i];
    const Push& q = b.pushes[i];
    EXPECT_EQ(p.object, q.object);
    EXPECT_EQ(p.kind, q.kind);
    EXPECT_EQ(p.carried, q.carried);
    EXPECT_TRUE(same_bits(p.distance, q.distance));
    EXPECT_TRUE(same_bits(p.direction, q.direction));
    EXPECT_TRUE(same_bits(p.rotation, q.rotation));
    expect_same_point(p.start, q.start);
    EXPECT_TRUE(same_bits(p.corridor_length, q.corridor_length));
    EXPECT_TRUE(same_bits(p.corridor_width, q.corridor_width));
    ASSERT_EQ(p.path.size(), q.path.size());
    for (std::size_t k = 0; k < p.path.size(); ++k) expect_same_point(p.path[k], q.path[k]);
    expect_same_point(p.object_final, q.object_final);
    expect_same_point(p.robot_final, q.robot_final);
  }
  ASSERT_EQ(a.remaining.size(), b.remaining.size());
  for (std::size_t i = 0; i < a.remaining.size(); ++i) {
    EXPECT_EQ(a.remaining[i].object, b.remaining[i].object);
    EXPECT_EQ(a.remaining[i].reason, b.remaining[i].reason);
  }
  EXPECT_TRUE(same_bits(a.stats.planning_ms, b.stats.planning_ms));
  EXPECT_EQ(a.stats.astar_expansions, b.stats.astar_expansions);
  EXPECT_EQ(a.stats.decisions, b.stats.decisions);
  EXPECT_EQ(a.stats.candidates, b.stats.candidates);
  EXPECT_EQ(a.stats.relocations, b.stats.relocations);
  EXPECT_EQ(a.stats.search_nodes, b.stats.search_nodes);
  EXPECT_EQ(a.stats.bound, b.stats.bound);
}

/// A plan whose numbers have no short decimal form, with every enum used.
Plan awkward_plan() {
  Plan plan;
  plan.algorithm = Algorithm::extended;
  plan.outcome = Outcome::impossible;
  Push first;
  first.object = "can/1~x";  // needs JSON pointer escaping, were it a key
  first.direction = std::numbers::pi;
  first.rotation = -0.0;
  first.start = {0.1 + 0.2, 1.0 / 3.0};
  first.corridor_length = 0.4 - 1e-17;
  first.corridor_width = 0.22;
  first.path = {{-0.3, -0.25}, {std::numeric_limits<double>::denorm_min(), -1e-300}, {0.1 + 0.2, 1.0 / 3.0}};
  first.object_final = {std::numeric_limits<double>::max(), -std::numeric_limits<double>::min()};
  first.robot_final = {std::nextafter(0.5, 1.0), -std::numbers::pi / 7.0};
  first.kind = PushKind::group;
  first.carried = {"ahead", "ünïcode-2"};
  Push second;
  second.object = "ünïcode";
  second.kind = PushKind::relocate;
  second.distance = 0.1 + 0.2;
  second.direction = -std::numbers::pi / 2.0;
  second.rotation = 2.0 / 3.0;
  second.start = {1e-7, 123456789.125};
  second.corridor_length = 0.0;
  second.corridor_width = 0.07;
  second.path = {};  // the robot is already there
  second.object_final = {0.0, -0.6};
  second.robot_final = {0.0, -0.4};
  plan.pushes = {first, second};
  plan.remaining = {{"a", FailureReason::no_clear_corridor},
                    {"b", FailureReason::start_outside},
                    {"c", FailureReason::start_blocked},
                    {"d", FailureReason::no_path}};
  plan.stats = {.planning_ms = 0.1 * 3.0,
                .astar_expansions = std::numeric_limits<std::size_t>::max(),
                .decisions = 5,
                .candidates = 0,
                .relocations = 1,
                .search_nodes = 77,
                .bound = "nodes"};
  return plan;
}

/// A small valid version-2 plan document: an out push, a group push, a
/// relocation and one object left.
Json valid_plan_json_v2() {
  return Json::parse(R"({
    "format": "terraclean-plan", "version": 2, "algorithm": "extended", "outcome": "impossible",
    "pushes": [
      {"object": "a", "kind": "out", "direction": 0.0, "rotation": 0.0, "start": [0.1, 0.0],
       "corridor": {"length": 0.3, "width": 0.22}, "path": [[0.0, 0.0], [0.1, 0.0]],
       "object_final": [0.54, 0.0], "robot_final": [0.39, 0.0]},
      {"object": "b", "kind": "group", "direction": 1.5, "rotation": 0.1, "start": [0.0, 0.1],
       "corridor": {"length": 0.3, "width": 0.22}, "path": [[0.39, 0.0], [0.0, 0.1]],
       "object_final": [0.0, 0.54], "robot_final": [0.0, 0.39], "carried": ["e", "f"]},
      {"object": "c", "kind": "relocate", "direction": 3.0, "rotation": -0.2, "start": [-0.1, 0.0],
       "corridor": {"length": 0.2, "width": 0.22}, "path": [[0.0, 0.39], [-0.1, 0.0]],
       "object_final": [-0.4, 0.0], "robot_final": [-0.25, 0.0], "distance": 0.2}
    ],
    "remaining": [{"object": "d", "reason": "start_blocked"}],
    "stats": {"planning_ms": 1.5, "astar_expansions": 1800, "decisions": 4, "candidates": 40,
              "relocations": 1, "search_nodes": 12, "bound": "depth"}
  })");
}

/// A small valid version-1 plan document with three pushes and one object left.
Json valid_plan_json() {
  return Json::parse(R"({
    "format": "terraclean-plan", "version": 1, "algorithm": "primitive", "outcome": "impossible",
    "pushes": [
      {"object": "a", "direction": 0.0, "rotation": 0.0, "start": [0.1, 0.0], "corridor": {"length": 0.3, "width": 0.22},
       "path": [[0.0, 0.0], [0.1, 0.0]], "object_final": [0.54, 0.0], "robot_final": [0.39, 0.0]},
      {"object": "b", "direction": 1.5, "rotation": 0.1, "start": [0.0, 0.1], "corridor": {"length": 0.3, "width": 0.22},
       "path": [[0.39, 0.0], [0.0, 0.1]], "object_final": [0.0, 0.54], "robot_final": [0.0, 0.39]},
      {"object": "c", "direction": 3.0, "rotation": -0.2, "start": [-0.1, 0.0], "corridor": {"length": 0.3, "width": 0.22},
       "path": [[0.0, 0.39], [-0.1, 0.0]], "object_final": [-0.54, 0.0], "robot_final": [-0.39, 0.0]}
    ],
    "remaining": [{"object": "d", "reason": "start_blocked"}],
    "stats": {"planning_ms": 1.5, "astar_expansions": 1800, "decisions": 4, "candidates": 40}
  })");
}

std::vector<Problem> problems_of(const Json& document) {
  try {
    plan_from_json(document, "plan.json");
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.source(), "plan.json");
    return error.problems();
  }
  ADD_FAILURE() << "expected ScenarioError for: " << document.dump();
  return {};
}

/// The one problem of `document`, as "path: rule, got value".
std::string only_problem(const Json& document) {
  const std::vector<Problem> problems = problems_of(document);
  EXPECT_EQ(problems.size(), 1u);
  std::string messages;
  for (const Problem& problem : problems) messages += (messages.empty() ? "" : " | ") + problem.message();
  return messages;
}

std::string only_text_problem(std::string_view text) {
  try {
    parse_plan(text, "bad.json");
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.problems().size(), 1u) << error.what();
    return error.problems().front().message();
  }
  ADD_FAILURE() << "expected ScenarioError for: " << text;
  return {};
}

/// A fresh, empty folder under the system's temporary folder, removed at the
/// end of the test.
class TempFolder {
 public:
  TempFolder() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("terraclean-plan-json-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::size_t entries() const {
    return static_cast<std::size_t>(
        std::distance(std::filesystem::directory_iterator(path_), std::filesystem::directory_iterator()));
  }

 private:
  std::filesystem::path path_;
};

// ------------------------------------------------------------------ names --

TEST(PlanEnums, NamesAreTheFileNamesAndReadBack) {
  EXPECT_EQ(to_string(Algorithm::single_object), "single_object");
  EXPECT_EQ(to_string(Algorithm::minimal), "minimal");
  EXPECT_EQ(to_string(Algorithm::primitive), "primitive");
  EXPECT_EQ(to_string(Algorithm::extended), "extended");
  EXPECT_EQ(to_string(PushKind::out), "out");
  EXPECT_EQ(to_string(PushKind::group), "group");
  EXPECT_EQ(to_string(PushKind::relocate), "relocate");
  EXPECT_EQ(to_string(Outcome::cleared), "cleared");
  EXPECT_EQ(to_string(Outcome::impossible), "impossible");
  EXPECT_EQ(to_string(Outcome::cancelled), "cancelled");
  EXPECT_EQ(to_string(FailureReason::no_clear_corridor), "no_clear_corridor");
  EXPECT_EQ(to_string(FailureReason::start_outside), "start_outside");
  EXPECT_EQ(to_string(FailureReason::start_blocked), "start_blocked");
  EXPECT_EQ(to_string(FailureReason::no_path), "no_path");

  for (const Algorithm a : {Algorithm::single_object, Algorithm::minimal, Algorithm::primitive, Algorithm::extended}) {
    EXPECT_EQ(algorithm_from_string(to_string(a)), a);
  }
  for (const PushKind k : {PushKind::out, PushKind::group, PushKind::relocate}) {
    EXPECT_EQ(push_kind_from_string(to_string(k)), k);
  }
  for (const Outcome o : {Outcome::cleared, Outcome::impossible, Outcome::cancelled}) {
    EXPECT_EQ(outcome_from_string(to_string(o)), o);
  }
  for (const FailureReason r : {FailureReason::no_clear_corridor, FailureReason::start_outside,
                                FailureReason::start_blocked, FailureReason::no_path, FailureReason::not_examined}) {
    EXPECT_EQ(failure_reason_from_string(to_string(r)), r);
  }
}

TEST(PlanEnums, UnknownNamesAndValues) {
  EXPECT_EQ(algorithm_from_string("Primitive"), std::nullopt);  // names are case-sensitive
  EXPECT_EQ(algorithm_from_string("3"), std::nullopt);
  EXPECT_EQ(outcome_from_string(""), std::nullopt);
  EXPECT_EQ(failure_reason_from_string("no clear corridor"), std::nullopt);
  EXPECT_EQ(push_kind_from_string("Out"), std::nullopt);
  EXPECT_EQ(to_string(static_cast<Outcome>(42)), "unknown");
}

// ------------------------------------------------------------- round trip --

TEST(PlanJson, RoundTripIsExactToTheBit) {
  const Plan original = awkward_plan();
  expect_same_plan(plan_from_json(plan_to_json(original), "memory"), original);
  const std::string text = dump_plan(original);
  expect_same_plan(parse_plan(text), original);
  EXPECT_EQ(dump_plan(parse_plan(text)), text);
}

TEST(PlanJson, DefaultAndCancelledPlansRoundTrip) {
  expect_same_plan(parse_plan(dump_plan(Plan{})), Plan{});
  Plan cancelled;
  cancelled.outcome = Outcome::cancelled;
  cancelled.algorithm = Algorithm::single_object;
  cancelled.pushes.push_back(Push{});
  expect_same_plan(parse_plan(dump_plan(cancelled)), cancelled);
}

TEST(PlanJson, KeysInTheDocumentedOrder) {
  const Json json = plan_to_json(awkward_plan());
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"format", "version", "algorithm", "outcome", "pushes", "remaining",
                                            "stats"}));
  keys.clear();
  for (const auto& [key, value] : json["pushes"][0].items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"object", "kind", "direction", "rotation", "start", "corridor", "path",
                                            "object_final", "robot_final", "carried"}));
  keys.clear();
  for (const auto& [key, value] : json["pushes"][1].items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"object", "kind", "direction", "rotation", "start", "corridor", "path",
                                            "object_final", "robot_final", "distance"}));
  keys.clear();
  Plan simple = awkward_plan();
  simple.pushes[0].kind = PushKind::out;  // an out push lists neither carried nor distance
  const Json out = plan_to_json(simple);
  for (const auto& [key, value] : out["pushes"][0].items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"object", "kind", "direction", "rotation", "start", "corridor", "path",
                                            "object_final", "robot_final"}));
  keys.clear();
  for (const auto& [key, value] : json["stats"].items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"planning_ms", "astar_expansions", "decisions", "candidates",
                                            "relocations", "search_nodes", "bound"}));
  EXPECT_EQ(json["remaining"][1], Json({{"object", "b"}, {"reason", "start_outside"}}));
}

TEST(PlanJson, CanonicalBytesAreStable) {
  Plan plan;
  plan.outcome = Outcome::cleared;
  Push push;
  push.object = "can1";
  push.direction = 0.38;
  push.start = {0.1, 0.04};
  push.corridor_length = 0.23;
  push.corridor_width = 0.22;
  push.path = {{0.0, 0.0}, {0.1, 0.04}};
  push.object_final = {0.51, 0.25};
  push.robot_final = {0.41, 0.21};
  plan.pushes = {push};
  plan.stats = {.planning_ms = 0.4, .astar_expansions = 1800, .decisions = 1, .candidates = 12, .bound = {}};
  const std::string expected = R"({
  "format": "terraclean-plan",
  "version": 2,
  "algorithm": "primitive",
  "outcome": "cleared",
  "pushes": [
    {
      "object": "can1",
      "kind": "out",
      "direction": 0.38,
      "rotation": 0.0,
      "start": [0.1, 0.04],
      "corridor": {"length": 0.23, "width": 0.22},
      "path": [[0.0, 0.0], [0.1, 0.04]],
      "object_final": [0.51, 0.25],
      "robot_final": [0.41, 0.21]
    }
  ],
  "remaining": [],
  "stats": {
    "planning_ms": 0.4,
    "astar_expansions": 1800,
    "decisions": 1,
    "candidates": 12,
    "relocations": 0,
    "search_nodes": 0,
    "bound": null
  }
}
)";
  EXPECT_EQ(dump_plan(plan), expected);
  EXPECT_EQ(dump_plan(parse_plan(expected)), expected);
}

TEST(PlanJson, DocumentedExampleReadsWithStatsDefaults) {
  // The version-1 example of docs/formats.md, "Plan", whose stats leave out two counters.
  const Plan plan = parse_plan(R"({
    "format": "terraclean-plan", "version": 1, "algorithm": "primitive",
    "outcome": "cleared",
    "pushes": [
      {"object": "can1", "direction": 0.38, "rotation": 0.0,
       "start": [0.10, 0.04], "corridor": {"length": 0.23, "width": 0.22},
       "path": [[0.0, 0.0], [0.10, 0.04]],
       "object_final": [0.51, 0.25], "robot_final": [0.41, 0.21]}
    ],
    "remaining": [],
    "stats": {"planning_ms": 0.4, "astar_expansions": 1800}
  })");
  ASSERT_EQ(plan.pushes.size(), 1u);
  EXPECT_EQ(plan.pushes[0].object, "can1");
  EXPECT_EQ(plan.pushes[0].start, Vec2(0.1, 0.04));
  EXPECT_EQ(plan.pushes[0].path.size(), 2u);
  EXPECT_EQ(plan.stats.astar_expansions, 1800u);
  EXPECT_EQ(plan.stats.decisions, 0u);
  EXPECT_EQ(plan.stats.candidates, 0u);
}

TEST(PlanJson, VersionOneReadsAsOutPushes) {
  const Plan plan = plan_from_json(valid_plan_json(), "plan.json");
  ASSERT_EQ(plan.pushes.size(), 3u);
  for (const Push& push : plan.pushes) {
    EXPECT_EQ(push.kind, PushKind::out);
    EXPECT_TRUE(push.carried.empty());
  }
  EXPECT_EQ(plan.algorithm, Algorithm::primitive);
}

TEST(PlanJson, VersionTwoReadsEveryKind) {
  const Plan plan = plan_from_json(valid_plan_json_v2(), "plan.json");
  ASSERT_EQ(plan.pushes.size(), 3u);
  EXPECT_EQ(plan.algorithm, Algorithm::extended);
  EXPECT_EQ(plan.pushes[0].kind, PushKind::out);
  EXPECT_EQ(plan.pushes[1].kind, PushKind::group);
  EXPECT_EQ(plan.pushes[1].carried, (std::vector<std::string>{"e", "f"}));
  EXPECT_EQ(plan.pushes[2].kind, PushKind::relocate);
  EXPECT_EQ(plan.pushes[2].distance, 0.2);
  EXPECT_EQ(plan.stats.relocations, 1u);
  EXPECT_EQ(plan.stats.search_nodes, 12u);
  EXPECT_EQ(plan.stats.bound, "depth");
  // Read back and written, a version-1 file becomes the same plan in version 2.
  const Plan old = plan_from_json(valid_plan_json(), "plan.json");
  expect_same_plan(parse_plan(dump_plan(old)), old);
}

TEST(PlanJson, StatsAreOptional) {
  Json document = valid_plan_json();
  document.erase("stats");
  const Plan plan = plan_from_json(document, "plan.json");
  EXPECT_EQ(plan.stats.planning_ms, 0.0);
  EXPECT_EQ(plan.stats.astar_expansions, 0u);
  EXPECT_EQ(plan.pushes.size(), 3u);
  EXPECT_EQ(plan.remaining.at(0).reason, FailureReason::start_blocked);
}

TEST(PlanJson, IntegerNumbersReadAsDoubles) {
  Json document = valid_plan_json();
  document["pushes"][0]["direction"] = 1;
  document["pushes"][0]["start"] = {0, -1};
  document["version"] = 1.0;
  const Plan plan = plan_from_json(document, "plan.json");
  EXPECT_EQ(plan.pushes[0].direction, 1.0);
  EXPECT_EQ(plan.pushes[0].start, Vec2(0.0, -1.0));
}

TEST(PlanJson, WritingANonFiniteNumberThrowsNamingIt) {
  Plan plan = awkward_plan();
  plan.pushes[1].path = {{0.0, 0.0}, {0.0, std::nan("")}};
  try {
    plan_to_json(plan);
    FAIL() << "expected std::domain_error";
  } catch (const std::domain_error& error) {
    EXPECT_STREQ(error.what(), "plan_to_json: /pushes/1/path/1/1: must be a finite number, got NaN");
  }
  plan = awkward_plan();
  plan.stats.planning_ms = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(dump_plan(plan), std::domain_error);
}

// --------------------------------------------------------------- problems --

TEST(PlanJsonProblems, MessageIsSourcePathRuleAndValue) {
  Json document = valid_plan_json();
  document["pushes"][2]["start"] = {0.1};
  try {
    plan_from_json(document, "plan.json");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_STREQ(error.what(), "plan.json: /pushes/2/start: must be [x, y] of finite numbers, got [0.1]");
  }
}

TEST(PlanJsonProblems, EveryProblemIsCollectedInDocumentOrder) {
  Json document = valid_plan_json();
  document["version"] = 3;
  document["pushes"][0]["rotation"] = "left";
  document["pushes"][1].erase("robot_final");
  document["remaining"][0]["reason"] = "tired";
  document["stats"]["decisions"] = -1;
  const std::vector<Problem> problems = problems_of(document);
  std::vector<std::string> messages;
  for (const Problem& problem : problems) messages.push_back(problem.message());
  EXPECT_EQ(messages, (std::vector<std::string>{
                          "/version: must be 1 or 2, got 3",
                          "/pushes/0/rotation: must be a finite number, got \"left\"",
                          "/pushes/1/robot_final: is required, got nothing",
                          "/remaining/0/reason: must be one of \"no_clear_corridor\", \"start_outside\", "
                          "\"start_blocked\", \"no_path\", \"not_examined\", got \"tired\"",
                          "/stats/decisions: must be a non-negative integer, got -1",
                      }));
}

TEST(PlanJsonProblems, HeaderAndEnums) {
  Json document = valid_plan_json();
  document["format"] = "terraclean-scenario";
  EXPECT_EQ(only_problem(document), "/format: must be \"terraclean-plan\", got \"terraclean-scenario\"");
  document = valid_plan_json();
  document["version"] = "1";
  EXPECT_EQ(only_problem(document), "/version: must be 1 or 2, got \"1\"");
  document = valid_plan_json();
  document["algorithm"] = 3;
  EXPECT_EQ(only_problem(document), "/algorithm: must be one of \"primitive\", \"minimal\", \"single_object\", got 3");
  document = valid_plan_json();
  document["algorithm"] = "extended";  // the extension's plans are version 2
  EXPECT_EQ(only_problem(document),
            "/algorithm: must be one of \"primitive\", \"minimal\", \"single_object\", got \"extended\"");
  document = valid_plan_json_v2();
  document["algorithm"] = "beyond";
  EXPECT_EQ(only_problem(document), "/algorithm: must be one of \"primitive\", \"minimal\", \"single_object\", "
                                    "\"extended\", got \"beyond\"");
  document = valid_plan_json();
  document["outcome"] = "timeout";
  EXPECT_EQ(only_problem(document),
            "/outcome: must be one of \"cleared\", \"impossible\", \"cancelled\", got \"timeout\"");
}

TEST(PlanJsonProblems, EveryKeyButStatsIsRequired) {
  for (const std::string key : {"format", "version", "algorithm", "outcome", "pushes", "remaining"}) {
    Json document = valid_plan_json();
    document.erase(key);
    EXPECT_EQ(only_problem(document), "/" + key + ": is required, got nothing");
  }
  for (const std::string key :
       {"object", "direction", "rotation", "start", "corridor", "path", "object_final", "robot_final"}) {
    Json document = valid_plan_json();
    document["pushes"][1].erase(key);
    EXPECT_EQ(only_problem(document), "/pushes/1/" + key + ": is required, got nothing");
  }
  for (const std::string key : {"length", "width"}) {
    Json document = valid_plan_json();
    document["pushes"][0]["corridor"].erase(key);
    EXPECT_EQ(only_problem(document), "/pushes/0/corridor/" + key + ": is required, got nothing");
  }
  for (const std::string key : {"object", "reason"}) {
    Json document = valid_plan_json();
    document["remaining"][0].erase(key);
    EXPECT_EQ(only_problem(document), "/remaining/0/" + key + ": is required, got nothing");
  }
}

TEST(PlanJsonProblems, VersionOneHasNoKinds) {
  for (const auto& [key, value] : {std::pair<std::string, Json>{"kind", "out"},
                                   std::pair<std::string, Json>{"carried", Json::array({"b"})},
                                   std::pair<std::string, Json>{"distance", 0.1}}) {
    Json document = valid_plan_json();
    document["pushes"][1][key] = value;
    EXPECT_EQ(only_problem(document), "/pushes/1/" + key + ": unknown key, got " + value.dump());
  }
  Json document = valid_plan_json();
  document["stats"]["relocations"] = 0;
  EXPECT_EQ(only_problem(document), "/stats/relocations: unknown key, got 0");
}

TEST(PlanJsonProblems, VersionTwoKindsAndTheirFields) {
  Json document = valid_plan_json_v2();
  document["pushes"][0].erase("kind");
  EXPECT_EQ(only_problem(document), "/pushes/0/kind: is required, got nothing");
  document = valid_plan_json_v2();
  document["pushes"][0]["kind"] = "shove";
  EXPECT_EQ(only_problem(document),
            "/pushes/0/kind: must be one of \"out\", \"group\", \"relocate\", got \"shove\"");
  document = valid_plan_json_v2();
  document["pushes"][1].erase("carried");
  EXPECT_EQ(only_problem(document), "/pushes/1/carried: is required, got nothing");
  document = valid_plan_json_v2();
  document["pushes"][0]["carried"] = Json::array({"b"});
  EXPECT_EQ(only_problem(document), "/pushes/0/carried: only a group push carries objects, got [\"b\"]");
  document = valid_plan_json_v2();
  document["pushes"][1]["carried"] = Json::array();
  EXPECT_EQ(only_problem(document), "/pushes/1/carried: must be a non-empty array of object ids, got []");
  document = valid_plan_json_v2();
  document["pushes"][1]["carried"] = Json::array({"e", 4});
  EXPECT_EQ(only_problem(document), "/pushes/1/carried/1: must be a string, got 4");
  document = valid_plan_json_v2();
  document["pushes"][1]["carried"] = Json::array({"e", "f", "e"});
  EXPECT_EQ(only_problem(document), "/pushes/1/carried/2: must not repeat an id, got \"e\"");
  document = valid_plan_json_v2();
  document["pushes"][2].erase("distance");
  EXPECT_EQ(only_problem(document), "/pushes/2/distance: is required, got nothing");
  document = valid_plan_json_v2();
  document["pushes"][1]["distance"] = 0.2;
  EXPECT_EQ(only_problem(document), "/pushes/1/distance: only a relocation has a distance, got 0.2");
  document = valid_plan_json_v2();
  document["pushes"][2]["distance"] = 0.0;
  EXPECT_EQ(only_problem(document), "/pushes/2/distance: must be > 0 (metres), got 0.0");
  document = valid_plan_json_v2();
  document["pushes"][2]["distance"] = "far";
  EXPECT_EQ(only_problem(document), "/pushes/2/distance: must be a finite number, got \"far\"");
}

TEST(PlanJsonProblems, VersionTwoStats) {
  Json document = valid_plan_json_v2();
  document["stats"]["bound"] = "patience";
  EXPECT_EQ(only_problem(document),
            "/stats/bound: must be null or one of \"depth\", \"nodes\", \"relocations\", got \"patience\"");
  document = valid_plan_json_v2();
  document["stats"]["search_nodes"] = -3;
  EXPECT_EQ(only_problem(document), "/stats/search_nodes: must be a non-negative integer, got -3");
  document = valid_plan_json_v2();
  document["stats"]["bound"] = nullptr;
  EXPECT_EQ(plan_from_json(document, "plan.json").stats.bound, std::nullopt);
}

TEST(PlanJsonProblems, UnknownKeysAtEveryLevel) {
  Json document = valid_plan_json();
  document["comment"] = "hi";
  EXPECT_EQ(only_problem(document), "/comment: unknown key, got \"hi\"");
  document = valid_plan_json();
  document["pushes"][2]["speed"] = 0.2;
  EXPECT_EQ(only_problem(document), "/pushes/2/speed: unknown key, got 0.2");
  document = valid_plan_json();
  document["pushes"][0]["corridor"]["a/b"] = 1;
  EXPECT_EQ(only_problem(document), "/pushes/0/corridor/a~1b: unknown key, got 1");
  document = valid_plan_json();
  document["remaining"][0]["note"] = nullptr;
  EXPECT_EQ(only_problem(document), "/remaining/0/note: unknown key, got null");
  document = valid_plan_json();
  document["stats"]["wall_ms"] = 2;
  EXPECT_EQ(only_problem(document), "/stats/wall_ms: unknown key, got 2");
}

TEST(PlanJsonProblems, WrongTypes) {
  const auto with = [](const std::string& pointer, const Json& value) {
    Json document = valid_plan_json();
    document[Json::json_pointer(pointer)] = value;
    return only_problem(document);
  };
  EXPECT_EQ(with("/pushes", Json::object()), "/pushes: must be an array of pushes, got {}");
  EXPECT_EQ(with("/remaining", "none"), "/remaining: must be an array of {\"object\", \"reason\"}, got \"none\"");
  EXPECT_EQ(with("/pushes/1", Json::array()), "/pushes/1: must be an object, got []");
  EXPECT_EQ(with("/remaining/0", "d"), "/remaining/0: must be an object, got \"d\"");
  EXPECT_EQ(with("/stats", 3), "/stats: must be an object, got 3");
  EXPECT_EQ(with("/pushes/0/object", 7), "/pushes/0/object: must be a string, got 7");
  EXPECT_EQ(with("/remaining/0/object", true), "/remaining/0/object: must be a string, got true");
  EXPECT_EQ(with("/pushes/0/direction", nullptr), "/pushes/0/direction: must be a finite number, got null");
  EXPECT_EQ(with("/pushes/0/corridor", Json::array({0.3, 0.22})),
            "/pushes/0/corridor: must be an object, got [0.3, 0.22]");
  EXPECT_EQ(with("/pushes/0/corridor/width", -0.22), "/pushes/0/corridor/width: must be >= 0 (metres), got -0.22");
  EXPECT_EQ(with("/pushes/0/path", "[]"), "/pushes/0/path: must be an array of [x, y] points, got \"[]\"");
  EXPECT_EQ(with("/pushes/0/path/1", Json::array({0.1, 0.0, 0.0})),
            "/pushes/0/path/1: must be [x, y] of finite numbers, got [0.1, 0.0, 0.0]");
  EXPECT_EQ(with("/pushes/1/object_final", Json::array({"0", 0})),
            "/pushes/1/object_final: must be [x, y] of finite numbers, got [\"0\", 0]");
  EXPECT_EQ(with("/pushes/1/robot_final", Json::object()),
            "/pushes/1/robot_final: must be [x, y] of finite numbers, got {}");
  EXPECT_EQ(with("/stats/astar_expansions", 1.5), "/stats/astar_expansions: must be a non-negative integer, got 1.5");
  EXPECT_EQ(with("/stats/planning_ms", "fast"), "/stats/planning_ms: must be a finite number, got \"fast\"");
}

TEST(PlanJsonProblems, NonFiniteNumbersBuiltInMemory) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Json document = valid_plan_json();
  document["pushes"][0]["direction"] = nan;
  EXPECT_EQ(only_problem(document), "/pushes/0/direction: must be a finite number, got NaN");
  document = valid_plan_json();
  document["pushes"][2]["start"] = {inf, 0.0};
  EXPECT_EQ(only_problem(document), "/pushes/2/start: must be [x, y] of finite numbers, got [Infinity, 0.0]");
  document = valid_plan_json();
  document["pushes"][1]["corridor"]["length"] = -inf;
  EXPECT_EQ(only_problem(document), "/pushes/1/corridor/length: must be a finite number, got -Infinity");
  document = valid_plan_json();
  document["stats"]["planning_ms"] = nan;
  EXPECT_EQ(only_problem(document), "/stats/planning_ms: must be a finite number, got NaN");
}

TEST(PlanJsonProblems, LongValuesAreCut) {
  Json document = valid_plan_json();
  document["pushes"][0]["object"] = Json::array();
  for (int i = 0; i < 100; ++i) document["pushes"][0]["object"].push_back(i);
  const std::string message = only_problem(document);
  EXPECT_LT(message.size(), 120u) << message;
  EXPECT_TRUE(message.ends_with("...")) << message;
}

TEST(PlanJsonProblems, DocumentMustBeAnObject) {
  EXPECT_EQ(only_problem(Json::array({1, 2})), "a plan must be a JSON object, got [1, 2]");
  EXPECT_EQ(only_text_problem("\"plan\""), "a plan must be a JSON object, got \"plan\"");
}

// ---------------------------------------------------------- malformed text --

TEST(PlanText, MalformedJsonGivesLineAndColumn) {
  const std::string message = only_text_problem("{\n  \"format\": \"terraclean-plan\",\n  \"pushes\": ]\n}");
  EXPECT_TRUE(message.starts_with("line 3, column 13: malformed JSON: ")) << message;
  EXPECT_NE(message.find("unexpected ']'"), std::string::npos) << message;
  EXPECT_TRUE(only_text_problem("").starts_with("line 1, column 1: malformed JSON")) << only_text_problem("");
}

TEST(PlanText, NumberBeyondADoubleGivesItsPlace) {
  const std::string message = only_text_problem("{\"stats\":\n  {\"planning_ms\": 1e999}}");
  EXPECT_TRUE(message.starts_with("line 2, column 19: malformed JSON")) << message;
  EXPECT_NE(message.find("1e999"), std::string::npos) << message;
}

TEST(PlanText, DeepNestingIsRefused) {
  const std::string text = std::string(10000, '[') + std::string(10000, ']');
  EXPECT_NE(only_text_problem(text).find("nested deeper than"), std::string::npos);
}

TEST(PlanText, SourceNamesTheProblems) {
  try {
    parse_plan("{}", "my-plan.json");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.problems().size(), 6u);  // six required keys
    EXPECT_TRUE(std::string(error.what()).starts_with("my-plan.json: /format: is required")) << error.what();
  }
}

// ------------------------------------------------------------ load / save --

TEST(PlanFile, SaveThenLoadGivesThePlanAndItsBytes) {
  const TempFolder folder;
  const std::string path = folder.file("plan.json");
  const Plan plan = awkward_plan();
  save_plan(plan, path);
  EXPECT_EQ(scenario::read_file(path), dump_plan(plan));
  expect_same_plan(load_plan(path), plan);
  EXPECT_EQ(folder.entries(), 1u);  // no temporary left beside it

  Plan other;  // overwriting replaces the whole file
  save_plan(other, path);
  expect_same_plan(load_plan(path), other);
  EXPECT_EQ(folder.entries(), 1u);
}

TEST(PlanFile, LoadNamesTheFileInProblems) {
  const TempFolder folder;
  const std::string path = folder.file("broken.json");
  scenario::write_file_atomically(path, "{\"format\": \"terraclean-plan\"");
  try {
    load_plan(path);
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.source(), path);
    EXPECT_TRUE(std::string(error.what()).starts_with(path + ": line 1, column 29: malformed JSON"))
        << error.what();
  }
  EXPECT_THROW(load_plan(folder.file("missing.json")), scenario::FileError);
}

TEST(PlanFile, FailedSaveLeavesNoFile) {
  const TempFolder folder;
  EXPECT_THROW(save_plan(awkward_plan(), folder.file("no-such-folder/plan.json")), scenario::FileError);
  EXPECT_EQ(folder.entries(), 0u);

  Plan bad = awkward_plan();
  bad.pushes[0].direction = std::nan("");
  EXPECT_THROW(save_plan(bad, folder.file("plan.json")), std::domain_error);
  EXPECT_EQ(folder.entries(), 0u);
}

}  // namespace
}  // namespace terraclean::planning
