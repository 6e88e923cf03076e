#pragma once
/// The paper's Algorithm 3 (or the extended planner) as a live loop: sense
/// the world, ask the planner for the next push, follow the path to the
/// start place, turn to the push heading, push (out, or to a relocation's
/// target), check, repeat; re-plan after every push, and whenever objects
/// moved or a push failed. It sees the world only through Perception and moves the robot only
/// through RobotDriver, so the same loop runs in simulation and on hardware.
/// While the view says the robot is lost, it stands still, and plans afresh
/// once the robot is found; while perception is settling, "nothing can be
/// pushed" waits for it (up to settle_time) before it is final.

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "terraclean/behavior/perception.hpp"
#include "terraclean/behavior/push_skill.hpp"
#include "terraclean/behavior/robot_driver.hpp"
#include "terraclean/behavior/run.hpp"
#include "terraclean/control/controller_config.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::behavior {

/// How the executive chooses each push.
enum class Strategy {
  planned,  ///< The planner's next push (`ExecutiveConfig::planner`: the paper's Algorithm 3, or 1, 2, or extended).
  naive,    ///< The NaiveNearest baseline: planning::naive_push, no checks.
};

struct ExecutiveConfig {
  Strategy strategy = Strategy::planned;
  /// The planner. With Algorithm::extended, its time model is set from
  /// `control` and the robot: pushes are timed at this executive's speeds.
  planning::PlannerConfig planner;
  control::ControllerConfig control;
  std::size_t max_failures_per_object = 3;  ///< Failed pushes of one object before the run fails.
  double moved_tolerance = 0.015;           ///< An object that moved this far since planning is re-planned [m].
  double path_time_limit = 30.0;            ///< Longest time to reach one start place, or to push, before re-planning [s].
  double max_time_outside = 5.0;            ///< The run fails after this long fully outside at a stretch [s].
  double relocate_tolerance = 0.03;         ///< A relocated object this close to its target is placed [m].
  /// Where the planner finds no push that meets the conditions, and the
  /// robot stands where paths can start, make a contact push instead: the
  /// nearest object along its minimal corridor with none of the checks (as
  /// naive does), counted in RunResult::pushes_unchecked, then plan again.
  /// At most this many in a run (0: never, the paper's behaviour: stop as
  /// impossible).
  std::size_t contact_pushes = 0;
  /// Where the planner finds no push while perception is settling (a young
  /// or missed track, WorldView::settling), stand still and plan again, up
  /// to this long, before the run is impossible [s].
  double settle_time = 1.0;

  /// The push skill's settings from these.
  PushSkillConfig skill() const { return {control, moved_tolerance, path_time_limit, relocate_tolerance}; }
};

/// The extended planner's time model for a robot driven by `control`.
planning::PushTimeModel push_time_model(const control::ControllerConfig& control, const scenario::Robot& robot);

/// True if the robot's circumscribed circle, where `view` has it, is a place
/// the planner can start a path from: inside `scenario`'s territory and clear
/// of every object on it. Where it is not, the robot backs away first.
bool valid_start(const scenario::Scenario& scenario, const WorldView& view);

/// Called now and then with the simulated time [s], so that long runs can
/// show progress. Returning false stops the run (outcome
/// stopped_by_operator).
using RunProgress = std::function<bool(double time)>;

/// The loop is a state machine ticked once per control period, so that it
/// can also run inside someone else's loop (a Gymnasium policy): begin(),
/// then tick() with each new observation until it returns nullopt.
class Executive {
 public:
  /// `scenario` gives the territory and the robot, and must outlive the executive.
  Executive(const scenario::Scenario& scenario, const ExecutiveConfig& config = {});

  /// Runs until the territory is clear, nothing can be pushed, the time
  /// limit passes or the run fails. Fills the parts of RunResult the loop
  /// knows (outcome, reason, pushes, replans, trajectory, path length,
  /// sim_time); the caller adds what only the world knows (objects, time
  /// outside, collisions).
  RunResult run(Perception& perception, RobotDriver& driver, const RunProgress& progress = {});

  /// Starts a run from the observation `view`.
  void begin(const WorldView& view);
  /// One control period: the wheel speeds [m/s] to drive until the next
  /// observation, or nullopt when the run has ended (see result()).
  std::optional<control::WheelSpeeds> tick(const WorldView& view);
  /// The run so far; its outcome is final once tick() returned nullopt.
  const RunResult& result() const { return result_; }
  /// What the loop is doing now, for an operator: "plan", "recover" (backing
  /// away to where paths can start), the push skill's phase ("approach",
  /// "position", "push"), "hold" (standing still: robot lost or perception
  /// settling) or "done".
  std::string_view state() const;
  /// The push being carried out, or nullptr between pushes.
  const planning::Push* current_push() const { return phase_ == Phase::skill ? &skill_.push() : nullptr; }
  /// Why the loop last changed course, in words: how the last push ended,
  /// why it stands still or backs away, or the run's end; empty at first.
  const std::string& last_reason() const { return last_reason_; }

 private:
  enum class Phase { plan, recover, skill, done };
  void finish(RunOutcome outcome, std::string reason, const WorldView& view);

  const scenario::Scenario& scenario_;
  ExecutiveConfig config_;
  planning::Planner planner_;
  PushSkill skill_;
  RunResult result_;
  Phase phase_ = Phase::done;
  std::map<std::string, std::size_t> failures_;
  double recover_began_ = 0.0;
  int recoveries_ = 0;
  bool counted_push_ = false;
  bool unchecked_ = false;  // the current skill is a contact push
  double stuck_since_ = -1.0;  // when the planner last began to find no push [s]; < 0 while it finds one
  scenario::Pose last_pose_;
  bool holding_ = false;  // the last tick stood still for a lost robot or settling perception
  std::string last_reason_;
};

}  // namespace terraclean::behavior
