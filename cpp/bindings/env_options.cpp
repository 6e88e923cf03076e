#include "env_options.hpp"

#include <functional>
#include <map>
#include <string>

#include "conversions.hpp"
#include "terraclean/behavior/policy.hpp"

namespace terraclean::bindings {
namespace py = pybind11;

env::ScenarioSource scenario_source(const std::vector<scenario::Scenario>& scenarios, const py::object& generator) {
  env::ScenarioSource source;
  source.scenarios = scenarios;
  if (!generator.is_none()) {
    if (!py::isinstance<py::dict>(generator)) {
      throw py::type_error("generator must be a dict of terraclean.generate's keyword arguments, got " +
                           py::repr(generator).cast<std::string>());
    }
    source.generator = generator_options(generator.cast<py::dict>());
  }
  return source;
}

env::EnvConfig env_config(const py::dict& settings) {
  env::EnvConfig config;
  using Setter = std::function<void(const py::handle&)>;
  const auto number = [](double& field) { return Setter([&field](const py::handle& v) { field = v.cast<double>(); }); };
  const auto count = [](std::size_t& field) {
    return Setter([&field](const py::handle& v) { field = v.cast<std::size_t>(); });
  };
  const auto pixels = [](int& field) { return Setter([&field](const py::handle& v) { field = v.cast<int>(); }); };
  const std::map<std::string, Setter> setters{
      {"control_period", number(config.control_period)},
      {"object_slots", count(config.object_slots)},
      {"direction_bins", count(config.direction_bins)},
      {"removal_reward", number(config.removal_reward)},
      {"return_penalty", number(config.return_penalty)},
      {"clear_bonus", number(config.clear_bonus)},
      {"time_cost", number(config.time_cost)},
      {"outside_cost", number(config.outside_cost)},
      {"start_heading_jitter", number(config.start_heading_jitter)},
      {"start_position_jitter", number(config.start_position_jitter)},
      {"image_width", pixels(config.image_width)},
      {"image_height", pixels(config.image_height)},
      {"contact_pushes", count(config.executive.contact_pushes)},
      {"macro_actions",
       [&config](const py::handle& v) {
         const auto kinds = v.cast<std::string>();
         if (kinds != "out" && kinds != "extended") {
           throw py::value_error("macro_actions must be 'out' (v0) or 'extended' (v1), got '" + kinds + "'");
         }
         config.macro_actions = kinds == "extended" ? env::MacroActions::extended : env::MacroActions::out;
       }},
      {"action_mode",
       [&config](const py::handle& v) {
         const auto mode = v.cast<std::string>();
         if (mode != "velocity" && mode != "macro") {
           throw py::value_error("action_mode must be 'velocity' or 'macro', got '" + mode + "'");
         }
         config.action_mode = mode == "macro" ? env::ActionMode::macro : env::ActionMode::velocity;
       }},
  };
  for (const auto& [key_handle, value] : settings) {
    const auto key = key_handle.cast<std::string>();
    const auto setter = setters.find(key);
    if (setter == setters.end()) {
      throw py::type_error("unexpected environment setting '" + key + "'");
    }
    try {
      setter->second(value);
    } catch (const py::cast_error&) {
      throw py::type_error("environment setting " + key + " has the wrong type, got " +
                           py::repr(value).cast<std::string>());
    }
  }
  if (config.macro_actions == env::MacroActions::extended && !settings.contains("contact_pushes")) {
    // As many as the extended policy may make in a run.
    config.executive.contact_pushes = behavior::policy_config("extended").contact_pushes;
  }
  return config;
}

}  // namespace terraclean::bindings
