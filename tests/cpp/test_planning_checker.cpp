// Tests of the independent plan checker (support/plan_checker.hpp) on
// hand-built scenarios and plans whose numbers are worked out by hand.
//
// Common setup: the robot has R_MR = 0.11 m and a 0.15 m x 0.13 m footprint,
// so its circumscribed radius is rho = 0.099247 m; an object of radius r has
// its start place r + R_MR behind its centre, and ends fully outside once its
// centre is r beyond the boundary. Plans of format version 2 are built from
// the same pushes, each given its kind.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "support/plan_checker.hpp"

namespace terraclean::test {
namespace {

using nlohmann::json;
using XY = std::array<double, 2>;

constexpr double kPi = 3.14159265358979323846;

json robot_at(double x, double y) {
  return {{"pose", {x, y, 0.0}},
          {"maneuver_radius", 0.11},
          {"footprint", {{"length", 0.15}, {"width", 0.13}}},
          {"max_speed", 0.35},
          {"max_angular_speed", 4.0},
          {"max_acceleration", 1.5},
          {"wheel_base", 0.12},
          {"mass", 0.8},
          {"marker_size", 0.06}};
}

json object(const std::string& id, double x, double y, double radius) {
  return {{"id", id}, {"position", {x, y}}, {"radius", radius}, {"shape", "circle"}, {"mass", 0.05}};
}

json scenario_with(json territory, json objects, json robot) {
  return {{"format", "terraclean-scenario"},
          {"version", 1},
          {"name", "checker-test"},
          {"territory", std::move(territory)},
          {"line_width", 0.05},
          {"robot", std::move(robot)},
          {"objects", std::move(objects)},
          {"physics", {{"floor_friction", 0.35}, {"object_friction", 0.5}, {"time_step", 0.0166667}}},
          {"time_limit", 120.0}};
}

/// The disc of radius 0.5 m about the origin.
json circle_scenario(json objects, json robot = robot_at(0.0, 0.0)) {
  return scenario_with({{"circle", {{"center", {0.0, 0.0}}, {"radius", 0.5}}}}, std::move(objects),
                       std::move(robot));
}

/// The square [-0.5, 0.5]^2, its vertices listed clockwise or counter-clockwise.
json square_scenario(json objects, bool clockwise = true, json robot = robot_at(0.0, 0.0)) {
  json vertices = clockwise ? json::parse("[[-0.5, -0.5], [-0.5, 0.5], [0.5, 0.5], [0.5, -0.5]]")
                            : json::parse("[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]");
  return scenario_with({{"polygon", std::move(vertices)}}, std::move(objects), std::move(robot));
}

json push(const std::string& id, double direction, double rotation, XY start, double length, double width,
          std::vector<XY> path, XY object_final, XY robot_final) {
  return {{"object", id},
          {"direction", direction},
          {"rotation", rotation},
          {"start", start},
          {"corridor", {{"length", length}, {"width", width}}},
          {"path", path},
          {"object_final", object_final},
          {"robot_final", robot_final}};
}

json plan_with(json pushes, const std::string& outcome = "cleared", json remaining = json::array()) {
  return {{"format", "terraclean-plan"},
          {"version", 1},
          {"algorithm", "primitive"},
          {"outcome", outcome},
          {"pushes", std::move(pushes)},
          {"remaining", std::move(remaining)},
          {"stats", {{"planning_ms", 0.4}, {"astar_expansions", 1800}}}};
}

json remaining_entry(const std::string& id, const std::string& reason) { return {{"object", id}, {"reason", reason}}; }

// can1 at (0.25, 0), r = 0.035, in the disc; the robot at the origin. The
// minimal corridor points along +x: 0.25 m long, 0.22 m wide. Start place at
// x = 0.25 - 0.145 = 0.105; the object ends at x = 0.535, the robot 0.145
// behind it at x = 0.39 (0.010753 m of margin for its circle).
json circle_can1() { return object("can1", 0.25, 0.0, 0.035); }

json circle_can1_push() {
  return push("can1", 0.0, 0.0, {0.105, 0.0}, 0.25, 0.22, {{0.0, 0.0}, {0.105, 0.0}}, {0.535, 0.0}, {0.39, 0.0});
}

json one_object_circle_plan() { return plan_with({circle_can1_push()}); }

// Two boxes in the square, the robot at the origin.
// boxA at (0, 0.25), r = 0.05: minimal corridor up, 0.25 m; start (0, 0.09);
// it ends at (0, 0.55), the robot at (0, 0.39).
// boxB at (-0.3, -0.1), r = 0.05: minimal corridor left, 0.2 m; start
// (-0.14, -0.1); it ends at (-0.55, -0.1), the robot at (-0.39, -0.1).
json two_boxes() { return {object("boxA", 0.0, 0.25, 0.05), object("boxB", -0.3, -0.1, 0.05)}; }

json box_a_push() {
  return push("boxA", kPi / 2, 0.0, {0.0, 0.09}, 0.25, 0.22, {{0.0, 0.0}, {0.0, 0.09}}, {0.0, 0.55}, {0.0, 0.39});
}

json box_b_push() {
  return push("boxB", kPi, 0.0, {-0.14, -0.1}, 0.2, 0.22, {{0.0, 0.39}, {-0.14, -0.1}}, {-0.55, -0.1},
              {-0.39, -0.1});
}

json two_box_plan() { return plan_with({box_a_push(), box_b_push()}); }

std::string joined(const std::vector<std::string>& messages) {
  std::string text;
  for (const std::string& message : messages) {
    text += "\n  " + message;
  }
  return text.empty() ? " (none)" : text;
}

::testing::AssertionResult HasMessage(const std::vector<std::string>& messages, std::string_view fragment) {
  for (const std::string& message : messages) {
    if (message.find(fragment) != std::string::npos) {
      return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure() << "no message contains \"" << fragment << "\"; messages:" << joined(messages);
}

::testing::AssertionResult IsValid(const std::vector<std::string>& messages) {
  if (messages.empty()) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "violations:" << joined(messages);
}

// ---------------------------------------------------------------- valid plans

TEST(PlanChecker, ValidOneObjectCirclePlanPasses) {
  EXPECT_TRUE(IsValid(check_plan(circle_scenario({circle_can1()}), one_object_circle_plan())));
}

TEST(PlanChecker, ValidTwoObjectSquarePlanPassesInBothOrientations) {
  for (const bool clockwise : {true, false}) {
    SCOPED_TRACE(clockwise ? "clockwise" : "counter-clockwise");
    EXPECT_TRUE(IsValid(check_plan(square_scenario(two_boxes(), clockwise), two_box_plan())));
  }
}

TEST(PlanChecker, AcceptsOrderedJson) {
  const nlohmann::ordered_json scenario = circle_scenario({circle_can1()});
  const nlohmann::ordered_json plan = one_object_circle_plan();
  EXPECT_TRUE(IsValid(check_plan(scenario, plan)));
}

// boxC at (0.2, 0) is blocked to the right by boxD at (0.4, 0), so it goes up
// (rotation pi/2): the corridor is 0.5 m long and passes boxD 0.09 m clear;
// start (0.2, -0.145), reached round the corner (0, -0.145). Then boxD goes
// right along its own minimal corridor (0.1 m).
json blocked_boxes() { return {object("boxC", 0.2, 0.0, 0.035), object("boxD", 0.4, 0.0, 0.035)}; }

json box_c_push(std::vector<XY> path = {{0.0, 0.0}, {0.0, -0.145}, {0.2, -0.145}}) {
  return push("boxC", kPi / 2, kPi / 2, {0.2, -0.145}, 0.5, 0.22, std::move(path), {0.2, 0.535}, {0.2, 0.39});
}

json box_d_push() {
  return push("boxD", 0.0, 0.0, {0.255, 0.0}, 0.1, 0.22, {{0.2, 0.39}, {0.255, 0.0}}, {0.535, 0.0}, {0.39, 0.0});
}

TEST(PlanChecker, RotatedCorridorPasses) {
  EXPECT_TRUE(IsValid(check_plan(square_scenario(blocked_boxes()), plan_with({box_c_push(), box_d_push()}))));
}

TEST(PlanChecker, ImpossiblePlanWithTheRightRemainingListPasses) {
  const json plan = plan_with({box_c_push()}, "impossible", {remaining_entry("boxD", "no_path")});
  EXPECT_TRUE(IsValid(check_plan(square_scenario(blocked_boxes()), plan)));
}

TEST(PlanChecker, CancelledPlanWithNoPushesPasses) {
  const json plan = plan_with(json::array(), "cancelled", {remaining_entry("can1", "no_clear_corridor")});
  EXPECT_TRUE(IsValid(check_plan(circle_scenario({circle_can1()}), plan)));
}

TEST(PlanChecker, CorridorJustTouchingAnotherObjectPasses) {
  // can2's circle touches the corridor's side (0.11 + 0.035 off the axis),
  // and stays clear of the start place and the path.
  const json scenario = circle_scenario({circle_can1(), object("can2", 0.4, 0.145, 0.035)});
  const json plan = plan_with({circle_can1_push()}, "impossible", {remaining_entry("can2", "no_path")});
  EXPECT_TRUE(IsValid(check_plan(scenario, plan)));
}

TEST(PlanChecker, TwoPointPathAtTheStartPlaceIsAllowed) {
  const json scenario = circle_scenario({circle_can1()}, robot_at(0.105, 0.0));
  json plan = one_object_circle_plan();
  plan["pushes"][0]["path"] = {{0.105, 0.0}, {0.105, 0.0}};
  EXPECT_TRUE(IsValid(check_plan(scenario, plan)));
}

TEST(PlanChecker, StartWithinOneMillimetrePasses) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["start"] = {0.1055, 0.0};
  plan["pushes"][0]["path"][1] = {0.1055, 0.0};
  EXPECT_TRUE(IsValid(check_plan(circle_scenario({circle_can1()}), plan)));
}

TEST(PlanChecker, ObjectAtCircleCentreAcceptsAnyRotation) {
  // At the centre every heading is minimal (0.5 m), so any rotation is right.
  const double direction = 1.0;
  const double cx = std::cos(direction);
  const double sy = std::sin(direction);
  const json scenario = circle_scenario({object("can1", 0.0, 0.0, 0.035)}, robot_at(0.0, -0.3));
  for (const double rotation : {0.0, 0.3, -2.5}) {
    SCOPED_TRACE(rotation);
    const json plan = plan_with({push("can1", direction, rotation, {-0.145 * cx, -0.145 * sy}, 0.5, 0.22,
                                      {{0.0, -0.3}, {-0.145 * cx, -0.145 * sy}}, {0.535 * cx, 0.535 * sy},
                                      {0.39 * cx, 0.39 * sy})});
    EXPECT_TRUE(IsValid(check_plan(scenario, plan)));
  }
}

// boxE at (0.2, 0.2) is 0.3 m from both the right and the top edge.
json corner_box_push(double rotation) {
  return push("boxE", 0.0, rotation, {0.055, 0.2}, 0.3, 0.22, {{0.0, 0.0}, {0.055, 0.2}}, {0.535, 0.2}, {0.39, 0.2});
}

TEST(PlanChecker, EquidistantEdgesAcceptEitherMinimalCorridor) {
  const json scenario = square_scenario({object("boxE", 0.2, 0.2, 0.035)});
  EXPECT_TRUE(IsValid(check_plan(scenario, plan_with({corner_box_push(0.0)}))));        // from the right edge
  EXPECT_TRUE(IsValid(check_plan(scenario, plan_with({corner_box_push(-kPi / 2)}))));   // from the top edge
  EXPECT_TRUE(HasMessage(check_plan(scenario, plan_with({corner_box_push(kPi / 4)})),  // from neither
                         "push 0 (boxE): direction - rotation leads 0.424264 m to the boundary"));
}

// ---------------------------------------------------------------- Condition 1

TEST(PlanChecker, CatchesCorridorMeetingAnotherObject) {
  const json scenario = circle_scenario({circle_can1(), object("can2", 0.4, 0.05, 0.035)});
  const json plan = plan_with({circle_can1_push()}, "impossible", {remaining_entry("can2", "no_path")});
  const auto messages = check_plan(scenario, plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): corridor meets can2: gap -0.035 m");
}

TEST(PlanChecker, CatchesWrongCorridorWidth) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["corridor"]["width"] = 0.07;
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): corridor width 0.07 m, expected max(2r, 2R_MR) = 0.22 m"));
}

TEST(PlanChecker, CatchesWrongCorridorLength) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["corridor"]["length"] = 0.26;
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): corridor length 0.26 m, expected 0.25 m"));
}

// ---------------------------------------------------------------- rotation

TEST(PlanChecker, CatchesRotationNotFromTheMinimalCorridor) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["rotation"] = 0.2;
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan), "push 0 (can1): direction - rotation"));
}

TEST(PlanChecker, CatchesSmallRotationErrorWhereTheDistanceBarelyChanges) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["rotation"] = 1e-3;
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): rotation 0.001 rad, expected 0 rad"));
}

TEST(PlanChecker, CatchesRotationOutsideMinusPiToPi) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["rotation"] = 2 * kPi;
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan), "is outside [-pi, pi]"));
}

// ---------------------------------------------------------------- Condition 2

TEST(PlanChecker, CatchesStartNotBehindTheObject) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["start"] = {0.1, 0.0};
  plan["pushes"][0]["path"][1] = {0.1, 0.0};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): start (0.1, 0) is 0.005 m from c - u(r + R_MR) = (0.105, 0)"));
}

TEST(PlanChecker, CatchesManeuverAreaOutsideTheTerritory) {
  // can1 at (-0.3, 0) pushed the long way, along +x (rotation pi): the
  // start place (-0.445, 0) is only 0.055 m inside.
  const json scenario = circle_scenario({object("can1", -0.3, 0.0, 0.035)});
  const json plan = plan_with({push("can1", 0.0, kPi, {-0.445, 0.0}, 0.8, 0.22, {{0.0, 0.0}, {-0.445, 0.0}},
                                    {0.535, 0.0}, {0.39, 0.0})});
  const auto messages = check_plan(scenario, plan);
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): F_MR at start leaves the territory: margin -0.055 m"));
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): path point 1 (-0.445, 0) leaves the territory"));
}

TEST(PlanChecker, CatchesManeuverAreaMeetingAnObject) {
  // can2 is 0.14 m from the start place (F_MR needs 0.145), but 0.14 m from
  // the path, which needs only rho + r = 0.134247.
  const json scenario = circle_scenario({circle_can1(), object("can2", 0.105, 0.14, 0.035)});
  const json plan = plan_with({circle_can1_push()}, "impossible", {remaining_entry("can2", "start_blocked")});
  const auto messages = check_plan(scenario, plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): F_MR at start meets can2: gap -0.005 m");
}

// ---------------------------------------------------------------- Condition 3

TEST(PlanChecker, CatchesPathNotStartingAtTheRobot) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["path"][0] = {0.01, 0.0};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): path starts at (0.01, 0), not at the robot position (0, 0)"));
}

TEST(PlanChecker, CatchesSecondPathNotStartingAtTheFirstRobotFinal) {
  json plan = two_box_plan();
  plan["pushes"][1]["path"][0] = {0.0, 0.0};
  EXPECT_TRUE(HasMessage(check_plan(square_scenario(two_boxes()), plan),
                         "push 1 (boxB): path starts at (0, 0), not at the robot position (0, 0.39)"));
}

TEST(PlanChecker, CatchesPathNotEndingAtStart) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["path"][1] = {0.1, 0.0};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): path ends at (0.1, 0), not at start (0.105, 0)"));
}

TEST(PlanChecker, CatchesPathWithOnePoint) {
  const json scenario = circle_scenario({circle_can1()}, robot_at(0.105, 0.0));
  json plan = one_object_circle_plan();
  plan["pushes"][0]["path"] = {{0.105, 0.0}};
  EXPECT_TRUE(HasMessage(check_plan(scenario, plan), "push 0 (can1): path has 1 points, expected at least 2"));
}

TEST(PlanChecker, CatchesPathClippingThePushedObject) {
  // Straight from the origin to (0.2, -0.145) passes 0.117 m from boxC's centre.
  const json plan = plan_with({box_c_push({{0.0, 0.0}, {0.2, -0.145}}), box_d_push()});
  EXPECT_TRUE(
      HasMessage(check_plan(square_scenario(blocked_boxes()), plan), "push 0 (boxC): path segment 0 meets boxC"));
}

TEST(PlanChecker, CatchesPathClippingAnotherObject) {
  const json scenario = circle_scenario({circle_can1(), object("can2", 0.05, -0.2, 0.035)});
  json plan = plan_with({circle_can1_push()}, "impossible", {remaining_entry("can2", "no_path")});
  plan["pushes"][0]["path"] = {{0.0, 0.0}, {0.0, -0.2}, {0.105, -0.2}, {0.105, 0.0}};
  const auto messages = check_plan(scenario, plan);
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): path segment 1 meets can2: gap -0.134247 m"));
}

TEST(PlanChecker, CatchesPathLeavingTheTerritory) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["path"] = {{0.0, 0.0}, {0.0, -0.45}, {0.105, -0.45}, {0.105, 0.0}};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): path point 1 (0, -0.45) leaves the territory: margin -0.0492472 m"));
}

TEST(PlanChecker, CatchesPathLeavingASquareTerritory) {
  json plan = two_box_plan();
  plan["pushes"][0]["path"] = {{0.0, 0.0}, {0.45, 0.0}, {0.0, 0.09}};
  EXPECT_TRUE(HasMessage(check_plan(square_scenario(two_boxes()), plan),
                         "push 0 (boxA): path point 1 (0.45, 0) leaves the territory: margin -0.0492472 m"));
}

// ---------------------------------------------------------------- final positions

TEST(PlanChecker, CatchesObjectFinalNotFullyOutside) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["object_final"] = {0.52, 0.0};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): object_final (0.52, 0) is not fully outside the territory: gap -0.015 m"));
}

TEST(PlanChecker, CatchesObjectFinalOffTheAxis) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["object_final"] = {0.535, 0.01};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): object_final (0.535, 0.01) is off the axis by 0.01 m"));
}

TEST(PlanChecker, CatchesObjectFinalBehindTheObject) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["object_final"] = {-0.6, 0.0};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan), "is not ahead of the object"));
}

TEST(PlanChecker, CatchesRobotFinalOffTheAxis) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["robot_final"] = {0.39, 0.01};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): robot_final (0.39, 0.01) is off the axis by 0.01 m"));
}

TEST(PlanChecker, CatchesRobotFinalCentreOutside) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["robot_final"] = {0.51, 0.0};
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "push 0 (can1): robot_final centre (0.51, 0) is outside the territory by 0.01 m"));
}

TEST(PlanChecker, CatchesRobotFinalCircleOutside) {
  json plan = two_box_plan();
  plan["pushes"][0]["robot_final"] = {0.0, 0.45};
  plan["pushes"][1]["path"][0] = {0.0, 0.45};
  EXPECT_TRUE(HasMessage(check_plan(square_scenario(two_boxes()), plan),
                         "push 0 (boxA): robot_final (0, 0.45): robot circle leaves the territory: "
                         "margin -0.0492472 m"));
}

// ---------------------------------------------------------------- replay and ending

TEST(PlanChecker, CatchesPushingAnAlreadyRemovedObject) {
  json plan = two_box_plan();
  plan["pushes"][1] = box_a_push();
  plan["pushes"][1]["path"][0] = {0.0, 0.39};
  EXPECT_TRUE(HasMessage(check_plan(square_scenario(two_boxes()), plan),
                         "push 1 (boxA): object was already pushed out"));
}

TEST(PlanChecker, CatchesPushingAnUnknownObject) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["object"] = "ghost";
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan), "push 0 (ghost): unknown object"));
}

TEST(PlanChecker, CatchesClearedWithObjectsLeft) {
  const json plan = plan_with({box_a_push()});
  const auto messages = check_plan(square_scenario(two_boxes()), plan);
  EXPECT_TRUE(HasMessage(messages, "plan: outcome 'cleared' but 1 objects remain: boxB"));
  EXPECT_TRUE(HasMessage(messages, "plan: boxB remains on the territory but is not in remaining"));
}

TEST(PlanChecker, CatchesImpossibleWithNoObjectsLeft) {
  json plan = one_object_circle_plan();
  plan["outcome"] = "impossible";
  EXPECT_TRUE(HasMessage(check_plan(circle_scenario({circle_can1()}), plan),
                         "plan: outcome 'impossible' but no objects remain"));
}

TEST(PlanChecker, CatchesWrongRemainingList) {
  const json scenario = square_scenario(two_boxes());
  const json plan = plan_with({box_a_push()}, "impossible",
                              {remaining_entry("boxA", "no_path"), remaining_entry("boxB", "no_path"),
                               remaining_entry("boxB", "no_path"), remaining_entry("ghost", "no_path")});
  const auto messages = check_plan(scenario, plan);
  EXPECT_TRUE(HasMessage(messages, "remaining 0 (boxA): object was pushed out"));
  EXPECT_TRUE(HasMessage(messages, "remaining 2 (boxB): listed twice"));
  EXPECT_TRUE(HasMessage(messages, "remaining 3 (ghost): unknown object"));
  EXPECT_EQ(messages.size(), 3u) << joined(messages);
}

TEST(PlanChecker, CatchesRemainingEntryInAClearedPlan) {
  json plan = one_object_circle_plan();
  plan["remaining"] = {remaining_entry("can1", "no_path")};
  EXPECT_TRUE(
      HasMessage(check_plan(circle_scenario({circle_can1()}), plan), "remaining 0 (can1): object was pushed out"));
}

TEST(PlanChecker, CatchesUnknownReason) {
  const json plan = plan_with({box_a_push()}, "impossible", {remaining_entry("boxB", "too_heavy")});
  const auto messages = check_plan(square_scenario(two_boxes()), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "remaining 0 (boxB): unknown reason 'too_heavy'");
}

// ---------------------------------------------------------------- format

TEST(PlanChecker, CatchesWrongFormatVersionAlgorithmAndOutcome) {
  json plan = one_object_circle_plan();
  plan["format"] = "terraclean-run";
  plan["version"] = 3;
  plan["algorithm"] = "greedy";
  plan["outcome"] = "done";
  const auto messages = check_plan(circle_scenario({circle_can1()}), plan);
  EXPECT_TRUE(HasMessage(messages, "plan: format is 'terraclean-run', expected 'terraclean-plan'"));
  EXPECT_TRUE(HasMessage(messages, "plan: version is 3, expected 1 or 2"));
  EXPECT_TRUE(HasMessage(messages, "plan: unknown algorithm 'greedy'"));
  EXPECT_TRUE(HasMessage(messages, "plan: unknown outcome 'done'"));
}

TEST(PlanChecker, CatchesNonFiniteNumbers) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["direction"] = std::numeric_limits<double>::quiet_NaN();
  plan["stats"]["planning_ms"] = std::numeric_limits<double>::infinity();
  const auto messages = check_plan(circle_scenario({circle_can1()}), plan);
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): direction is not finite"));
  EXPECT_TRUE(HasMessage(messages, "plan: stats/planning_ms is not finite"));
}

TEST(PlanChecker, ReportsMalformedPushesInsteadOfThrowing) {
  json plan = one_object_circle_plan();
  plan["pushes"][0].erase("corridor");
  plan["pushes"][0]["path"] = "straight";
  std::vector<std::string> messages;
  ASSERT_NO_THROW(messages = check_plan(circle_scenario({circle_can1()}), plan));
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): corridor.length is missing"));
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): path is not an array"));
  EXPECT_NO_THROW(check_plan(json::array(), json("not a plan")));
  EXPECT_FALSE(check_plan(json::object(), json::object()).empty());
}

// ---------------------------------------------------------------- format version 2

json plan_v2(json pushes, const std::string& outcome = "cleared", json remaining = json::array()) {
  json plan = plan_with(std::move(pushes), outcome, std::move(remaining));
  plan["version"] = 2;
  plan["algorithm"] = "extended";
  plan["stats"]["relocations"] = 0;
  plan["stats"]["search_nodes"] = 12;
  plan["stats"]["bound"] = nullptr;
  return plan;
}

json out_push(json base) {
  base["kind"] = "out";
  return base;
}

json group_push(json base, std::vector<std::string> carried) {
  base["kind"] = "group";
  base["carried"] = std::move(carried);
  return base;
}

json relocation(json base, double distance) {
  base["kind"] = "relocate";
  base["distance"] = distance;
  return base;
}

// A group push in the disc: can1 at (0.1, 0), r = 0.035, goes along +x (its
// minimal corridor, 0.4 m) and carries can2 at (0.2, 0.03), r = 0.035, and
// can3 at (0.3, -0.02), r = 0.03. Both are ahead (s = 0.1, 0.2) and in the
// front band (lateral 0.03 <= 0.11 - 0.035 = 0.075, 0.02 <= 0.08). The robot
// comes from (-0.3, 0) to the start place (-0.045, 0) and ends at (0.39, 0),
// its circle inside as after a push out. can1 ends at
// (0.535, 0): D = 0.435, so the front face ends 0.4 ahead of c, on the line
// at x = 0.5. can2's rear (s - r = 0.065) moves 0.335 to the face: its centre
// ends at (0.535, 0.03), 0.50084 m from the centre, r beyond the line and
// more; can3's rear (0.17) moves 0.23: centre (0.53, -0.02), 0.500377 m.
json group_cans() {
  return {object("can1", 0.1, 0.0, 0.035), object("can2", 0.2, 0.03, 0.035), object("can3", 0.3, -0.02, 0.03)};
}

json group_scenario(json objects = group_cans()) {
  return circle_scenario(std::move(objects), robot_at(-0.3, 0.0));
}

json can1_group_push(std::vector<std::string> carried = {"can2", "can3"}) {
  return group_push(push("can1", 0.0, 0.0, {-0.045, 0.0}, 0.4, 0.22, {{-0.3, 0.0}, {-0.045, 0.0}}, {0.535, 0.0},
                         {0.39, 0.0}),
                    std::move(carried));
}

// A relocation and then a push out of the same object, in the square:
// can1 at (-0.2, 0), r = 0.035, its minimal corridor to the left (0.3 m),
// moves up (rotation -pi/2) by d = 0.25 to (-0.2, 0.25). Start place
// (-0.2, -0.145), reached round the corner (0, -0.145) from the origin; the
// robot backs off to r + R_MR behind the object, (-0.2, 0.105), which is the
// start place of the push out: up, now the minimal corridor (0.25 m to the
// top, 0.3 m to the left).
json relocated_can() { return {object("can1", -0.2, 0.0, 0.035)}; }

json can1_relocation(double distance = 0.25, XY robot_final = {-0.2, 0.105}) {
  return relocation(push("can1", kPi / 2, -kPi / 2, {-0.2, -0.145}, distance, 0.22,
                         {{0.0, 0.0}, {0.0, -0.145}, {-0.2, -0.145}}, {-0.2, distance}, robot_final),
                    distance);
}

json relocated_can1_out(std::vector<XY> path = {{-0.2, 0.105}, {-0.2, 0.105}}) {
  return out_push(push("can1", kPi / 2, 0.0, {-0.2, 0.105}, 0.25, 0.22, std::move(path), {-0.2, 0.535}, {-0.2, 0.39}));
}

// A relocation that unblocks another object's corridor, in the square:
// can2 at (0.35, 0), r = 0.035, sits in can1's corridor (can1 at (0.2, 0),
// going right). can2 moves down (rotation -pi/2 from its minimal corridor,
// right) by 0.2 to (0.35, -0.2); its corridor, x in [0.24, 0.46], passes
// can1 0.005 m clear. The robot comes from (0, 0.145) to the start place
// (0.35, 0.145) and backs off to (0.35, -0.055). can1's corridor, y in
// [-0.11, 0.11], now passes can2 0.055 m clear; the robot reaches can1's
// start place (0.055, 0) round it from above. Then can2 goes out to the
// right from its new place (0.15 m), reached round (0.205, 0).
json unblocking_cans() { return {object("can1", 0.2, 0.0, 0.035), object("can2", 0.35, 0.0, 0.035)}; }

json unblocking_scenario() { return square_scenario(unblocking_cans(), true, robot_at(0.0, 0.145)); }

json can2_relocation(double distance = 0.2) {
  return relocation(push("can2", -kPi / 2, -kPi / 2, {0.35, 0.145}, distance, 0.22, {{0.0, 0.145}, {0.35, 0.145}},
                         {0.35, -distance}, {0.35, 0.145 - distance}),
                    distance);
}

json unblocked_can1_out() {
  return out_push(push("can1", 0.0, 0.0, {0.055, 0.0}, 0.3, 0.22,
                       {{0.35, -0.055}, {0.35, 0.145}, {0.055, 0.145}, {0.055, 0.0}}, {0.535, 0.0}, {0.39, 0.0}));
}

json relocated_can2_out() {
  return out_push(push("can2", 0.0, 0.0, {0.205, -0.2}, 0.15, 0.22, {{0.39, 0.0}, {0.205, 0.0}, {0.205, -0.2}},
                       {0.535, -0.2}, {0.39, -0.2}));
}

// An oblique group push in the square: boxP at (0.2, -0.1), r = 0.035, goes
// along u = (0.8, 0.6) (rotation atan2(0.6, 0.8) from its minimal corridor,
// right), 0.375 m to the right edge; the robot stands at the start place
// (0.084, -0.187) and ends 0.2 along the axis, at (0.36, 0.02). boxP ends at (0.535, 0.15125): D = 0.41875, so the face
// ends 0.38375 ahead of c. A carried box of r = 0.03 at s = 0.1 has its rear
// at 0.07 and moves 0.31375 along u, by (0.251, 0.18825). On the left of the
// axis (lateral +0.05: centre (0.25, 0)) it ends at (0.501, 0.18825), only
// 0.001 m beyond the right edge; on the right (lateral -0.05: centre
// (0.31, -0.08)) it ends at (0.561, 0.10825), fully outside.
json oblique_scenario(json carried) {
  return square_scenario({object("boxP", 0.2, -0.1, 0.035), std::move(carried)}, true, robot_at(0.084, -0.187));
}

json oblique_group_push(const std::string& carried) {
  const double direction = std::atan2(0.6, 0.8);
  return group_push(push("boxP", direction, direction, {0.084, -0.187}, 0.375, 0.22, {{0.084, -0.187}, {0.084, -0.187}},
                         {0.535, 0.15125}, {0.36, 0.02}),
                    {carried});
}

// ------------------------------------------------ version 2: valid plans

TEST(PlanCheckerV2, GroupPushCarryingTwoCansOutOfTheDiscPasses) {
  EXPECT_TRUE(IsValid(check_plan(group_scenario(), plan_v2({can1_group_push()}))));
}

TEST(PlanCheckerV2, CarriedObjectTouchingTheBandEdgePasses) {
  // can2 0.075 m off the axis: its disc just reaches R_MR from it.
  const json scenario = group_scenario(
      {object("can1", 0.1, 0.0, 0.035), object("can2", 0.2, 0.075, 0.035), object("can3", 0.3, -0.02, 0.03)});
  EXPECT_TRUE(IsValid(check_plan(scenario, plan_v2({can1_group_push()}))));
}

TEST(PlanCheckerV2, RelocationThenPushOutOfTheSameObjectPasses) {
  const json plan = plan_v2({can1_relocation(), relocated_can1_out()});
  EXPECT_TRUE(IsValid(check_plan(square_scenario(relocated_can()), plan)));
}

TEST(PlanCheckerV2, RelocationThatUnblocksAnotherObjectsCorridorPasses) {
  const json plan = plan_v2({can2_relocation(), unblocked_can1_out(), relocated_can2_out()});
  EXPECT_TRUE(IsValid(check_plan(unblocking_scenario(), plan)));
}

TEST(PlanCheckerV2, ObliqueGroupPushWithTheCarriedBoxOnTheFarSidePasses) {
  const json scenario = oblique_scenario(object("boxQ", 0.31, -0.08, 0.03));
  EXPECT_TRUE(IsValid(check_plan(scenario, plan_v2({oblique_group_push("boxQ")}))));
}

TEST(PlanCheckerV2, VersionOnePlansReadAsVersionTwoWithOutPushes) {
  json plan = two_box_plan();
  plan["version"] = 2;
  for (json& item : plan["pushes"]) {
    item["kind"] = "out";
  }
  EXPECT_TRUE(IsValid(check_plan(square_scenario(two_boxes()), plan)));
}

TEST(PlanCheckerV2, AcceptsEveryBoundInTheStats) {
  for (const json& bound : {json(nullptr), json("depth"), json("nodes"), json("time"), json("relocations")}) {
    SCOPED_TRACE(bound.dump());
    json plan = plan_v2({can1_group_push()});
    plan["stats"]["relocations"] = 1;
    plan["stats"]["bound"] = bound;
    EXPECT_TRUE(IsValid(check_plan(group_scenario(), plan)));
  }
}

// ------------------------------------------------ version 2: group pushes

TEST(PlanCheckerV2, CatchesCarriedObjectOutsideTheFrontBand) {
  const json scenario = group_scenario(
      {object("can1", 0.1, 0.0, 0.035), object("can2", 0.2, 0.081, 0.035), object("can3", 0.3, -0.02, 0.03)});
  const auto messages = check_plan(scenario, plan_v2({can1_group_push()}));
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): carried can2 is outside the front band: lateral 0.081 m > R_MR - r = 0.075 m");
}

TEST(PlanCheckerV2, CatchesCarriedObjectBehindThePushedOne) {
  // can2 at (0.09, 0.07), r = 0.02: 0.0707 m from can1, 0.01 behind it; it
  // would still end outside (rear -0.03 moves 0.43: centre (0.52, 0.07)).
  const json scenario = group_scenario({object("can1", 0.1, 0.0, 0.035), object("can2", 0.09, 0.07, 0.02)});
  const auto messages = check_plan(scenario, plan_v2({can1_group_push({"can2"})}));
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): carried can2 is not ahead of the pushed object: along -0.01 m");
}

TEST(PlanCheckerV2, CatchesCarriedObjectThatWouldNotEndOutside) {
  const json scenario = oblique_scenario(object("boxQ", 0.25, 0.0, 0.03));
  const auto messages = check_plan(scenario, plan_v2({oblique_group_push("boxQ")}));
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0],
            "push 0 (boxP): carried boxQ ends at (0.501, 0.18825), not fully outside the territory: gap -0.029 m");
}

TEST(PlanCheckerV2, CatchesAnUncarriedObjectInAGroupCorridor) {
  // can4 at (0.3, 0.1), r = 0.03, lies in the corridor (0.11 to each side)
  // but not in the band (0.1 > 0.08), and is not carried.
  json objects = group_cans();
  objects.push_back(object("can4", 0.3, 0.1, 0.03));
  const json plan = plan_v2({can1_group_push()}, "impossible", {remaining_entry("can4", "no_clear_corridor")});
  const auto messages = check_plan(group_scenario(objects), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): corridor meets can4: gap -0.03 m");
}

TEST(PlanCheckerV2, CarriedObjectsInTheCorridorNeedAGroupPush) {
  json plan = plan_v2({can1_group_push()}, "impossible",
                      {remaining_entry("can2", "no_path"), remaining_entry("can3", "no_path")});
  plan["pushes"][0].erase("carried");
  plan["pushes"][0]["kind"] = "out";
  const auto messages = check_plan(group_scenario(), plan);
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): corridor meets can2: gap -0.035 m"));
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): corridor meets can3: gap -0.03 m"));
  EXPECT_EQ(messages.size(), 2u) << joined(messages);
}

TEST(PlanCheckerV2, GroupPushTakesTheCarriedObjectsOffTheTerritory) {
  const json scenario = group_scenario();
  json later = out_push(push("can2", 0.0, 0.0, {0.055, 0.03}, 0.3, 0.22, {{0.39, 0.0}, {0.055, 0.03}}, {0.535, 0.03},
                             {0.39, 0.03}));
  const auto messages = check_plan(scenario, plan_v2({can1_group_push(), later}));
  EXPECT_TRUE(HasMessage(messages, "push 1 (can2): object was already pushed out"));
  EXPECT_TRUE(HasMessage(check_plan(scenario, plan_v2({can1_group_push({"can2"})})),
                         "plan: outcome 'cleared' but 1 objects remain: can3"));
}

TEST(PlanCheckerV2, CatchesCarriedIdsThatAreNotOtherObjectsOnTheTerritory) {
  const json scenario = group_scenario();
  EXPECT_TRUE(HasMessage(check_plan(scenario, plan_v2({can1_group_push({"can2", "can3", "ghost"})})),
                         "push 0 (can1): carried ghost: unknown object"));
  EXPECT_TRUE(HasMessage(check_plan(scenario, plan_v2({can1_group_push({"can2", "can3", "can1"})})),
                         "push 0 (can1): carried lists the pushed object itself"));
  EXPECT_TRUE(HasMessage(check_plan(scenario, plan_v2({can1_group_push({"can2", "can3", "can2"})})),
                         "push 0 (can1): carried lists can2 twice"));
}

// ------------------------------------------------ version 2: relocations

TEST(PlanCheckerV2, CatchesRelocationFinalDiscOutside) {
  // d = 0.48: the disc at (-0.2, 0.48) reaches 0.015 m past the top edge.
  const json plan = plan_v2({can1_relocation(0.48, {-0.2, 0.335})}, "impossible", {remaining_entry("can1", "no_path")});
  const auto messages = check_plan(square_scenario(relocated_can()), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): relocation final disc leaves the territory: margin -0.015 m");
}

TEST(PlanCheckerV2, CatchesRelocationFinalDiscOverlappingAnotherObject) {
  // can2 at (-0.2, 0.3) is 0.015 m beyond the corridor's end, but 0.05 m
  // from the final centre (-0.2, 0.25), where the discs need 0.07.
  const json scenario = square_scenario({object("can1", -0.2, 0.0, 0.035), object("can2", -0.2, 0.3, 0.035)});
  const json plan = plan_v2({can1_relocation()}, "impossible",
                            {remaining_entry("can1", "no_clear_corridor"), remaining_entry("can2", "no_path")});
  const auto messages = check_plan(scenario, plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): relocation final disc meets can2: gap -0.02 m");
}

TEST(PlanCheckerV2, CatchesRelocationCorridorBlocked) {
  // can2 at (-0.1, 0.15) is 0.1 m off the axis, inside the 0.11 m half-width.
  const json scenario = square_scenario({object("can1", -0.2, 0.0, 0.035), object("can2", -0.1, 0.15, 0.035)});
  const json plan = plan_v2({can1_relocation()}, "impossible",
                            {remaining_entry("can1", "no_clear_corridor"), remaining_entry("can2", "no_path")});
  const auto messages = check_plan(scenario, plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): corridor meets can2: gap -0.035 m");
}

TEST(PlanCheckerV2, RelocationCorridorEndsAtTheDistance) {
  // can2 at (-0.2, 0.4) would block a push out of can1 upwards, but not a
  // move of 0.25 m: the corridor ends 0.15 m before it, the final disc 0.08.
  const json scenario = square_scenario({object("can1", -0.2, 0.0, 0.035), object("can2", -0.2, 0.4, 0.035)});
  const json plan = plan_v2({can1_relocation()}, "impossible",
                            {remaining_entry("can1", "no_clear_corridor"), remaining_entry("can2", "no_path")});
  EXPECT_TRUE(IsValid(check_plan(scenario, plan)));
}

TEST(PlanCheckerV2, LaterPushesSeeTheRelocatedObjectWhereItWasLeft) {
  // Moved only 0.1 m down, can2 at (0.35, -0.1) still lies in can1's
  // corridor, and the robot ended at (0.35, 0.045).
  const json relocation_push = can2_relocation(0.1);
  const json plan =
      plan_v2({relocation_push, unblocked_can1_out()}, "impossible", {remaining_entry("can2", "no_path")});
  const auto messages = check_plan(unblocking_scenario(), plan);
  EXPECT_TRUE(HasMessage(messages, "push 1 (can1): corridor meets can2: gap -0.035 m"));
  EXPECT_TRUE(HasMessage(messages,
                         "push 1 (can1): path starts at (0.35, -0.055), not at the robot position (0.35, 0.045)"));
}

TEST(PlanCheckerV2, CatchesRobotFinalManeuverAreaOutside) {
  // At (-0.2, -0.4) the robot's F_MR reaches 0.01 m past the bottom edge;
  // its circumscribed circle (0.099247 m) is still inside.
  const json plan = plan_v2({can1_relocation(0.25, {-0.2, -0.4}), relocated_can1_out({{-0.2, -0.4}, {-0.2, 0.105}})});
  const auto messages = check_plan(square_scenario(relocated_can()), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): F_MR at robot_final leaves the territory: margin -0.01 m");
}

TEST(PlanCheckerV2, CatchesRelocationRobotFinalOffTheAxisOrAhead) {
  const json scenario = square_scenario(relocated_can());
  EXPECT_TRUE(HasMessage(check_plan(scenario, plan_v2({can1_relocation(0.25, {-0.19, 0.105})}, "impossible",
                                                      {remaining_entry("can1", "no_path")})),
                         "push 0 (can1): robot_final (-0.19, 0.105) is off the axis by 0.01 m"));
  EXPECT_TRUE(HasMessage(check_plan(scenario, plan_v2({can1_relocation(0.25, {-0.2, 0.3})}, "impossible",
                                                      {remaining_entry("can1", "no_path")})),
                         "push 0 (can1): robot_final (-0.2, 0.3) is not behind object_final along the push"));
}

TEST(PlanCheckerV2, CatchesCorridorLengthOtherThanTheDistance) {
  json plan = plan_v2({can1_relocation(), relocated_can1_out()});
  plan["pushes"][0]["corridor"]["length"] = 0.3;
  const auto messages = check_plan(square_scenario(relocated_can()), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): corridor length 0.3 m, expected the distance 0.25 m");
}

TEST(PlanCheckerV2, CatchesObjectFinalOtherThanTheDistanceAlongThePush) {
  json plan = plan_v2({can1_relocation(), relocated_can1_out()});
  plan["pushes"][0]["distance"] = 0.3;
  plan["pushes"][0]["corridor"]["length"] = 0.3;
  const auto messages = check_plan(square_scenario(relocated_can()), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): object_final (-0.2, 0.25) is 0.05 m from c + d u = (-0.2, 0.3)");
}

TEST(PlanCheckerV2, ChecksTheRelocationsStartPlaceAndPath) {
  json plan = plan_v2({can1_relocation(), relocated_can1_out()});
  plan["pushes"][0]["start"] = {-0.2, -0.14};
  plan["pushes"][0]["path"] = {{0.0, 0.0}, {-0.2, -0.14}};
  const auto messages = check_plan(square_scenario(relocated_can()), plan);
  EXPECT_TRUE(HasMessage(messages,
                         "push 0 (can1): start (-0.2, -0.14) is 0.005 m from c - u(r + R_MR) = (-0.2, -0.145)"));
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): path segment 0 meets can1"));
}

// ------------------------------------------------ version 2: kinds and keys

TEST(PlanCheckerV2, CatchesCarriedOnAPushThatIsNoGroupPush) {
  json plan = plan_v2({can1_relocation(), relocated_can1_out()});
  plan["pushes"][0]["carried"] = {"can2"};
  plan["pushes"][1]["carried"] = {"can2"};
  const auto messages = check_plan(square_scenario(relocated_can()), plan);
  EXPECT_TRUE(HasMessage(messages, "push 0 (can1): carried is only for group pushes, not 'relocate'"));
  EXPECT_TRUE(HasMessage(messages, "push 1 (can1): carried is only for group pushes, not 'out'"));
  EXPECT_EQ(messages.size(), 2u) << joined(messages);
}

TEST(PlanCheckerV2, CatchesGroupPushWithoutCarriedObjects) {
  json plan = plan_v2({can1_group_push()});
  plan["pushes"][0].erase("carried");
  EXPECT_TRUE(HasMessage(check_plan(group_scenario(), plan), "push 0 (can1): carried is missing"));
  plan["pushes"][0]["carried"] = json::array();
  EXPECT_TRUE(HasMessage(check_plan(group_scenario(), plan), "push 0 (can1): carried is empty"));
  plan["pushes"][0]["carried"] = "can2";
  EXPECT_TRUE(HasMessage(check_plan(group_scenario(), plan), "push 0 (can1): carried is not an array"));
  plan["pushes"][0]["carried"] = {"can2", 3};
  EXPECT_TRUE(HasMessage(check_plan(group_scenario(), plan), "push 0 (can1): carried[1] is not a string"));
}

TEST(PlanCheckerV2, CatchesDistanceOnAPushThatIsNoRelocation) {
  json plan = plan_v2({can1_group_push()});
  plan["pushes"][0]["distance"] = 0.2;
  const auto messages = check_plan(group_scenario(), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): distance is only for relocate pushes, not 'group'");
}

TEST(PlanCheckerV2, CatchesRelocationWithoutAPositiveDistance) {
  json plan = plan_v2({can1_relocation(), relocated_can1_out()});
  plan["pushes"][0].erase("distance");
  EXPECT_TRUE(HasMessage(check_plan(square_scenario(relocated_can()), plan), "push 0 (can1): distance is missing"));
  plan["pushes"][0]["distance"] = -0.25;
  EXPECT_TRUE(HasMessage(check_plan(square_scenario(relocated_can()), plan),
                         "push 0 (can1): distance -0.25 m is not positive"));
  plan["pushes"][0]["distance"] = 0;
  EXPECT_TRUE(HasMessage(check_plan(square_scenario(relocated_can()), plan),
                         "push 0 (can1): distance 0 m is not positive"));
  plan["pushes"][0]["distance"] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(HasMessage(check_plan(square_scenario(relocated_can()), plan), "push 0 (can1): distance is not finite"));
}

TEST(PlanCheckerV2, UnreadableRelocationLeavesItsObjectOnTheTerritory) {
  json plan = plan_v2({can1_relocation()}, "impossible", {remaining_entry("can1", "no_path")});
  plan["pushes"][0].erase("distance");
  const auto messages = check_plan(square_scenario(relocated_can()), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): distance is missing");
}

TEST(PlanCheckerV2, CatchesUnknownOrMissingKind) {
  json plan = plan_v2({can1_group_push()});
  plan["pushes"][0]["kind"] = "shove";
  EXPECT_TRUE(HasMessage(check_plan(group_scenario(), plan), "push 0 (can1): unknown kind 'shove'"));
  plan["pushes"][0].erase("kind");
  EXPECT_TRUE(HasMessage(check_plan(group_scenario(), plan), "push 0 (can1): kind is missing"));
  plan["pushes"][0]["kind"] = 1;
  EXPECT_TRUE(HasMessage(check_plan(group_scenario(), plan), "push 0 (can1): kind is not a string"));
}

TEST(PlanCheckerV2, VersionOneKnowsNoKindCarriedOrDistance) {
  json plan = one_object_circle_plan();
  plan["pushes"][0]["kind"] = "out";
  const auto messages = check_plan(circle_scenario({circle_can1()}), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "push 0 (can1): unknown key 'kind' in version 1");
  plan["pushes"][0]["carried"] = {"can2"};
  plan["pushes"][0]["distance"] = 0.1;
  const auto more = check_plan(circle_scenario({circle_can1()}), plan);
  EXPECT_TRUE(HasMessage(more, "push 0 (can1): unknown key 'carried' in version 1"));
  EXPECT_TRUE(HasMessage(more, "push 0 (can1): unknown key 'distance' in version 1"));
  EXPECT_EQ(more.size(), 3u) << joined(more);
}

TEST(PlanCheckerV2, ExtendedAlgorithmNeedsVersionTwo) {
  json plan = one_object_circle_plan();
  plan["algorithm"] = "extended";
  const auto messages = check_plan(circle_scenario({circle_can1()}), plan);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0], "plan: unknown algorithm 'extended'");
}

TEST(PlanCheckerV2, VersionTwoPlansTooReportNonFiniteStats) {
  json plan = plan_v2({can1_group_push()});
  plan["stats"]["search_nodes"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(HasMessage(check_plan(group_scenario(), plan), "plan: stats/search_nodes is not finite"));
}

}  // namespace
}  // namespace terraclean::test
