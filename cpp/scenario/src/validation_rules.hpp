#pragma once
// The validation pass shared by validate() and the JSON reader.

#include <vector>

#include "terraclean/scenario/problem.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::scenario::detail {

/// Which parts were read without a structural problem (a missing field, a
/// wrong type). The rules that relate bodies to each other and to the
/// territory skip the parts that were not, so that a missing field does not
/// also show up as a bogus overlap.
struct ReadParts {
  bool territory = true;
  bool robot = true;
  std::vector<bool> objects;  ///< Empty: all objects were read cleanly.
};

/// Appends the problems of `scenario` to `problems`: value rules (finite
/// numbers, positive sizes, unique ids) for everything, relation rules for
/// the parts in `read`.
void check_scenario(const Scenario& scenario, const ReadParts& read, std::vector<Problem>& problems);

}  // namespace terraclean::scenario::detail
