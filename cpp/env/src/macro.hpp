#pragma once
/// Macro mode's state: the planners behind step_macro(), action_mask() and
/// primitive_action(), and the direction bins.

#include <cstddef>
#include <numbers>
#include <vector>

#include "terraclean/env/env.hpp"
#include "terraclean/planning/planner.hpp"

namespace terraclean::env {

class Env::Macro {
 public:
  explicit Macro(const EnvConfig& config)
      : bins_(config.direction_bins),
        step_(2.0 * std::numbers::pi / static_cast<double>(config.direction_bins)),
        planner_(config.executive.planner),
        primitive_(with_step(config.executive.planner, step_)) {}

  /// The corridor rotation of bin j [rad]: j steps counter-clockwise up to
  /// half a turn, clockwise beyond, computed as the rotating search computes
  /// its rotations (so that primitive_action() and step_macro() agree to
  /// the bit).
  double rotation(std::size_t bin) const {
    if (2 * bin == bins_) {
      return std::numbers::pi;
    }
    return 2 * bin < bins_ ? static_cast<double>(bin) * step_ : -(static_cast<double>(bins_ - bin) * step_);
  }

  /// The bin of a rotation the primitive planner chose.
  std::size_t bin(double rotation) const {
    const long steps = std::lround(rotation / step_);
    const long bins = static_cast<long>(bins_);
    return static_cast<std::size_t>(((steps % bins) + bins) % bins);
  }

  planning::Planner& planner() { return planner_; }
  /// Algorithm 3 (or `search`'s algorithm and order) in steps of one bin.
  planning::Planner& primitive(const planning::PlannerConfig& search) {
    const planning::PlannerConfig wanted = with_step(search, step_);
    const planning::PlannerConfig& held = primitive_.config();
    if (wanted.algorithm != held.algorithm || wanted.order != held.order ||
        wanted.check_preconditions != held.check_preconditions || wanted.grid_resolution != held.grid_resolution) {
      primitive_ = planning::Planner(wanted);
    }
    return primitive_;
  }

 private:
  static planning::PlannerConfig with_step(planning::PlannerConfig config, double step) {
    config.angle_step = step;
    return config;
  }

  std::size_t bins_;
  double step_;
  planning::Planner planner_;    ///< Single candidates, any algorithm.
  planning::Planner primitive_;  ///< Algorithm 3 in steps of one bin.
};

}  // namespace terraclean::env
