#pragma once
// The environment's settings from Python: the keyword arguments of
// terraclean.envs.TerritoryCleaningEnv, shared by the single and the
// vector environment's bindings.

#include <pybind11/pybind11.h>

#include <vector>

#include "terraclean/env/env.hpp"

namespace terraclean::bindings {

/// Episodes from `scenarios` (a list of Scenario), or, when `generator` is
/// a dict, from terraclean.generate's keyword arguments in it (its seed is
/// replaced by each reset's).
env::ScenarioSource scenario_source(const std::vector<scenario::Scenario>& scenarios, const pybind11::object& generator);

/// EnvConfig from keyword arguments named as its fields (action_mode is
/// "velocity" or "macro"). Raises TypeError naming an unknown key or a
/// value of the wrong type, ValueError naming a bad action mode; ranges are
/// checked when the Env is made.
env::EnvConfig env_config(const pybind11::dict& settings);

}  // namespace terraclean::bindings
