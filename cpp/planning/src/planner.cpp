#include "terraclean/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/kinematic_push.hpp"
#include "terraclean/planning/object_index.hpp"
#include "terraclean/planning/path_finder.hpp"

namespace terraclean::planning {

namespace {

/// Rotations [rad] tried around the minimal corridor, in order: 0, +step,
/// -step, +2 step, ... up to half a turn, which is tried once.
///
/// Both senses alternately, counter-clockwise first: the first clear corridor
/// found is then the one closest in angle to T_min, so the shortest nearby
/// push, and a neighbour that blocks T_min on one side does not send the
/// search the long way round. The paper rotates until the search "returns to
/// T_min"; alternating covers the same full turn.
std::vector<double> rotation_order(double step) {
  std::vector<double> rotations{0.0};
  constexpr double kTolerance = 1e-9;
  for (int k = 1;; ++k) {
    const double angle = k * step;
    if (angle < std::numbers::pi - kTolerance) {
      rotations.push_back(angle);
      rotations.push_back(-angle);
    } else {
      if (angle <= std::numbers::pi + kTolerance) {
        rotations.push_back(std::numbers::pi);
      }
      break;
    }
  }
  return rotations;
}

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

/// The state of one planning run: the objects still on the territory, the
/// robot's position, and the reusable search structures.
class Planner::Session {
 public:
  explicit Session(const PlannerConfig& config) : config_(config), rotations_(rotation_order(config.angle_step)) {}

  void reset(const World& world, const scenario::Robot& robot) {
    territory_ = &world.territory;
    objects_ = world.objects;
    robot_ = robot;
    position_ = robot.pose.position;
    discs_.clear();
    double largest = 0.0;
    for (const auto& object : objects_) {
      discs_.push_back(object.disc());
      largest = std::max(largest, object.radius);
    }
    index_.reset(discs_, 2.0 * (robot.maneuver_radius + largest));
    for (std::size_t i = 0; i < discs_.size(); ++i) {
      if (world.territory.disc_outside(discs_[i])) {
        index_.remove(i);  // already cleared
      }
    }
    const double resolution =
        config_.grid_resolution > 0.0 ? config_.grid_resolution : default_grid_resolution(world.territory);
    finder_.reset(world.territory, robot.circumradius(), resolution);
    pusher_ = {robot.circumradius(), 0.5 * robot.footprint.length};
  }

  /// Throws PreconditionError unless Algorithm 1 or 2 may run on the current state.
  void check_preconditions() {
    if (!config_.check_preconditions) {
      return;
    }
    const std::vector<std::size_t> alive = alive_objects();
    if (config_.algorithm == Algorithm::single_object && alive.size() != 1) {
      throw PreconditionError("one_object", "Algorithm 1 needs exactly one object on the territory, found " +
                                                std::to_string(alive.size()));
    }
    if (config_.algorithm != Algorithm::minimal) {
      return;
    }
    const double spacing = 2.0 * robot_.maneuver_radius;
    for (const std::size_t i : alive) {
      const Disc& disc = discs_[i];
      if (const auto other = index_.disc_meets({disc.center, disc.radius + spacing}, i)) {
        const Disc& near = discs_[*other];
        throw PreconditionError("spacing", "objects " + objects_[i].id + " and " + objects_[*other].id + " are " +
                                               describe_number((near.center - disc.center).norm() - disc.radius -
                                                               near.radius) +
                                               " m apart, less than 2 R_MR = " + describe_number(spacing) + " m");
      }
      const auto corridor = corridor_along(*territory_, disc, minimal_corridor_heading(*territory_, disc.center),
                                           robot_.maneuver_radius);
      if (const auto blocker = index_.rectangle_meets(corridor->rectangle(), i)) {
        throw PreconditionError("clear_minimal_corridors", "the minimal corridor of " + objects_[i].id +
                                                               " meets " + objects_[*blocker].id);
      }
    }
  }

  Decision decide(const StopRequest& stop, bool& stopped) {
    Decision decision;
    const std::size_t expansions_before = finder_.expansions();
    const std::vector<std::size_t> order = objects_by_distance();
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
      decision.failures.push_back({objects_[i].id, reason});
    }
    decision.astar_expansions = finder_.expansions() - expansions_before;
    return decision;
  }

  /// After a push: the object is gone and the robot stands behind it.
  void apply(const Decision& decision) {
    index_.remove(decision.object_index);
    finder_.object_removed(discs_[decision.object_index]);
    position_ = decision.push->robot_final;
  }

  std::size_t alive_count() const { return alive_objects().size(); }

  CandidateResult examine(const Candidate& candidate) {
    if (candidate.object_index >= discs_.size()) {
      throw std::out_of_range("candidate object index " + std::to_string(candidate.object_index) +
                              " is outside the world's " + std::to_string(discs_.size()) + " objects");
    }
    CandidateResult result;
    const std::size_t i = candidate.object_index;
    if (index_.alive(i)) {
      const double minimal = minimal_corridor_heading(*territory_, discs_[i].center);
      // Pushes report their rotation in [-pi, pi].
      const double rotation = std::remainder(candidate.rotation, 2.0 * std::numbers::pi);
      result.push = try_candidate(i, minimal, rotation, result.failure);
    }
    return result;
  }

 private:
  std::vector<std::size_t> alive_objects() const {
    std::vector<std::size_t> alive;
    for (std::size_t i = 0; i < discs_.size(); ++i) {
      if (index_.alive(i)) {
        alive.push_back(i);
      }
    }
    return alive;
  }

  /// Steps 1-2 and 7: objects by distance d_i from the robot, nearest first
  /// (ties by their order in the scenario).
  std::vector<std::size_t> objects_by_distance() const {
    std::vector<std::pair<double, std::size_t>> by_distance;
    for (const std::size_t i : alive_objects()) {
      by_distance.emplace_back((discs_[i].center - position_).squaredNorm(), i);
    }
    std::sort(by_distance.begin(), by_distance.end());
    std::vector<std::size_t> order;
    order.reserve(by_distance.size());
    for (const auto& entry : by_distance) {
      order.push_back(entry.second);
    }
    return order;
  }

  /// Steps 3-9 for object i: T_min, then the rotating search. Returns the
  /// first candidate that meets Conditions 1-3, or sets `reason` to the
  /// failure of the candidate that came closest (the last condition any
  /// candidate reached).
  std::optional<Push> search(std::size_t i, bool only_minimal, FailureReason& reason, std::size_t& candidates) {
    const Disc& disc = discs_[i];
    const double minimal = minimal_corridor_heading(*territory_, disc.center);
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

  std::optional<Push> try_candidate(std::size_t i, double minimal, double rotation, FailureReason& failure) {
    const Disc& disc = discs_[i];
    const auto corridor = corridor_along(*territory_, disc, minimal + rotation, robot_.maneuver_radius);
    // Condition 1: a clear corridor.
    if (!corridor || index_.rectangle_meets(corridor->rectangle(), i)) {
      failure = FailureReason::no_clear_corridor;
      return std::nullopt;
    }
    // Condition 2: F_MR at the start place inside A and free of objects.
    const Vec2 start = start_place(disc, corridor->direction, robot_.maneuver_radius);
    const Disc maneuver_area{start, robot_.maneuver_radius};
    if (!territory_->contains_disc(maneuver_area)) {
      failure = FailureReason::start_outside;
      return std::nullopt;
    }
    if (index_.disc_meets(maneuver_area, i)) {
      failure = FailureReason::start_blocked;
      return std::nullopt;
    }
    // A push that would carry the robot's centre out is not a valid push.
    const auto pushed = kinematic_push(*territory_, disc, corridor->direction, start, pusher_);
    if (!pushed) {
      failure = FailureReason::no_clear_corridor;
      return std::nullopt;
    }
    // Condition 3: a path to the start place.
    auto path = finder_.find(position_, start, index_);
    if (!path) {
      failure = FailureReason::no_path;
      return std::nullopt;
    }
    Push push;
    push.object = objects_[i].id;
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

  PlannerConfig config_;
  std::vector<double> rotations_;
  const geometry::ConvexRegion* territory_ = nullptr;
  std::span<const scenario::Object> objects_;
  scenario::Robot robot_;
  Vec2 position_{0.0, 0.0};
  std::vector<Disc> discs_;
  ObjectIndex index_;
  PathFinder finder_;
  PushingRobot pusher_;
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
  const int number = static_cast<int>(config.algorithm);
  if (number < 1 || number > 3) {
    throw std::invalid_argument("algorithm must be 1, 2 or 3, got " + std::to_string(number));
  }
  if (config.order != ObjectOrder::nearest && config.order != ObjectOrder::cost) {
    throw std::invalid_argument("order must be nearest or cost, got " + std::to_string(static_cast<int>(config.order)));
  }
  session_ = std::make_unique<Session>(config_);
}

Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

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

Plan Planner::plan_all(const scenario::Scenario& scenario, const StopRequest& stop) {
  const auto began = std::chrono::steady_clock::now();
  Plan plan;
  plan.algorithm = config_.algorithm;
  session_->reset(World{scenario.territory, scenario.objects}, scenario.robot);
  session_->check_preconditions();
  bool stopped = false;
  while (session_->alive_count() > 0) {
    Decision decision = session_->decide(stop, stopped);
    ++plan.stats.decisions;
    plan.stats.candidates += decision.candidates;
    plan.stats.astar_expansions += decision.astar_expansions;
    if (!decision.push) {
      if (!stopped) {
        plan.remaining = std::move(decision.failures);
      }
      break;
    }
    session_->apply(decision);
    plan.pushes.push_back(std::move(*decision.push));
  }
  if (stopped) {
    plan.outcome = Outcome::cancelled;
    // Planning stopped before these objects were examined.
    std::vector<std::string> pushed;
    for (const Push& push : plan.pushes) {
      pushed.push_back(push.object);
    }
    for (const auto& object : scenario.objects) {
      if (std::find(pushed.begin(), pushed.end(), object.id) == pushed.end() &&
          !scenario.territory.disc_outside(object.disc())) {
        plan.remaining.push_back({object.id, FailureReason::not_examined});
      }
    }
  } else {
    plan.outcome = plan.remaining.empty() ? Outcome::cleared : Outcome::impossible;
  }
  plan.stats.planning_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
  return plan;
}

}  // namespace terraclean::planning
