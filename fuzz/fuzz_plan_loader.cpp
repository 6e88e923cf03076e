// Fuzz harness for the plan reader (terraclean render --plan): whatever the
// bytes, parse_plan either returns a plan or throws ScenarioError with its
// problems, and a plan it accepts writes out and reads back to the same bytes.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "terraclean/planning/plan_json.hpp"
#include "terraclean/scenario/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terraclean;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  planning::Plan plan;
  try {
    plan = planning::parse_plan(text, "fuzz");
  } catch (const scenario::ScenarioError& error) {
    if (error.problems().empty()) {
      std::fprintf(stderr, "ScenarioError without problems\n");
      std::abort();
    }
    return 0;
  }
  const std::string written = planning::dump_plan(plan);
  if (planning::dump_plan(planning::parse_plan(written, "fuzz-roundtrip")) != written) {
    std::fprintf(stderr, "round trip changed the plan:\n%s\n", written.c_str());
    std::abort();
  }
  return 0;
}
