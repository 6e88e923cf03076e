// Every validation rule of the scenario format (docs/formats.md, "Scenario"),
// each with a failing case (one change to a valid scenario) that names the
// JSON path, the rule and the value.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "scenario_fixtures.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/problem.hpp"
#include "terraclean/scenario/validate.hpp"

namespace terraclean::scenario {
namespace {

using Json = nlohmann::ordered_json;

struct RuleCase {
  const char* name;
  std::function<void(Json&)> change;
  const char* path;      // expected JSON path of the first problem
  const char* rule;      // expected words in its rule
  const char* value;     // expected words in its value ("" = any)
};

std::vector<Problem> problems_of(const Json& document) {
  try {
    scenario_from_json(document, "case.json");
  } catch (const ScenarioError& error) {
    return error.problems();
  }
  return {};
}

const RuleCase kCases[] = {
    {"non_positive_radius", [](Json& j) { j["objects"][0]["radius"] = -0.1; }, "/objects/0/radius", "must be > 0",
     "-0.1"},
    {"zero_line_width", [](Json& j) { j["line_width"] = 0; }, "/line_width", "must be > 0", "0"},
    {"non_positive_footprint", [](Json& j) { j["robot"]["footprint"]["width"] = -1; }, "/robot/footprint/width",
     "must be > 0", "-1"},
    {"non_positive_box_size", [](Json& j) { j["objects"][1]["size"] = {0.07, 0.0}; }, "/objects/1/size/1",
     "must be > 0", "0"},
    {"negative_friction", [](Json& j) { j["physics"]["floor_friction"] = -0.2; }, "/physics/floor_friction",
     "must be >= 0", "-0.2"},
    {"zero_time_step", [](Json& j) { j["physics"]["time_step"] = 0; }, "/physics/time_step", "must be > 0", "0"},
    {"territory_radius", [](Json& j) { j["territory"]["circle"]["radius"] = 0; }, "/territory/circle/radius",
     "must be > 0", "0"},
    {"non_convex_polygon",
     [](Json& j) { j["territory"] = {{"polygon", {{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}}}}; },
     "/territory/polygon", "convex", ""},
    {"self_intersecting_polygon",
     [](Json& j) { j["territory"] = {{"polygon", {{-1, -1}, {1, 1}, {1, -1}, {-1, 1}}}}; }, "/territory/polygon",
     "intersect", ""},
    {"degenerate_polygon", [](Json& j) { j["territory"] = {{"polygon", {{-1, 0}, {0, 0}, {1, 0}}}}; },
     "/territory/polygon", "degenerate", ""},
    {"too_short_polygon", [](Json& j) { j["territory"] = {{"polygon", {{-1, 0}, {1, 0}}}}; }, "/territory/polygon",
     "at least 3", ""},
    {"both_territories", [](Json& j) { j["territory"]["polygon"] = {{-1, -1}, {1, -1}, {0, 1}}; }, "/territory",
     "exactly one", ""},
    {"duplicate_id", [](Json& j) { j["objects"][1]["id"] = "can1"; }, "/objects/1/id", "must be unique",
     "\"can1\""},
    {"empty_id", [](Json& j) { j["objects"][1]["id"] = ""; }, "/objects/1/id", "must not be empty", ""},
    {"centre_outside", [](Json& j) { j["objects"][0]["position"] = {0.6, 0.0}; }, "/objects/0/position",
     "inside the territory", "[0.6, 0]"},
    {"circles_overlap", [](Json& j) { j["objects"].push_back({{"id", "can2"}, {"position", {0.28, 0.1}}, {"radius", 0.035}}); },
     "/objects/2", "must not overlap /objects/0 (\"can1\")", "apart"},
    {"box_overlaps_circle",
     [](Json& j) { j["objects"].push_back({{"id", "can2"}, {"position", {-0.2, 0.26}}, {"radius", 0.035}}); },
     "/objects/2", "must not overlap /objects/1 (\"box1\")", ""},
    {"boxes_overlap",
     [](Json& j) {
       j["objects"].push_back({{"id", "box2"}, {"position", {-0.14, 0.2}}, {"radius", 0.05}, {"shape", "box"},
                               {"size", {0.07, 0.07}}, {"angle", 0.0}});
     },
     "/objects/2", "must not overlap /objects/1 (\"box1\")", ""},
    {"robot_overlaps_object", [](Json& j) { j["objects"][0]["position"] = {0.09, 0.0}; }, "/robot/pose",
     "must not overlap /objects/0", ""},
    {"robot_outside", [](Json& j) { j["robot"]["pose"] = {0.45, 0.0, 0.0}; }, "/robot/pose",
     "body must lie inside the territory", "outside"},
    {"footprint_too_large", [](Json& j) { j["robot"]["footprint"] = {{"length", 0.2}, {"width", 0.2}}; },
     "/robot/footprint", "<= maneuver_radius", ""},
    {"box_radius_too_small", [](Json& j) { j["objects"][1]["radius"] = 0.04; }, "/objects/1/radius",
     "half the box diagonal", "0.04"},
    {"unknown_top_key", [](Json& j) { j["colour"] = "red"; }, "/colour", "unknown key", "\"red\""},
    {"unknown_nested_key", [](Json& j) { j["robot"]["footprint"]["height"] = 0.1; }, "/robot/footprint/height",
     "unknown key", "0.1"},
    {"wrong_format", [](Json& j) { j["format"] = "terraclean-plan"; }, "/format", "terraclean-scenario",
     "\"terraclean-plan\""},
    {"wrong_version", [](Json& j) { j["version"] = 2; }, "/version", "must be 1", "2"},
    {"wrong_type", [](Json& j) { j["line_width"] = "wide"; }, "/line_width", "must be a number", "\"wide\""},
    {"missing_required", [](Json& j) { j["robot"].erase("maneuver_radius"); }, "/robot/maneuver_radius",
     "is required", ""},
    {"bad_shape", [](Json& j) { j["objects"][0]["shape"] = "triangle"; }, "/objects/0/shape", "\"circle\" or \"box\"",
     "\"triangle\""},
    {"size_on_circle", [](Json& j) { j["objects"][0]["size"] = {0.05, 0.05}; }, "/objects/0/size", "boxes only", ""},
    {"marker_too_large", [](Json& j) { j["robot"]["marker_size"] = 0.14; }, "/robot/marker_size", "fit on the footprint",
     "0.14"},
    {"marker_below_the_floor", [](Json& j) { j["robot"]["marker_height"] = -0.1; }, "/robot/marker_height",
     "must be >= 0", "-0.1"},
    {"marker_height_not_a_number", [](Json& j) { j["robot"]["marker_height"] = "high"; }, "/robot/marker_height",
     "must be a number", "\"high\""},
};

class ValidationRule : public testing::TestWithParam<RuleCase> {};

TEST_P(ValidationRule, FailingCaseNamesPathRuleAndValue) {
  const RuleCase& c = GetParam();
  Json document = test::valid_scenario_json();
  c.change(document);
  const std::vector<Problem> problems = problems_of(document);
  ASSERT_FALSE(problems.empty()) << "no problem reported for " << c.name;
  bool found = false;
  for (const Problem& p : problems) {
    found = found || (p.path == c.path && p.rule.find(c.rule) != std::string::npos &&
                      p.value.find(c.value) != std::string::npos);
  }
  EXPECT_TRUE(found) << "expected " << c.path << ": ..." << c.rule << "..., got ..." << c.value
                     << "...; first problem: " << problems.front().message();
}

INSTANTIATE_TEST_SUITE_P(AllRules, ValidationRule, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<RuleCase>& param_info) { return std::string(param_info.param.name); });

TEST(Validation, PassingCaseHasNoProblems) {
  EXPECT_TRUE(problems_of(test::valid_scenario_json()).empty());
}

TEST(Validation, PassingCasesAtTheEdgeOfEachRule) {
  Json touching = test::valid_scenario_json();  // circles touching: not overlapping
  touching["objects"].push_back({{"id", "can2"}, {"position", {0.32, 0.1}}, {"radius", 0.035}});
  EXPECT_TRUE(problems_of(touching).empty());

  Json on_line = test::valid_scenario_json();  // centre exactly on the boundary counts as inside
  on_line["objects"][0]["position"] = {0.5, 0.0};
  EXPECT_TRUE(problems_of(on_line).empty());

  Json clockwise = test::valid_scenario_json();  // either orientation
  clockwise["territory"] = {{"polygon", {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}}};
  EXPECT_TRUE(problems_of(clockwise).empty());

  Json exact_footprint = test::valid_scenario_json();  // circumradius == R_MR
  exact_footprint["robot"]["footprint"] = {{"length", 0.132}, {"width", 0.176}};
  exact_footprint["robot"]["maneuver_radius"] = 0.11;
  EXPECT_TRUE(problems_of(exact_footprint).empty());

  Json defaults = Json::parse(R"({"territory": {"circle": {"center": [0, 0], "radius": 1}},
                                  "robot": {"pose": [0, 0, 0], "maneuver_radius": 0.11}, "objects": []})");
  EXPECT_TRUE(problems_of(defaults).empty());
}

TEST(Validation, NonFiniteNumbersFromTheApiAreNamed) {
  Scenario scenario = parse_scenario(test::valid_scenario_json().dump());
  scenario.objects[0].radius = std::numeric_limits<double>::quiet_NaN();
  scenario.robot.pose.heading = std::numeric_limits<double>::infinity();
  const std::vector<Problem> problems = validate(scenario);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].message(), "/robot/pose: must be a finite number, got Infinity");
  EXPECT_EQ(problems[1].message(), "/objects/0/radius: must be a finite number, got NaN");
}

TEST(Validation, EveryProblemIsListedNotOnlyTheFirst) {
  Json document = test::valid_scenario_json();
  document["objects"][0]["radius"] = -1;
  document["line_width"] = -1;
  document["extra"] = 1;
  try {
    scenario_from_json(document, "many.json");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.problems().size(), 3u);
    const std::string text = error.what();
    EXPECT_NE(text.find("many.json: /objects/0/radius: must be > 0, got -1"), std::string::npos) << text;
    EXPECT_NE(text.find("many.json: /line_width: must be > 0, got -1"), std::string::npos) << text;
    EXPECT_NE(text.find("many.json: /extra: unknown key, got 1"), std::string::npos) << text;
  }
}

TEST(Validation, IdsAreQuotedAsJsonInMessages) {
  Json document = test::valid_scenario_json();
  document["objects"][0]["id"] = "a\"\nb";
  document["objects"][1]["id"] = "a\"\nb";
  const std::vector<Problem> problems = problems_of(document);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].value, "\"a\\\"\\nb\"");
  EXPECT_EQ(problems[0].message().find('\n'), std::string::npos);
}

TEST(Validation, AMissingFieldDoesNotAlsoReportBogusRelations) {
  Json document = test::valid_scenario_json();
  document["objects"][0].erase("position");  // would default to the robot's position
  const std::vector<Problem> problems = problems_of(document);
  ASSERT_EQ(problems.size(), 1u) << problems.back().message();
  EXPECT_EQ(problems[0].path, "/objects/0/position");
}

TEST(Validation, ManyObjectsAreCheckedForOverlapWithoutMissingAPair) {
  // A 40 x 40 grid of touching-free cans plus one overlapping pair far apart in the list.
  Scenario scenario = parse_scenario(test::valid_scenario_json().dump());
  scenario.territory = geometry::ConvexRegion::square({0.0, 0.0}, 10.0);
  scenario.objects.clear();
  for (int i = 0; i < 40; ++i) {
    for (int k = 0; k < 40; ++k) {
      Object object;
      object.id = "o" + std::to_string(i * 40 + k);
      object.position = {-4.0 + 0.2 * i, 0.5 + 0.1 * k};
      scenario.objects.push_back(object);
    }
  }
  EXPECT_TRUE(validate(scenario).empty());
  Object late;
  late.id = "late";
  late.position = scenario.objects[5].position + geometry::Vec2(0.05, 0.0);
  scenario.objects.push_back(late);
  const std::vector<Problem> problems = validate(scenario);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "/objects/1600");
  EXPECT_NE(problems[0].rule.find("/objects/5"), std::string::npos);
}

}  // namespace
}  // namespace terraclean::scenario
