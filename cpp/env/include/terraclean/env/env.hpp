#pragma once
/// A reinforcement-learning environment over the simulator, in C++ (no
/// Python here): reset(seed) and step(action), in the `velocity` action mode
/// — normalised left and right wheel speeds held for one control period.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::env {

/// Where episodes come from: one of `scenarios` (picked by the reset seed),
/// or, when `generator` is set, a scenario generated with the reset seed.
struct ScenarioSource {
  std::vector<scenario::Scenario> scenarios;
  std::optional<scenario::GeneratorOptions> generator;
};

/// Episode settings. Rewards are per event; see Env.
struct EnvConfig {
  double control_period = 0.1;      ///< Simulated time of one step [s], a whole number of physics steps.
  std::size_t object_slots = 16;    ///< K: object slots in the observation; extra objects are not observed.
  double removal_reward = 1.0;      ///< For each object that leaves the territory.
  double return_penalty = 1.0;      ///< For each object pushed back in.
  double clear_bonus = 10.0;        ///< When the territory is clear.
  double time_cost = 0.1;           ///< Per simulated second.
  double outside_cost = 1.0;        ///< Per simulated second with the robot's body fully outside.
};

/// The observation vector's layout: one name and bound per entry.
struct ObservationLayout {
  std::vector<std::string> names;
  std::vector<float> low;
  std::vector<float> high;
  std::size_t size() const { return names.size(); }
};

/// What a step returns.
struct StepResult {
  std::vector<float> observation;
  double reward = 0.0;
  bool terminated = false;   ///< The territory is clear.
  bool truncated = false;    ///< The scenario's time limit passed.
  std::size_t removed = 0;   ///< Objects outside the territory now.
  double sim_time = 0.0;     ///< [s].
};

/// Observation (float32, coordinates relative to the territory's bounding-box
/// centre and divided by half its larger side, S):
/// - robot: x, y, cos(heading), sin(heading), forward speed / max_speed,
///   turn rate / max_angular_speed;
/// - K object slots, in scenario order: x, y, radius / S, present (1 while
///   on the territory), signed distance to the boundary / S (negative
///   inside); empty slots are all zero;
/// - territory: 1 for a circle (0 for a polygon), half width / S, half
///   height / S, line width / S.
/// Values are clipped to their bounds in layout().
///
/// Reward per step: removal_reward for each object that left the territory
/// (its circumscribed circle fully outside), minus return_penalty for each
/// that came back in, plus clear_bonus when none is left, minus time_cost and
/// outside_cost times the simulated seconds (the latter while the robot is
/// fully outside).
class Env {
 public:
  /// Throws std::invalid_argument naming the setting if the source is empty
  /// or a setting is out of range.
  Env(ScenarioSource source, const EnvConfig& config = {});
  ~Env();
  Env(Env&&) noexcept;
  Env& operator=(Env&&) noexcept;

  const ObservationLayout& layout() const { return layout_; }
  const EnvConfig& config() const { return config_; }

  /// Starts an episode; the same seed gives the same episode.
  std::vector<float> reset(std::uint64_t seed);
  /// One control period with wheel speeds `left`, `right` in [-1, 1] (times
  /// max_speed; values outside are clipped). reset() must have been called.
  StepResult step(double left, double right);

  /// The current scenario and simulator (after reset).
  const scenario::Scenario& scenario() const;
  const sim::Simulator& simulator() const;

 private:
  std::vector<float> observe() const;
  std::size_t count_outside() const;

  ScenarioSource source_;
  EnvConfig config_;
  ObservationLayout layout_;
  std::optional<scenario::Scenario> scenario_;
  std::unique_ptr<sim::Simulator> simulator_;
  std::vector<bool> outside_;
  int substeps_ = 1;
};

}  // namespace terraclean::env
