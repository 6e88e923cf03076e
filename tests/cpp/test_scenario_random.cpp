// Whatever the bytes, the loader returns a valid scenario or throws
// ScenarioError with at least one problem: no other exception, no crash.
// (fuzz/ runs the same contract for longer, under sanitizers.)

#include <gtest/gtest.h>

#include <string>

#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/problem.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::scenario {
namespace {

void expect_contract(const std::string& bytes) {
  try {
    parse_scenario(bytes, "random");
  } catch (const ScenarioError& error) {
    ASSERT_FALSE(error.problems().empty());
  } catch (const std::exception& error) {
    FAIL() << "unexpected exception " << error.what() << " for input of " << bytes.size() << " bytes";
  }
}

TEST(ScenarioLoaderContract, RandomBytes) {
  Rng rng(99);
  for (int i = 0; i < 3000; ++i) {
    std::string bytes(rng.below(200), '\0');
    for (char& c : bytes) {
      c = static_cast<char>(rng.below(256));
    }
    expect_contract(bytes);
  }
}

TEST(ScenarioLoaderContract, TruncatedAndCorruptedExamples) {
  Rng rng(5);
  for (const Example& example : examples()) {
    const std::string text(example.json);
    for (std::size_t cut = 0; cut < text.size(); cut += 7) {
      expect_contract(text.substr(0, cut));
    }
    for (int i = 0; i < 300; ++i) {
      std::string corrupted = text;
      corrupted[rng.below(corrupted.size())] = "{}[]\",:-0e9x "[rng.below(13)];
      expect_contract(corrupted);
    }
  }
}

TEST(ScenarioLoaderContract, DeepNestingIsRefusedNotPrinted) {
  expect_contract(std::string(100000, '['));
  expect_contract("{\"objects\": " + std::string(5000, '[') + std::string(5000, ']') + "}");
  // An unknown key's value is quoted in the message: it must not recurse 100000 deep.
  expect_contract("{\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
  try {
    parse_scenario("{\"x\": " + std::string(100, '[') + std::string(100, ']') + "}");
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("nested deeper than 64"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace terraclean::scenario
