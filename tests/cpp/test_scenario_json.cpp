// Reading and writing the scenario format: lossless round trips, documented
// defaults, malformed JSON with line and column, canonical bytes.

#include <gtest/gtest.h>

#include "scenario_fixtures.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/json_layout.hpp"
#include "terraclean/scenario/problem.hpp"

namespace terraclean::scenario {
namespace {

using Json = nlohmann::ordered_json;

Problem only_problem(std::string_view text) {
  try {
    parse_scenario(text, "bad.json");
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.problems().size(), 1u) << error.what();
    return error.problems().front();
  }
  ADD_FAILURE() << "expected ScenarioError for: " << text;
  return {};
}

TEST(ScenarioJson, RoundTripIsLosslessToTheBit) {
  GeneratorOptions options;
  options.objects = 30;
  options.radius_min = 0.02;
  options.radius_max = 0.05;
  options.seed = 7;
  Scenario original = generate(options);
  original.robot.pose.heading = 0.1 + 0.2;  // not representable in few digits
  original.physics.time_step = 1.0 / 60.0;
  original.objects[3].shape = ObjectShape::box;
  original.objects[3].size = {original.objects[3].radius, original.objects[3].radius};
  original.objects[3].angle = 1.0 / 3.0;

  const std::string text = dump_scenario(original);
  const Scenario read = parse_scenario(text);
  EXPECT_EQ(dump_scenario(read), text);
  EXPECT_EQ(read.robot.pose.heading, original.robot.pose.heading);
  EXPECT_EQ(read.physics.time_step, original.physics.time_step);
  EXPECT_EQ(read.objects[3].angle, original.objects[3].angle);
  EXPECT_EQ(read.objects[3].shape, ObjectShape::box);
  ASSERT_EQ(read.objects.size(), original.objects.size());
  for (std::size_t i = 0; i < read.objects.size(); ++i) {
    EXPECT_EQ(read.objects[i].position, original.objects[i].position);
    EXPECT_EQ(read.objects[i].radius, original.objects[i].radius);
    EXPECT_EQ(read.objects[i].id, original.objects[i].id);
  }
}

TEST(ScenarioJson, MarkerHeightIsWrittenOnlyWhenSet) {
  // Files from before marker_height keep their bytes: it is written only
  // when not 0, and read back to the bit when it is.
  Scenario flat = generate(GeneratorOptions{});
  const std::string flat_text = dump_scenario(flat);
  EXPECT_EQ(flat_text.find("marker_height"), std::string::npos);
  EXPECT_EQ(parse_scenario(flat_text).robot.marker_height, 0.0);
  Scenario raised = flat;
  raised.robot.marker_height = 0.1 + 0.02;
  const std::string raised_text = dump_scenario(raised);
  EXPECT_NE(raised_text.find("\"marker_height\": 0.12000000000000001"), std::string::npos) << raised_text;
  const Scenario read = parse_scenario(raised_text);
  EXPECT_EQ(read.robot.marker_height, raised.robot.marker_height);
  EXPECT_EQ(dump_scenario(read), raised_text);
}

TEST(ScenarioJson, PolygonTerritoryIsStoredCounterClockwise) {
  Json document = test::valid_scenario_json();
  document["territory"] = {{"polygon", {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}}};  // clockwise
  const Scenario scenario = scenario_from_json(document, "cw.json");
  EXPECT_GT(scenario.territory.area(), 0.0);
  const Json written = scenario_to_json(scenario);
  const auto& v = written["territory"]["polygon"];
  const double signed_area2 = [&] {
    double sum = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto& a = v[i];
      const auto& b = v[(i + 1) % v.size()];
      sum += a[0].get<double>() * b[1].get<double>() - b[0].get<double>() * a[1].get<double>();
    }
    return sum;
  }();
  EXPECT_GT(signed_area2, 0.0);
  EXPECT_EQ(dump_scenario(parse_scenario(dump_scenario(scenario))), dump_scenario(scenario));
}

TEST(ScenarioJson, DocumentedDefaultsFillMissingKeys) {
  const Scenario s = parse_scenario(R"({"territory": {"circle": {"center": [0, 0], "radius": 1}},
      "robot": {"pose": [0.1, 0.2, 0.3], "maneuver_radius": 0.12},
      "objects": [{"position": [0.5, 0], "radius": 0.04}, {"position": [-0.5, 0], "radius": 0.05, "shape": "box"}]})");
  EXPECT_EQ(s.name, "unnamed");
  EXPECT_EQ(s.line_width, 0.05);
  EXPECT_EQ(s.time_limit, 120.0);
  EXPECT_EQ(s.physics.time_step, 1.0 / 60.0);
  EXPECT_EQ(s.robot.footprint.length, 0.15);
  EXPECT_EQ(s.robot.max_speed, 0.35);
  EXPECT_EQ(s.objects[0].id, "o1");
  EXPECT_EQ(s.objects[1].id, "o2");
  EXPECT_EQ(s.objects[0].mass, 0.05);
  EXPECT_NEAR(s.objects[1].size.norm(), 2.0 * 0.05, 1e-15);  // the largest square in its circle
  EXPECT_EQ(s.objects[1].angle, 0.0);
}

TEST(ScenarioJson, MalformedJsonGivesLineAndColumn) {
  const Problem p = only_problem("{\n  \"territory\": {\n    \"circle\": ]\n}");
  EXPECT_EQ(p.path, "line 3, column 15");
  EXPECT_NE(p.rule.find("malformed JSON"), std::string::npos);
  EXPECT_NE(p.rule.find("unexpected ']'"), std::string::npos) << p.rule;
}

TEST(ScenarioJson, NumberTooLargeForADoubleIsMalformedWithItsPlace) {
  const Problem p = only_problem("{\"line_width\":\n   1e999}");
  EXPECT_EQ(p.path, "line 2, column 4");
  EXPECT_NE(p.rule.find("1e999"), std::string::npos) << p.rule;
}

TEST(ScenarioJson, LongValuesAreCutWithoutSplittingAUtf8Sequence) {
  std::string accents;
  for (int k = 0; k < 50; ++k) {
    accents += "\xc3\xa9";  // e acute: two bytes
  }
  for (const std::string& prefix : {std::string(), std::string("x")}) {  // both parities of the cut
    Problem p;
    try {
      parse_scenario("{\"line_width\": \"" + prefix + accents + "\"}", "bad.json");
    } catch (const ScenarioError& error) {
      for (const Problem& problem : error.problems()) {
        if (problem.path == "/line_width") p = problem;
      }
    }
    ASSERT_GE(p.value.size(), 4u) << p.value;
    EXPECT_LE(p.value.size(), 60u) << p.value;
    EXPECT_EQ(p.value.substr(p.value.size() - 3), "...");
    const std::string kept = p.value.substr(0, p.value.size() - 3);
    const unsigned char last = static_cast<unsigned char>(kept.back());
    EXPECT_NE(last, 0xC3U) << "a lead byte without its continuation";
  }
}

TEST(ScenarioJson, EmptyAndNonObjectDocuments) {
  EXPECT_EQ(only_problem("").path, "line 1, column 1");
  EXPECT_NE(only_problem("[1, 2]").rule.find("must be a JSON object"), std::string::npos);
  EXPECT_NE(only_problem("\"text\"").rule.find("must be a JSON object"), std::string::npos);
}

TEST(ScenarioJson, MessageFormatIsFileThenPathRuleAndValue) {
  try {
    parse_scenario(R"({"territory": {"circle": {"center": [0, 0], "radius": 0.5}},
                      "robot": {"pose": [0, 0, 0], "maneuver_radius": 0.11},
                      "objects": [{"id": "a", "position": [0.3, 0], "radius": 0.02},
                                  {"id": "b", "position": [0.3, 0.2], "radius": 0.02},
                                  {"id": "c", "position": [0.3, -0.2], "radius": 0.02},
                                  {"id": "d", "position": [-0.3, 0], "radius": -0.1}]})",
                   "scenario.json");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_STREQ(error.what(), "scenario.json: /objects/3/radius: must be > 0, got -0.1");
    EXPECT_EQ(error.source(), "scenario.json");
  }
}

TEST(JsonLayout, ShortValuesOnOneLineLongOnesExpanded) {
  const Json value = {{"a", {1, 2}}, {"b", std::string(120, 'x')}, {"c", {{"d", 0.5}}}};
  const std::string text = layout_json(value, 40);
  EXPECT_NE(text.find("\"a\": [1, 2]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"c\": {\"d\": 0.5}"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(Json::parse(text), value);
}

}  // namespace
}  // namespace terraclean::scenario
