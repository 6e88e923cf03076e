#pragma once
/// A reinforcement-learning environment over the simulator, in C++ (no
/// Python here): reset(seed) and step(action), in two action modes:
/// `velocity` (normalised left and right wheel speeds held for one control
/// period) and `macro` (push object slot k along direction bin j: the
/// executive's whole push skill in one step).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "terraclean/behavior/executive.hpp"
#include "terraclean/env/macro_failure.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/rng.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::render {
class ObservationImage;
}  // namespace terraclean::render

namespace terraclean::env {

/// Where episodes come from: one of `scenarios` (picked by the reset seed),
/// or, when `generator` is set, a scenario generated with the reset seed.
struct ScenarioSource {
  std::vector<scenario::Scenario> scenarios;
  std::optional<scenario::GeneratorOptions> generator;
};

/// What an action is.
enum class ActionMode {
  velocity,  ///< Box(2): left and right wheel speeds in [-1, 1].
  macro,     ///< Discrete(K D): push object slot k = a / D along direction bin j = a % D.
};

/// Macro mode: what the actions push.
enum class MacroActions {
  /// TerritoryCleaningMacro-v0: K D actions, out pushes under the paper's
  /// Conditions 1-3.
  out,
  /// TerritoryCleaningMacro-v1: K D (R + 2) actions in R + 2 kinds, action
  /// a = (slot (R + 2) + kind) D + bin: kind 0 out or group pushes under the
  /// extended planner's conditions; kinds 1..R relocations by 0.25, 0.5, 1
  /// and 3 R_MR (R = 4, v1's own; src/macro.hpp), for objects with no out
  /// push; kind R + 1 contact pushes, with none of the conditions checked,
  /// only where no out or group push exists and at most
  /// executive.contact_pushes times an episode.
  extended,
};

/// Episode settings. Rewards are per event; see Env.
struct EnvConfig {
  ActionMode action_mode = ActionMode::velocity;
  double control_period = 0.1;      ///< Simulated time of one step [s], a whole number of physics steps.
  std::size_t object_slots = 16;    ///< K: object slots in the observation; extra objects are not observed.
  double removal_reward = 1.0;      ///< For each object that leaves the territory.
  double return_penalty = 1.0;      ///< For each object pushed back in.
  double clear_bonus = 10.0;        ///< When the territory is clear.
  double time_cost = 0.1;           ///< Per simulated second.
  double outside_cost = 1.0;        ///< Per simulated second with the robot's body fully outside.
  /// D, macro mode: direction bins. Bin j turns the object's minimal
  /// corridor T_min by j * 360 / D degrees counter-clockwise; bin 0 is T_min.
  std::size_t direction_bins = 8;
  /// Macro mode: which pushes the actions make.
  MacroActions macro_actions = MacroActions::out;
  /// Macro mode: the planner (corridors, start places, A*) and the push skill.
  behavior::ExecutiveConfig executive;
  /// The start pose each episode gets from its seed: the heading turned by
  /// up to this much either way [rad] (default: any heading) ...
  double start_heading_jitter = 3.141592653589793;
  /// ... and the position moved by up to this much [m], where the robot's
  /// circle stays inside and clear of the objects (else it stays put).
  double start_position_jitter = 0.02;
  int image_width = 96;             ///< Size of image() [px].
  int image_height = 96;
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
  bool truncated = false;    ///< The scenario's time limit passed, or (macro mode) no action can push.
  /// Why truncated: "time_limit", or "nothing_pushable" (macro mode: no
  /// action's push meets Conditions 1-3, with the robot where paths can
  /// start); "" when not truncated.
  std::string truncation;
  std::size_t removed = 0;   ///< Objects outside the territory now.
  double sim_time = 0.0;     ///< [s].
  /// Macro mode: why the macro failed (none when it pushed): a condition
  /// that does not hold, why an extended action is not open, or how the
  /// skill failed.
  MacroFailure macro_failure = MacroFailure::none;
  double planning_seconds = 0.0;  ///< Macro mode: wall-clock time spent planning this step [s].
  double physics_seconds = 0.0;   ///< Macro mode: time spent in control and physics this step [s, wall clock].
  std::size_t physics_steps = 0;  ///< Simulator steps taken this step.
  double path_length = 0.0;       ///< Distance the robot's centre travelled this episode so far [m].
  std::size_t pushes_attempted = 0;  ///< Macro mode, this episode so far: macros whose Conditions 1-3 held.
  std::size_t pushes_succeeded = 0;  ///< Macro mode, this episode so far: those that pushed their object out (or, relocating, to its target).
  std::size_t contact_pushes = 0;    ///< Macro mode, this episode so far: contact pushes made.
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
  /// Velocity mode: one control period with wheel speeds `left`, `right` in
  /// [-1, 1] (times max_speed; values outside are clipped, NaN counts as 0).
  /// reset() must have been called; throws std::logic_error in macro mode.
  StepResult step(double left, double right);

  /// Macro mode: K D actions (K D (R + 2) with MacroActions::extended); 0
  /// in velocity mode.
  std::size_t action_count() const;
  /// Macro mode: pushes object slot action / D along direction bin
  /// action % D: the first corridor of the bin's sector (the rotations
  /// nearest j * 360 / D degrees from T_min, at the executive's angle step)
  /// that meets Conditions 1-3, in the rotating search's order. The robot
  /// follows the path to the start place, turns to the push heading and
  /// pushes, and the push ends, fails, or the time limit passes. When no
  /// corridor of the sector works, the robot stands still for one control
  /// period and the step reports why in macro_failure. Afterwards, where no
  /// path can start from the robot's place, it backs away (as the
  /// executive does); and when then no action can push, the episode is
  /// truncated with truncation "nothing_pushable". Throws std::out_of_range
  /// for an action outside [0, action_count()), std::logic_error in
  /// velocity mode. With MacroActions::extended, the kind of the action
  /// says which push: out or group (of the sector's rotations that meet the
  /// extended planner's conditions, the one of least estimated time, rather
  /// than the first), a relocation by its distance along the first heading
  /// of the bin's sector (the planner's relocation headings nearest
  /// j * 360 / D degrees) that meets the conditions, or a contact push along
  /// the bin's centre, T_min turned by j * 360 / D degrees.
  /// Rewards credit a relocation only through the removals that follow.
  StepResult step_macro(std::size_t action);
  /// Macro mode: K D flags, 1 exactly where step_macro() would push: the
  /// slot's object is on the territory and a corridor of the bin's sector
  /// meets Conditions 1-3. Kept until the next step, which uses the same
  /// pushes. When none would push, every present object's actions (so that
  /// a masked policy always has one; the episode has then ended).
  std::vector<std::uint8_t> action_mask();
  /// Macro mode: the action the paper's model (Algorithm 3, at the
  /// executive's angle step) would choose now: the bin whose sector holds
  /// its push, which that action then makes; nullopt when no object can be
  /// pushed.
  std::optional<std::size_t> primitive_action();
  /// The same with another algorithm, object order or precondition check:
  /// the model's variants (`search`'s angle step is the executive's). With
  /// the extended algorithm and MacroActions::extended, the action of the
  /// push's kind (a relocation's nearest distance), or, where it finds no
  /// push and contact pushes are left, the contact push the executive would
  /// make (the nearest object along T_min); with MacroActions::out, nullopt
  /// for a relocation. Throws planning::PreconditionError as
  /// Planner::next_push does.
  std::optional<std::size_t> primitive_action(const planning::PlannerConfig& search);

  /// One flag per object slot: 1 while its object is on the territory.
  std::vector<std::uint8_t> present() const;

  /// The current state as an image_height x image_width RGB image (3 bytes
  /// per pixel, rows top to bottom): render::ObservationImage, the look of
  /// the pictures fitted into the size. Its territory is drawn on the first
  /// image of an episode.
  std::vector<std::uint8_t> image() const;
  /// image() into `rgb`, which must hold image_height x image_width x 3
  /// bytes (throws std::invalid_argument otherwise).
  void draw_image(std::span<std::uint8_t> rgb) const;

  /// The current scenario and simulator (after reset).
  const scenario::Scenario& scenario() const;
  const sim::Simulator& simulator() const;

 private:
  std::vector<float> observe() const;
  std::size_t count_outside() const;
  void jitter_start(scenario::Rng& rng);
  /// Rewards and episode ends after simulator steps that took `elapsed`
  /// simulated seconds, `outside_time` of them with the robot fully outside.
  void score(StepResult& result, double elapsed, double outside_time);
  /// One simulator step with `command`: counts it in `result`, adds the
  /// time fully outside to `outside_time` [s] and the distance travelled to
  /// the episode's path length.
  void physics_step(const sim::WheelCommand& command, StepResult& result, double& outside_time);
  class Macro;
  /// Throws std::logic_error unless in macro mode and reset.
  void require_macro(const char* what) const;
  /// The planner's view of the simulator now.
  planning::World planning_world(std::vector<scenario::Object>& objects, scenario::Robot& robot) const;
  /// Every action's push at the current state (Macro::examined, without
  /// paths), examined once per state.
  void examine_all();
  /// The candidate sets of the actions on present objects, and their actions.
  void action_sets(std::vector<planning::CandidateSet>& sets, std::vector<std::size_t>& actions) const;
  /// MacroActions::extended: the relocation and contact actions, after the
  /// out actions are in `examined`.
  void examine_extended(const planning::World& world, const scenario::Robot& robot);
  /// True if some action would push now (stops at the first).
  bool any_action_pushes();
  /// MacroActions::extended: a contact push may be made now.
  bool contact_allowed() const;
  /// Backs away while no path can start from the robot's place.
  void recover(StepResult& result, double& outside_time);

  ScenarioSource source_;
  EnvConfig config_;
  ObservationLayout layout_;
  std::optional<scenario::Scenario> scenario_;
  std::unique_ptr<sim::Simulator> simulator_;
  std::vector<bool> outside_;
  int substeps_ = 1;
  double path_length_ = 0.0;
  std::size_t pushes_attempted_ = 0;
  std::size_t pushes_succeeded_ = 0;
  int recoveries_ = 0;         // macro mode: back-aways this episode
  std::size_t contacts_ = 0;   // macro mode: contact pushes this episode
  std::uint64_t version_ = 0;  // changes with every reset and physics step
  std::unique_ptr<Macro> macro_;
  /// This episode's image drawer, made by the first image(); an Env is
  /// used by one thread at a time, so image() may fill it in.
  mutable std::unique_ptr<render::ObservationImage> image_;
};

}  // namespace terraclean::env
