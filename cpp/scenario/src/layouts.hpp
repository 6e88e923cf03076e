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

/// A closed ring of cans, the robot outside or inside it, and cans inside it.
void lay_out_ring(const GeneratorOptions& options, Rng& rng, Scenario& scenario);

/// Compact clusters of cans on a triangular lattice, then the robot's pose.
void lay_out_clusters(const GeneratorOptions& options, Rng& rng, Scenario& scenario);

/// The ring's edge gap between neighbouring cans [m], from ring_gap or
/// ring_radius (or the default), for cans of radius_max.
double ring_gap_of(const GeneratorOptions& options);

/// The radius of the circle of the ring's can centres [m].
double ring_radius_of(const GeneratorOptions& options);

}  // namespace terraclean::scenario::detail
