// The built-in examples: every file in examples/ is compiled in, valid, and
// loadable by name; the layouts show what the paper's figures show.

#include <gtest/gtest.h>

#include <filesystem>

#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/summary.hpp"
#include "terraclean/scenario/validate.hpp"

namespace terraclean::scenario {
namespace {

TEST(Examples, EveryFileIsBuiltInIdenticallyAndValid) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(TERRACLEAN_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".json") {
      continue;
    }
    ++files;
    const std::string name = entry.path().stem().string();
    const Example* example = find_example(name);
    ASSERT_NE(example, nullptr) << name;
    EXPECT_EQ(example->json, read_file(entry.path().string())) << name;
    EXPECT_FALSE(example->description.empty()) << name << " needs a description in examples.cpp";
    const Scenario scenario = load_scenario(name);
    EXPECT_TRUE(validate(scenario).empty()) << name;
    EXPECT_EQ(dump_scenario(scenario), example->json) << name << ".json is not in canonical layout";
  }
  EXPECT_EQ(files, examples().size());
}

TEST(Examples, RequiredExamplesExist) {
  for (const char* name : {"kegelring", "fig7", "fig9", "fig10", "fig12", "bench-push"}) {
    EXPECT_NE(find_example(name), nullptr) << name;
  }
}

TEST(Examples, KegelringMatchesTheContestRules) {
  const Scenario s = load_scenario("kegelring");
  EXPECT_TRUE(s.territory.is_circle());
  EXPECT_DOUBLE_EQ(s.territory.radius(), 0.5);  // 1 m across
  EXPECT_DOUBLE_EQ(s.line_width, 0.05);
  ASSERT_EQ(s.objects.size(), 8u);
  for (const Object& can : s.objects) {
    EXPECT_DOUBLE_EQ(can.radius, 0.035);  // 70 mm across
    EXPECT_LE(can.mass, 0.05);
  }
  EXPECT_DOUBLE_EQ(s.time_limit, 120.0);
}

TEST(Examples, BenchPushBoxesAreFarEnoughApart) {
  const Scenario s = load_scenario("bench-push");
  ASSERT_EQ(s.objects.size(), 10u);
  EXPECT_NEAR(s.territory.area(), 100.0, 1e-9);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_EQ(s.objects[i].shape, ObjectShape::box);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((s.objects[i].position - s.objects[j].position).norm(), 1.5);
    }
  }
}

TEST(Examples, PaperFigureLayoutsAreDenserThanTheGuarantee) {
  for (const char* name : {"fig9", "fig10", "fig12"}) {
    const Scenario s = load_scenario(name);
    EXPECT_LT(smallest_object_gap(s), 2.0 * s.robot.maneuver_radius) << name;
  }
}

TEST(Examples, UnknownNameListsTheExamples) {
  try {
    load_scenario("kegelrin");
    FAIL();
  } catch (const ScenarioError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("kegelrin: no such file"), std::string::npos) << text;
    EXPECT_NE(text.find("kegelring"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace terraclean::scenario
