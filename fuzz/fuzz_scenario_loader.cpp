// Fuzz harness for the scenario loader: whatever the bytes, parse_scenario
// either returns a valid scenario or throws ScenarioError, and a scenario it
// accepts writes out and reads back to the same bytes.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/problem.hpp"
#include "terraclean/scenario/validate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terraclean::scenario;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Scenario scenario;
  try {
    scenario = parse_scenario(text, "fuzz");
  } catch (const ScenarioError& error) {
    if (error.problems().empty()) {
      std::fprintf(stderr, "ScenarioError without problems\n");
      std::abort();
    }
    return 0;
  }
  if (!validate(scenario).empty()) {
    std::fprintf(stderr, "parse_scenario accepted an invalid scenario\n");
    std::abort();
  }
  const std::string written = dump_scenario(scenario);
  if (dump_scenario(parse_scenario(written, "fuzz-roundtrip")) != written) {
    std::fprintf(stderr, "round trip changed the scenario:\n%s\n", written.c_str());
    std::abort();
  }
  return 0;
}
