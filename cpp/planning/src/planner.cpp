#include "terraclean/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/extended_planner.hpp"
#include "terraclean/planning/kinematic_push.hpp"
#include "terraclean/planning/planning_state.hpp"
#include "terraclean/planning/push_conditions.hpp"

namespace terraclean::planning {

namespace {

double polyline_length(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    length += (points[k] - points[k - 1]).norm();
  }
  return length;
}

std::string describe_number(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  return text.str();
}

/// Throws std::invalid_argument naming the setting of `config` out of range.
void check_extended(const ExtendedConfig& config) {
  const auto require = [](bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument("extended." + message);
  };
  const PushTimeModel& time = config.time;
  for (const auto& [value, name] : {std::pair{time.drive_speed, "time.drive_speed"},
                                    std::pair{time.turn_rate, "time.turn_rate"},
                                    std::pair{time.push_speed, "time.push_speed"}}) {
    require(std::isfinite(value) && value > 0.0, std::string(name) + " must be > 0, got " + describe_number(value));
  }
  for (const auto& [value, name] : {std::pair{time.arrive_time, "time.arrive_time"},
                                    std::pair{time.turn_settle, "time.turn_settle"},
                                    std::pair{time.turn_free, "time.turn_free"},
                                    std::pair{time.relocate_stop, "time.relocate_stop"},
                                    std::pair{time.back_off_time, "time.back_off_time"},
                                    std::pair{config.carried_credit, "carried_credit"}}) {
    require(std::isfinite(value) && value >= 0.0, std::string(name) + " must be >= 0, got " + describe_number(value));
  }
  require(config.compared_objects > 0, "compared_objects must be > 0, got 0");
  require(config.path_searches > 0, "path_searches must be > 0, got 0");
  require(config.lookahead > 0, "lookahead must be > 0, got 0");
  require(config.lookahead_beam > 0, "lookahead_beam must be > 0, got 0");
  require(config.max_depth > 0, "max_depth must be > 0, got 0");
  require(config.max_nodes > 0, "max_nodes must be > 0, got 0");
  require(config.relocation_headings > 0, "relocation_headings must be > 0, got 0");
  require(config.tests_per_state > 0, "tests_per_state must be > 0, got 0");
  require(config.beam > 0, "beam must be > 0, got 0");
  require(!config.relocation_distances.empty(), "relocation_distances must not be empty");
  double previous = 0.0;
  for (const double multiple : config.relocation_distances) {
    require(std::isfinite(multiple) && multiple > previous,
            "relocation_distances must be increasing multiples of R_MR > 0, got " + describe_number(multiple) +
                " after " + describe_number(previous));
    previous = multiple;
  }
}

}  // namespace

double default_grid_resolution(const geometry::ConvexRegion& territory) {
  const double scale = territory.extent();
  return std::max(std::min(0.01, scale / 200.0), scale / 4000.0);
}

PreconditionError::PreconditionError(std::string precondition, const std::string& detail)
    : std::runtime_error("precondition " + precondition + " does not hold: " + detail),
      precondition_(std::move(precondition)) {}

StopRequest stop_after(std::chrono::steady_clock::duration budget) {
  const auto deadline = std::chrono::steady_clock::now() + budget;
  return [deadline] { return std::chrono::steady_clock::now() >= deadline; };
}

/// The state of one planning run (the objects still on the territory, the
/// robot's position, the reusable search structures) and its decisions.
class Planner::Session {
 public:
  explicit Session(const PlannerConfig& config)
      : config_(config),
        rotations_(rotation_order(config.angle_step)),
        extended_(config.extended, config.angle_step) {}

  void reset(const World& world, const scenario::Robot& robot) {
    const double resolution =
        config_.grid_resolution > 0.0 ? config_.grid_resolution : default_grid_resolution(world.territory);
    state_.reset(world.territory, world.objects, robot, resolution, config_.astar_weight);
  }

  void begin_run() { extended_.begin_run(); }

  /// Throws PreconditionError unless Algorithm 1 or 2 may run on the current state.
  void check_preconditions() {
    if (!config_.check_preconditions) {
      return;
    }
    const std::vector<std::size_t> alive = state_.alive_objects();
    if (config_.algorithm == Algorithm::single_object && alive.size() != 1) {
      throw PreconditionError("one_object", "Algorithm 1 needs exactly one object on the territory, found " +
                                                std::to_string(alive.size()));
    }
    if (config_.algorithm != Algorithm::minimal) {
      return;
    }
    const double spacing = 2.0 * state_.maneuver_radius();
    for (const std::size_t i : alive) {
      const Disc& disc = state_.disc(i);
      if (const auto other = state_.index().disc_meets({disc.center, disc.radius + spacing}, i)) {
        const Disc& near = state_.disc(*other);
        throw PreconditionError("spacing", "objects " + state_.id(i) + " and " + state_.id(*other) + " are " +
                                               describe_number((near.center - disc.center).norm() - disc.radius -
                                                               near.radius) +
                                               " m apart, less than 2 R_MR = " + describe_number(spacing) + " m");
      }
      const auto corridor = corridor_along(state_.territory(), disc,
                                           minimal_corridor_heading(state_.territory(), disc.center),
                                           state_.maneuver_radius());
      if (const auto blocker = state_.index().rectangle_meets(corridor->rectangle(), i)) {
        throw PreconditionError("clear_minimal_corridors", "the minimal corridor of " + state_.id(i) +
                                                               " meets " + state_.id(*blocker));
      }
    }
  }

  Decision decide(const StopRequest& stop, bool& stopped) {
    if (config_.algorithm == Algorithm::extended) {
      return extended_.decide(state_, stop, stopped);
    }
    Decision decision;
    const std::size_t expansions_before = state_.finder().expansions();
    const std::vector<std::size_t> order = state_.by_distance();
    double best_cost = 0.0;
    for (std::size_t rank = 0; rank < order.size(); ++rank) {
      if (stop && stop()) {
        stopped = true;
        break;
      }
      const std::size_t i = order[rank];
      FailureReason reason = FailureReason::no_clear_corridor;
      const bool only_minimal = config_.algorithm != Algorithm::primitive;
      if (auto push = search(i, only_minimal, reason, decision.candidates)) {
        if (config_.order == ObjectOrder::nearest) {
          decision.push = std::move(push);
          decision.object_index = i;
          break;
        }
        // Cheapest first; a tie keeps the nearer object.
        const double cost = polyline_length(push->path) + push->corridor_length;
        if (!decision.push || cost < best_cost) {
          best_cost = cost;
          decision.push = std::move(push);
          decision.object_index = i;
        }
        continue;
      }
      decision.failures.push_back({state_.id(i), reason});
    }
    decision.astar_expansions = state_.finder().expansions() - expansions_before;
    return decision;
  }

  /// After a push: the object is gone (or moved) and the robot stands behind it.
  void apply(const Decision& decision) { state_.apply(decision.object_index, *decision.push); }

  std::size_t alive_count() const { return state_.alive_count(); }
  /// Ids of the objects still on the territory, in the scenario's order.
  std::vector<std::string> alive_ids() const {
    std::vector<std::string> ids;
    for (const std::size_t i : state_.alive_objects()) {
      ids.push_back(state_.id(i));
    }
    return ids;
  }

  CandidateResult first_of(const CandidateSet& set, bool paths, bool quickest) {
    if (set.object_index >= state_.size()) {
      throw std::out_of_range("candidate object index " + std::to_string(set.object_index) +
                              " is outside the world's " + std::to_string(state_.size()) + " objects");
    }
    if (set.kind == CandidateKind::relocate && !(set.distance > 0.0 && std::isfinite(set.distance))) {
      throw std::invalid_argument("a relocation's distance must be a finite number of metres > 0, got " +
                                  describe_number(set.distance));
    }
    CandidateResult result;
    const std::size_t i = set.object_index;
    if (!state_.alive(i)) {
      return result;
    }
    const double minimal = minimal_corridor_heading(state_.territory(), state_.disc(i).center);
    if (quickest && set.kind == CandidateKind::out) {
      return quickest_out(set, minimal);
    }
    bool any_failure = false;
    for (const double turn : set.rotations) {
      FailureReason failure = FailureReason::no_clear_corridor;
      const double rotation = std::remainder(turn, 2.0 * std::numbers::pi);
      std::optional<Push> push;
      switch (set.kind) {
        case CandidateKind::paper_out:
          push = try_candidate(i, minimal, rotation, failure, paths);
          break;
        case CandidateKind::out:
          push = try_extended_out(i, minimal, rotation, failure, paths);
          break;
        case CandidateKind::relocate:
          push = try_relocation(i, minimal, rotation, set.distance, failure, paths);
          break;
      }
      if (push) {
        result.push = std::move(push);
        return result;
      }
      result.failure = any_failure ? std::max(result.failure, failure) : failure;
      any_failure = true;
    }
    return result;
  }

  CandidateResult examine(const Candidate& candidate) {
    if (candidate.object_index >= state_.size()) {
      throw std::out_of_range("candidate object index " + std::to_string(candidate.object_index) +
                              " is outside the world's " + std::to_string(state_.size()) + " objects");
    }
    CandidateResult result;
    const std::size_t i = candidate.object_index;
    if (state_.alive(i)) {
      const double minimal = minimal_corridor_heading(state_.territory(), state_.disc(i).center);
      // Pushes report their rotation in [-pi, pi].
      const double rotation = std::remainder(candidate.rotation, 2.0 * std::numbers::pi);
      result.push = try_candidate(i, minimal, rotation, result.failure);
    }
    return result;
  }

 private:
  /// Steps 3-9 for object i: T_min, then the rotating search. Returns the
  /// first candidate that meets Conditions 1-3, or sets `reason` to the
  /// failure of the candidate that came closest (the last condition any
  /// candidate reached).
  std::optional<Push> search(std::size_t i, bool only_minimal, FailureReason& reason, std::size_t& candidates) {
    const double minimal = minimal_corridor_heading(state_.territory(), state_.disc(i).center);
    bool any_failure = false;
    for (const double rotation : rotations_) {
      ++candidates;
      FailureReason failure = FailureReason::no_clear_corridor;
      if (auto push = try_candidate(i, minimal, rotation, failure)) {
        return push;
      }
      reason = any_failure ? std::max(reason, failure) : failure;
      any_failure = true;
      if (only_minimal) {
        break;
      }
    }
    return std::nullopt;
  }

  /// Conditions 1-3 for one candidate; without `paths`, Condition 3 is
  /// asked of the grid's components and the push has no path.
  std::optional<Push> try_candidate(std::size_t i, double minimal, double rotation, FailureReason& failure,
                                    bool paths = true) {
    const Disc& disc = state_.disc(i);
    const geometry::ConvexRegion& territory = state_.territory();
    const double maneuver = state_.maneuver_radius();
    const auto corridor = corridor_along(territory, disc, minimal + rotation, maneuver);
    // Condition 1: a clear corridor.
    if (!corridor || state_.index().rectangle_meets(corridor->rectangle(), i)) {
      failure = FailureReason::no_clear_corridor;
      return std::nullopt;
    }
    // Condition 2: F_MR at the start place inside A and free of objects.
    const Vec2 start = start_place(disc, corridor->direction, maneuver);
    const Disc maneuver_area{start, maneuver};
    if (!territory.contains_disc(maneuver_area)) {
      failure = FailureReason::start_outside;
      return std::nullopt;
    }
    if (state_.index().disc_meets(maneuver_area, i)) {
      failure = FailureReason::start_blocked;
      return std::nullopt;
    }
    // A push that would carry the robot's centre out is not a valid push.
    const auto pushed = kinematic_push(territory, disc, corridor->direction, start, state_.pusher());
    if (!pushed) {
      failure = FailureReason::no_clear_corridor;
      return std::nullopt;
    }
    // Condition 3: a path to the start place.
    std::optional<std::vector<Vec2>> path;
    if (paths) {
      path = state_.finder().find(state_.position(), start, state_.index());
    } else if (state_.finder().reachable(state_.position(), start, state_.index())) {
      path.emplace();
    }
    if (!path) {
      failure = FailureReason::no_path;
      return std::nullopt;
    }
    Push push;
    push.object = state_.id(i);
    push.direction = corridor->heading;
    push.rotation = rotation;
    push.start = start;
    push.corridor_length = corridor->length;
    push.corridor_width = corridor->width;
    push.path = std::move(*path);
    push.object_final = pushed->object_final;
    push.robot_final = pushed->robot_final;
    return push;
  }

  /// Condition 3 for a push whose Conditions 1 and 2 hold: its path (or,
  /// without `paths`, that the grid's components connect it). False, with
  /// `failure` no_path, where the robot cannot reach the start place.
  bool reach(Push& push, FailureReason& failure, bool paths) {
    if (paths) {
      if (auto path = state_.finder().find(state_.position(), push.start, state_.index())) {
        push.path = std::move(*path);
        return true;
      }
    } else if (state_.finder().reachable(state_.position(), push.start, state_.index())) {
      return true;
    }
    failure = FailureReason::no_path;
    return false;
  }

  /// The out or group push of `set` with the least estimated time (the
  /// straight drive to its start place, the push, less carried_credit per
  /// carried object) that the robot can reach, with its path.
  CandidateResult quickest_out(const CandidateSet& set, double minimal) {
    const std::size_t i = set.object_index;
    const PushTimeModel& model = config_.extended.time;
    CandidateResult result;
    bool any_failure = false;
    std::vector<std::pair<double, Push>> feasible;
    for (const double turn : set.rotations) {
      const double rotation = std::remainder(turn, 2.0 * std::numbers::pi);
      OutCandidate candidate = examine_push(state_, i, minimal, rotation, config_.extended.group_pushes);
      if (!candidate.feasible) {
        result.failure = any_failure ? std::max(result.failure, candidate.failure) : candidate.failure;
        any_failure = true;
        continue;
      }
      const Push& push = candidate.push;
      const double time =
          straight_drive_time(model, state_.heading(), state_.position(), push.start, push.direction) +
          push_time(model, push, state_.disc(i).radius, state_.pusher().nose) -
          config_.extended.carried_credit * static_cast<double>(candidate.carried.size());
      feasible.emplace_back(time, std::move(candidate.push));
    }
    std::stable_sort(feasible.begin(), feasible.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [time, push] : feasible) {
      FailureReason failure = FailureReason::no_path;
      if (reach(push, failure, true)) {
        result.push = std::move(push);
        return result;
      }
      result.failure = any_failure ? std::max(result.failure, failure) : failure;
      any_failure = true;
    }
    return result;
  }

  /// An out or group push under the extended planner's conditions
  /// (push_conditions.hpp), then Condition 3.
  std::optional<Push> try_extended_out(std::size_t i, double minimal, double rotation, FailureReason& failure,
                                       bool paths) {
    OutCandidate candidate = examine_push(state_, i, minimal, rotation, config_.extended.group_pushes);
    if (!candidate.feasible) {
      failure = candidate.failure;
      return std::nullopt;
    }
    if (!reach(candidate.push, failure, paths)) {
      return std::nullopt;
    }
    return std::move(candidate.push);
  }

  /// A relocation by `distance` [m] under the extended planner's
  /// conditions, then Condition 3.
  std::optional<Push> try_relocation(std::size_t i, double minimal, double rotation, double distance,
                                     FailureReason& failure, bool paths) {
    bool farther_fails = false;
    std::optional<Push> push = examine_relocation(state_, i, minimal, rotation, distance, farther_fails);
    if (!push) {
      failure = FailureReason::no_clear_corridor;
      return std::nullopt;
    }
    if (!reach(*push, failure, paths)) {
      return std::nullopt;
    }
    return push;
  }

  PlannerConfig config_;
  std::vector<double> rotations_;
  PlanningState state_;
  ExtendedPlanner extended_;
};

Planner::Planner(PlannerConfig config) : config_(config) {
  if (!(config.angle_step > 0.0 && config.angle_step <= std::numbers::pi)) {
    throw std::invalid_argument("angle_step must be in (0, pi] rad, i.e. (0, 180] deg, got " +
                                describe_number(config.angle_step) + " rad");
  }
  if (!(config.grid_resolution >= 0.0) || !std::isfinite(config.grid_resolution)) {
    throw std::invalid_argument("grid_resolution must be a finite number >= 0 (0: default), got " +
                                describe_number(config.grid_resolution));
  }
  if (!(config.astar_weight >= 1.0 && config.astar_weight <= 10.0)) {
    throw std::invalid_argument("astar_weight must be in [1, 10], got " + describe_number(config.astar_weight));
  }
  const int number = static_cast<int>(config.algorithm);
  if (number < 1 || number > 4) {
    throw std::invalid_argument("algorithm must be 1, 2, 3 or 4 (extended), got " + std::to_string(number));
  }
  check_extended(config.extended);
  if (config.order != ObjectOrder::nearest && config.order != ObjectOrder::cost) {
    throw std::invalid_argument("order must be nearest or cost, got " + std::to_string(static_cast<int>(config.order)));
  }
  session_ = std::make_unique<Session>(config_);
}

Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

void Planner::begin_run() { session_->begin_run(); }

Decision Planner::next_push(const World& world, const scenario::Robot& robot) {
  session_->reset(world, robot);
  session_->check_preconditions();
  bool stopped = false;
  return session_->decide({}, stopped);
}

std::vector<CandidateResult> Planner::examine(const World& world, const scenario::Robot& robot,
                                              std::span<const Candidate> candidates) {
  session_->reset(world, robot);
  std::vector<CandidateResult> results;
  results.reserve(candidates.size());
  for (const Candidate& candidate : candidates) {
    results.push_back(session_->examine(candidate));
  }
  return results;
}

std::vector<CandidateResult> Planner::first_of(const World& world, const scenario::Robot& robot,
                                               std::span<const CandidateSet> sets, FirstOfOptions options) {
  session_->reset(world, robot);
  std::vector<CandidateResult> results(sets.size());
  for (std::size_t k = 0; k < sets.size(); ++k) {
    results[k] = session_->first_of(sets[k], options.paths, options.quickest);
    if (options.stop_at_first && results[k].push) {
      break;
    }
  }
  return results;
}

Plan Planner::plan_all(const scenario::Scenario& scenario, const StopRequest& stop) {
  const auto began = std::chrono::steady_clock::now();
  Plan plan;
  plan.algorithm = config_.algorithm;
  session_->reset(World{scenario.territory, scenario.objects}, scenario.robot);
  session_->check_preconditions();
  session_->begin_run();
  bool stopped = false;
  while (session_->alive_count() > 0) {
    Decision decision = session_->decide(stop, stopped);
    ++plan.stats.decisions;
    plan.stats.candidates += decision.candidates;
    plan.stats.astar_expansions += decision.astar_expansions;
    plan.stats.search_nodes += decision.search_nodes;
    if (!decision.push) {
      if (!stopped) {
        plan.remaining = std::move(decision.failures);
        plan.stats.bound = decision.bound;
      }
      break;
    }
    session_->apply(decision);
    plan.stats.relocations += decision.push->kind == PushKind::relocate ? 1 : 0;
    plan.pushes.push_back(std::move(*decision.push));
  }
  if (stopped) {
    plan.outcome = Outcome::cancelled;
    // Planning stopped before these objects were examined.
    for (const std::string& id : session_->alive_ids()) {
      plan.remaining.push_back({id, FailureReason::not_examined});
    }
  } else {
    plan.outcome = plan.remaining.empty() ? Outcome::cleared : Outcome::impossible;
  }
  plan.stats.planning_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
  return plan;
}

}  // namespace terraclean::planning
