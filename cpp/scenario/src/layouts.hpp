#pragma once
// The generator's layouts. Each fills in the robot's pose and the objects of
// a scenario whose territory and robot are set, drawing from `rng` only, and
// throws GeneratorError naming the option at fault. The options are checked.

#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::scenario::detail {

/// The robot's pose anywhere its manoeuvre disc fits, then each object by
/// rejection sampling.
void lay_out_uniform(const GeneratorOptions& options, Rng& rng, Scenario& scenario);

}  // namespace terraclean::scenario::detail
