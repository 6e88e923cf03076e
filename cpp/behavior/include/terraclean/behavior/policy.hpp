#pragma once
/// The executive's behaviours by name: what `terraclean simulate --policy
/// NAME`, terraclean.simulate(policy=NAME) and the velocity-mode policies
/// run.
///  - "primitive": the paper's model, Algorithm 3: the nearest object that
///    can be pushed, its corridor turned from T_min until clear, A*;
///  - "extended": beyond the paper: out, group and relocation pushes chosen
///    by estimated time (docs/planning.md, "Beyond the paper"); where no
///    push meets the conditions at all (a locked cluster or ring), up to 12
///    contact pushes in a run (ExecutiveConfig::contact_pushes);
///  - "ordered": a search baseline for speed: the extended policy with its
///    pushes chosen by a look-ahead of three pushes on the kinematic model
///    (ExtendedConfig::lookahead) instead of one;
///  - "cost": Algorithm 3 taking the object of least path plus push length;
///  - "minimal": Algorithm 2's search alone (T_min only), on any layout;
///  - "naive": the NaiveNearest baseline, T_min of the nearest object with
///    none of the paper's checks.

#include <string>
#include <string_view>
#include <vector>

#include "terraclean/behavior/executive.hpp"

namespace terraclean::behavior {

/// The policy names, in the order above.
const std::vector<std::string>& policy_names();

/// `base` with its strategy and planner set for the policy `name`. Throws
/// std::invalid_argument naming the value and the known names.
ExecutiveConfig policy_config(std::string_view name, ExecutiveConfig base = {});

}  // namespace terraclean::behavior
