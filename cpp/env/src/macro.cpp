// Macro mode: one planned push per step, its mask, and the primitive
// model's choice; and the image observation.

#include "macro.hpp"

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "terraclean/behavior/push_skill.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/planning/naive_push.hpp"
#include "terraclean/render/run_picture.hpp"

namespace terraclean::env {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point began) {
  return std::chrono::duration<double>(Clock::now() - began).count();
}

/// The scenario's objects where the simulator has them now.
std::vector<scenario::Object> objects_now(const scenario::Scenario& scenario, const sim::Simulator& simulator) {
  std::vector<scenario::Object> objects = scenario.objects;
  const auto& states = simulator.objects();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    objects[i].position = states[i].position;
    objects[i].angle = states[i].angle;
  }
  return objects;
}

}  // namespace

std::size_t Env::action_count() const {
  if (config_.action_mode != ActionMode::macro) {
    return 0;
  }
  return config_.object_slots * config_.direction_bins * macro_->kinds();
}

void Env::require_macro(const char* what) const {
  if (config_.action_mode != ActionMode::macro) {
    throw std::logic_error(std::string(what) + " needs action_mode macro; this environment is in velocity mode");
  }
  if (!simulator_) {
    throw std::logic_error(std::string("reset() must be called before ") + what);
  }
}

planning::World Env::planning_world(std::vector<scenario::Object>& objects, scenario::Robot& robot) const {
  robot = scenario_->robot;
  robot.pose = simulator_->robot().pose;
  objects = objects_now(*scenario_, *simulator_);
  return {scenario_->territory, objects};
}

void Env::examine_all() {
  if (macro_->examined && macro_->examined->version == version_) {
    return;
  }
  Macro::Examined examined;
  examined.version = version_;
  examined.pushes.assign(action_count(), std::nullopt);
  examined.failures.assign(action_count(), MacroFailure::object_absent);
  std::vector<planning::CandidateSet> sets;
  std::vector<std::size_t> actions;
  action_sets(sets, actions);
  std::vector<scenario::Object> objects;
  scenario::Robot robot;
  const planning::World world = planning_world(objects, robot);
  if (!sets.empty()) {
    // Condition 3 from the grid's components: the step finds the path of
    // the push it makes.
    auto results = macro_->planner().first_of(world, robot, sets, {.paths = false, .stop_at_first = false});
    for (std::size_t k = 0; k < sets.size(); ++k) {
      examined.failures[actions[k]] = results[k].push ? MacroFailure::none : macro_failure(results[k].failure);
      examined.pushes[actions[k]] = std::move(results[k].push);
    }
  }
  macro_->examined = std::move(examined);
  if (config_.macro_actions == MacroActions::extended) {
    examine_extended(world, robot);
  }
}

void Env::examine_extended(const planning::World& world, const scenario::Robot& robot) {
  Macro::Examined& examined = *macro_->examined;
  const std::size_t bins = macro_->bins();
  const std::size_t observed = std::min(config_.object_slots, outside_.size());
  const std::vector<double>& distances = macro_->distances();
  const double maneuver = scenario_->robot.maneuver_radius;
  // Relocations, of the objects that no out push can take.
  std::vector<planning::CandidateSet> sets;
  std::vector<std::size_t> actions;
  bool any = false;  // an out or group push exists
  for (std::size_t slot = 0; slot < observed; ++slot) {
    if (outside_[slot]) {
      continue;
    }
    const auto out = examined.pushes.begin() + static_cast<std::ptrdiff_t>(macro_->action(slot, 0, 0));
    const bool pushable = std::any_of(out, out + static_cast<std::ptrdiff_t>(bins), [](const auto& p) { return p.has_value(); });
    any = any || pushable;
    for (std::size_t r = 0; r < distances.size(); ++r) {
      for (std::size_t bin = 0; bin < bins; ++bin) {
        const std::size_t action = macro_->action(slot, 1 + r, bin);
        if (pushable) {
          examined.failures[action] = MacroFailure::object_pushable;
          continue;
        }
        sets.push_back({slot, macro_->relocation_sector(bin), planning::CandidateKind::relocate, distances[r] * maneuver});
        actions.push_back(action);
      }
    }
  }
  if (!sets.empty()) {
    auto results = macro_->planner().first_of(world, robot, sets, {.paths = false, .stop_at_first = false});
    for (std::size_t k = 0; k < sets.size(); ++k) {
      examined.failures[actions[k]] = results[k].push ? MacroFailure::none : macro_failure(results[k].failure);
      examined.pushes[actions[k]] = std::move(results[k].push);
    }
  }
  // Contact pushes, only where no out or group push exists: as the
  // executive, which makes them where its relocation search finds nothing
  // worth doing (and relocations may still be legal there).
  for (std::size_t slot = 0; slot < observed; ++slot) {
    if (outside_[slot]) {
      continue;
    }
    const double minimal = planning::minimal_corridor_heading(world.territory, world.objects[slot].position);
    for (std::size_t bin = 0; bin < bins; ++bin) {
      const std::size_t action = macro_->action(slot, macro_->contact_kind(), bin);
      if (any) {
        examined.failures[action] = MacroFailure::push_exists;
      } else if (!contact_allowed()) {
        examined.failures[action] = MacroFailure::contacts_spent;
      } else {
        examined.pushes[action] = planning::contact_push(world, robot, slot, minimal + macro_->bin_centre(bin));
        examined.failures[action] = MacroFailure::none;
      }
    }
  }
}

bool Env::contact_allowed() const {
  return config_.macro_actions == MacroActions::extended && contacts_ < config_.executive.contact_pushes;
}

void Env::action_sets(std::vector<planning::CandidateSet>& sets, std::vector<std::size_t>& actions) const {
  const std::size_t bins = macro_->bins();
  const std::size_t observed = std::min(config_.object_slots, outside_.size());
  const auto kind = config_.macro_actions == MacroActions::extended ? planning::CandidateKind::out
                                                                     : planning::CandidateKind::paper_out;
  for (std::size_t slot = 0; slot < observed; ++slot) {
    if (!outside_[slot]) {
      for (std::size_t bin = 0; bin < bins; ++bin) {
        sets.push_back({slot, macro_->sector(bin), kind});
        actions.push_back(macro_->action(slot, 0, bin));
      }
    }
  }
}

bool Env::any_action_pushes() {
  if (config_.macro_actions == MacroActions::extended) {
    examine_all();  // what the next mask and step use
  }
  if (macro_->examined && macro_->examined->version == version_) {
    const auto& pushes = macro_->examined->pushes;
    return std::any_of(pushes.begin(), pushes.end(), [](const auto& p) { return p.has_value(); });
  }
  std::vector<planning::CandidateSet> sets;
  std::vector<std::size_t> actions;
  action_sets(sets, actions);
  if (sets.empty()) {
    return false;
  }
  std::vector<scenario::Object> objects;
  scenario::Robot robot;
  const planning::World world = planning_world(objects, robot);
  const auto results = macro_->planner().first_of(world, robot, sets, {.paths = false, .stop_at_first = true});
  return std::any_of(results.begin(), results.end(), [](const auto& r) { return r.push.has_value(); });
}

void Env::recover(StepResult& result, double& outside_time) {
  // Where no path can start from the robot's place (after a push, at the
  // line), it backs away first, as the executive does: up to three times
  // an episode, half a second each.
  constexpr double kRecoverTime = 0.5;
  constexpr int kRecoveries = 3;
  const double speed = config_.executive.control.back_off_speed;
  const int steps = std::max(1, static_cast<int>(std::lround(kRecoverTime / simulator_->time_step())));
  while (recoveries_ < kRecoveries && simulator_->time() < scenario_->time_limit - 1e-9 &&
         !behavior::valid_start(*scenario_, sim_loop::SimPerception(*simulator_).observe())) {
    ++recoveries_;
    for (int k = 0; k < steps; ++k) {
      physics_step({-speed, -speed}, result, outside_time);
    }
  }
}

StepResult Env::step_macro(std::size_t action) {
  require_macro("step_macro()");
  if (action >= action_count()) {
    throw std::out_of_range("macro action must be in [0, " + std::to_string(action_count()) + "), got " +
                            std::to_string(action));
  }
  const std::size_t bins = config_.direction_bins;
  const std::size_t slot = action / (bins * macro_->kinds());
  const std::size_t kind = (action / bins) % macro_->kinds();
  const std::size_t bin = action % bins;
  const bool extended = config_.macro_actions == MacroActions::extended;
  const bool contact = extended && kind == macro_->contact_kind();
  StepResult result;
  const auto planning_began = Clock::now();
  if (extended) {
    examine_all();  // the mask's examination, once per state
  }
  std::optional<planning::Push> push;
  const bool examined = macro_->examined && macro_->examined->version == version_;
  if (slot >= outside_.size() || outside_[slot]) {
    result.macro_failure = MacroFailure::object_absent;
  } else if (examined && !macro_->examined->pushes[action]) {
    result.macro_failure = macro_->examined->failures[action];  // as the mask said
  } else if (contact) {
    push = macro_->examined->pushes[action];
  } else {
    // The action's push with its path: the first candidate of the sector.
    std::vector<scenario::Object> objects;
    scenario::Robot robot;
    const planning::World world = planning_world(objects, robot);
    planning::CandidateSet set{slot, macro_->sector(bin),
                               extended ? planning::CandidateKind::out : planning::CandidateKind::paper_out};
    if (kind > 0) {
      set = {slot, macro_->relocation_sector(bin), planning::CandidateKind::relocate,
             macro_->distances()[kind - 1] * scenario_->robot.maneuver_radius};
    }
    auto results = macro_->planner().first_of(world, robot, std::span<const planning::CandidateSet>(&set, 1),
                                              {.paths = true, .stop_at_first = false, .quickest = extended});
    push = std::move(results[0].push);
    result.macro_failure = push ? MacroFailure::none : macro_failure(results[0].failure);
  }
  result.planning_seconds = seconds_since(planning_began);

  const auto physics_began = Clock::now();
  double outside_time = 0.0;
  if (!push) {
    // The robot waits one control period.
    for (int k = 0; k < substeps_; ++k) {
      physics_step({0.0, 0.0}, result, outside_time);
    }
  } else {
    ++pushes_attempted_;
    contacts_ += contact ? 1 : 0;
    behavior::PushSkill skill(scenario_->robot, config_.executive.skill());
    sim_loop::SimPerception perception(*simulator_);
    behavior::WorldView view = perception.observe();
    skill.start(*push, view, contact);
    for (;;) {
      if (view.time >= scenario_->time_limit - 1e-9) {
        result.macro_failure = MacroFailure::time_limit;
        break;
      }
      const std::optional<control::WheelSpeeds> wheels = skill.update(view);
      if (!wheels) {
        if (skill.status() == behavior::SkillStatus::succeeded) {
          ++pushes_succeeded_;
        } else {
          result.macro_failure = macro_failure(skill.status());
        }
        break;
      }
      physics_step({wheels->left, wheels->right}, result, outside_time);
      view = perception.observe();
    }
  }
  recover(result, outside_time);
  result.physics_seconds = seconds_since(physics_began);
  score(result, static_cast<double>(result.physics_steps) * simulator_->time_step(), outside_time);
  if (!result.terminated && !result.truncated) {
    // Nothing left that an action can push: the episode ends here, as the
    // executive's would, rather than waiting out the time limit.
    const auto began = Clock::now();
    const bool any = any_action_pushes();
    result.planning_seconds += seconds_since(began);
    if (!any) {
      result.truncated = true;
      result.truncation = "nothing_pushable";
    }
  }
  return result;
}

std::vector<std::uint8_t> Env::action_mask() {
  require_macro("action_mask()");
  const std::size_t bins = config_.direction_bins;
  std::vector<std::uint8_t> mask(action_count(), 0);
  examine_all();
  const Macro::Examined& examined = *macro_->examined;
  bool any = false;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    mask[k] = examined.pushes[k] ? 1 : 0;
    any = any || mask[k] != 0;
  }
  if (!any) {
    // Nothing can be pushed (the episode has ended, or ends on the next
    // step): allow every present object's actions, so that a masked policy
    // still has one to take.
    const std::size_t observed = std::min(config_.object_slots, outside_.size());
    for (std::size_t slot = 0; slot < observed; ++slot) {
      if (!outside_[slot]) {
        std::fill_n(mask.begin() + static_cast<std::ptrdiff_t>(macro_->action(slot, 0, 0)), bins, 1);
      }
    }
    if (std::none_of(mask.begin(), mask.end(), [](std::uint8_t f) { return f != 0; })) {
      std::fill(mask.begin(), mask.end(), 1);  // nothing on the territory: every action waits alike
    }
  }
  return mask;
}

std::optional<std::size_t> Env::primitive_action() { return primitive_action(config_.executive.planner); }

std::optional<std::size_t> Env::primitive_action(const planning::PlannerConfig& search) {
  require_macro("primitive_action()");
  std::vector<scenario::Object> objects;
  scenario::Robot robot;
  const planning::World world = planning_world(objects, robot);
  planning::PlannerConfig at_step = search;
  at_step.angle_step = config_.executive.planner.angle_step;  // the sectors' rotations
  if (config_.macro_actions == MacroActions::extended) {
    // Relocations the actions have: v1's headings and distances.
    at_step.extended.relocation_headings = kV1RelocationHeadings;
    at_step.extended.relocation_distances = kV1RelocationDistances;
  }
  const planning::Decision decision = macro_->primitive(at_step).next_push(world, robot);
  if (!decision.push) {
    if (search.algorithm == planning::Algorithm::extended && contact_allowed()) {
      // As the executive: the nearest object along T_min, by contact.
      const planning::Decision naive = planning::naive_push(world, robot);
      if (naive.push && naive.object_index < config_.object_slots) {
        return macro_->action(naive.object_index, macro_->contact_kind(), 0);
      }
    }
    return std::nullopt;
  }
  if (decision.object_index >= config_.object_slots) {
    return std::nullopt;
  }
  std::size_t kind = 0;
  if (decision.push->kind == planning::PushKind::relocate) {
    const std::vector<double>& distances = macro_->distances();
    if (distances.empty()) {
      return std::nullopt;  // MacroActions::out has no relocations
    }
    const double multiple = decision.push->distance / scenario_->robot.maneuver_radius;
    std::size_t nearest = 0;
    for (std::size_t r = 1; r < distances.size(); ++r) {
      if (std::abs(distances[r] - multiple) < std::abs(distances[nearest] - multiple)) {
        nearest = r;
      }
    }
    kind = 1 + nearest;
  }
  return macro_->action(decision.object_index, kind, macro_->bin(decision.push->rotation));
}

}  // namespace terraclean::env
