// MacroFailure's names are what Python's info["macro_failure"] shows, and
// the planner's and the skill's reasons keep their own names.

#include "terraclean/env/macro_failure.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace terraclean::env {
namespace {

TEST(EnvMacroFailure, EveryFailureHasItsOwnName) {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(MacroFailure::time_limit); ++k) {
    const auto failure = static_cast<MacroFailure>(k);
    const std::string name(to_string(failure));
    EXPECT_NE(name, "unknown") << k;
    EXPECT_TRUE(names.insert(name).second) << name;
  }
  EXPECT_EQ(to_string(MacroFailure::none), "");
  EXPECT_EQ(to_string(MacroFailure::contacts_spent), "contacts_spent");
}

TEST(EnvMacroFailure, PlannerReasonsKeepTheirNames) {
  for (const auto reason :
       {planning::FailureReason::no_clear_corridor, planning::FailureReason::start_outside,
        planning::FailureReason::start_blocked, planning::FailureReason::no_path,
        planning::FailureReason::not_examined}) {
    EXPECT_EQ(to_string(macro_failure(reason)), planning::to_string(reason));
  }
}

TEST(EnvMacroFailure, SkillFailuresKeepTheirNamesAndOthersAreRefused) {
  for (const auto status : {behavior::SkillStatus::objects_moved, behavior::SkillStatus::approach_timeout,
                            behavior::SkillStatus::push_failed}) {
    EXPECT_EQ(to_string(macro_failure(status)), behavior::to_string(status));
  }
  EXPECT_THROW(macro_failure(behavior::SkillStatus::succeeded), std::invalid_argument);
  EXPECT_THROW(macro_failure(behavior::SkillStatus::running), std::invalid_argument);
}

TEST(EnvMacroFailure, PrintsItsNameAndNoneForNone) {
  std::ostringstream out;
  out << MacroFailure::no_path << ' ' << MacroFailure::none;
  EXPECT_EQ(out.str(), "no_path none");
}

}  // namespace
}  // namespace terraclean::env
