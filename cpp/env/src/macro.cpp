// Macro mode: one planned push per step, its mask, and the primitive
// model's choice; and the image observation.

#include "macro.hpp"

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "terraclean/behavior/push_skill.hpp"
#include "terraclean/behavior/sim_link.hpp"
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
  return config_.action_mode == ActionMode::macro ? config_.object_slots * config_.direction_bins : 0;
}

StepResult Env::step_macro(std::size_t action) {
  if (config_.action_mode != ActionMode::macro) {
    throw std::logic_error("step_macro() needs action_mode macro; this environment is in velocity mode");
  }
  if (!simulator_) {
    throw std::logic_error("reset() must be called before step_macro()");
  }
  if (action >= action_count()) {
    throw std::out_of_range("macro action must be in [0, " + std::to_string(action_count()) + "), got " +
                            std::to_string(action));
  }
  const std::size_t slot = action / config_.direction_bins;
  const std::size_t bin = action % config_.direction_bins;
  StepResult result;
  const auto planning_began = Clock::now();
  std::optional<planning::Push> push;
  if (slot >= outside_.size() || outside_[slot]) {
    result.macro_failure = "object_absent";
  } else {
    scenario::Robot robot = scenario_->robot;
    robot.pose = simulator_->robot().pose;
    const std::vector<scenario::Object> objects = objects_now(*scenario_, *simulator_);
    const planning::Candidate candidate{slot, macro_->rotation(bin)};
    auto examined = macro_->planner().examine(planning::World{scenario_->territory, objects}, robot,
                                              std::span<const planning::Candidate>(&candidate, 1));
    push = std::move(examined[0].push);
    if (!push) {
      result.macro_failure = std::string(planning::to_string(examined[0].failure));
    }
  }
  result.planning_seconds = seconds_since(planning_began);

  const auto physics_began = Clock::now();
  double outside_time = 0.0;
  if (!push) {
    // The robot waits one control period; where no path can start from its
    // place, it backs away instead, as the executive does.
    const bool can_start = behavior::valid_start(*scenario_, behavior::SimPerception(*simulator_).observe());
    const double back = can_start ? 0.0 : -config_.executive.control.back_off_speed;
    for (int k = 0; k < substeps_; ++k) {
      physics_step({back, back}, result, outside_time);
    }
  } else {
    ++pushes_attempted_;
    behavior::PushSkill skill(scenario_->robot, config_.executive.skill());
    behavior::SimPerception perception(*simulator_);
    behavior::WorldView view = perception.observe();
    skill.start(*push, view);
    for (;;) {
      if (view.time >= scenario_->time_limit - 1e-9) {
        result.macro_failure = "time_limit";
        break;
      }
      const std::optional<control::WheelSpeeds> wheels = skill.update(view);
      if (!wheels) {
        if (skill.status() == behavior::SkillStatus::succeeded) {
          ++pushes_succeeded_;
        } else {
          result.macro_failure = std::string(behavior::to_string(skill.status()));
        }
        break;
      }
      physics_step({wheels->left, wheels->right}, result, outside_time);
      view = perception.observe();
    }
  }
  result.physics_seconds = seconds_since(physics_began);
  score(result, static_cast<double>(result.physics_steps) * simulator_->time_step(), outside_time);
  return result;
}

std::vector<std::uint8_t> Env::action_mask() {
  if (config_.action_mode != ActionMode::macro) {
    throw std::logic_error("action_mask() needs action_mode macro; this environment is in velocity mode");
  }
  if (!simulator_) {
    throw std::logic_error("reset() must be called before action_mask()");
  }
  const std::size_t bins = config_.direction_bins;
  std::vector<std::uint8_t> mask(action_count(), 0);
  std::vector<planning::Candidate> candidates;
  const std::size_t observed = std::min(config_.object_slots, outside_.size());
  for (std::size_t slot = 0; slot < observed; ++slot) {
    if (!outside_[slot]) {
      for (std::size_t bin = 0; bin < bins; ++bin) {
        candidates.push_back({slot, macro_->rotation(bin)});
      }
    }
  }
  if (candidates.empty()) {
    std::fill(mask.begin(), mask.end(), 1);  // nothing to push: every action waits alike
    return mask;
  }
  scenario::Robot robot = scenario_->robot;
  robot.pose = simulator_->robot().pose;
  const std::vector<scenario::Object> objects = objects_now(*scenario_, *simulator_);
  const auto results = macro_->planner().examine(planning::World{scenario_->territory, objects}, robot, candidates);
  bool any = false;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (results[k].push) {
      mask[candidates[k].object_index * bins + k % bins] = 1;
      any = true;
    }
  }
  if (!any) {
    // No push is possible from here: allow every present object's actions,
    // so that a masked policy still has one to take (each waits, or backs
    // away, for one control period).
    for (const auto& candidate : candidates) {
      std::fill_n(mask.begin() + static_cast<std::ptrdiff_t>(candidate.object_index * bins), bins, 1);
    }
  }
  return mask;
}

std::optional<std::size_t> Env::primitive_action() { return primitive_action(config_.executive.planner); }

std::optional<std::size_t> Env::primitive_action(const planning::PlannerConfig& search) {
  if (config_.action_mode != ActionMode::macro) {
    throw std::logic_error("primitive_action() needs action_mode macro; this environment is in velocity mode");
  }
  if (!simulator_) {
    throw std::logic_error("reset() must be called before primitive_action()");
  }
  scenario::Robot robot = scenario_->robot;
  robot.pose = simulator_->robot().pose;
  const std::vector<scenario::Object> objects = objects_now(*scenario_, *simulator_);
  const planning::Decision decision =
      macro_->primitive(search).next_push(planning::World{scenario_->territory, objects}, robot);
  if (!decision.push || decision.object_index >= config_.object_slots) {
    return std::nullopt;
  }
  return decision.object_index * config_.direction_bins + macro_->bin(decision.push->rotation);
}

std::vector<std::uint8_t> Env::image() const {
  render::TopDownOptions options;
  options.width_px = config_.image_width;
  options.labels = false;
  options.scale_bar = false;
  options.title = false;
  options.caption = false;
  cv::Mat bgr = render::render_simulator(simulator(), {}, options);
  // Fit the picture into the image, keeping its aspect, on the picture's
  // own margin colour.
  const double scale = std::min(static_cast<double>(config_.image_width) / bgr.cols,
                                static_cast<double>(config_.image_height) / bgr.rows);
  if (scale < 1.0) {
    cv::Mat smaller;
    cv::resize(bgr, smaller, cv::Size(), scale, scale, cv::INTER_AREA);
    bgr = smaller;
  }
  const cv::Vec3b margin = bgr.at<cv::Vec3b>(0, 0);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(config_.image_width) * config_.image_height * 3);
  cv::Mat out(config_.image_height, config_.image_width, CV_8UC3, rgb.data());
  out.setTo(cv::Scalar(margin[0], margin[1], margin[2]));
  const int x = (config_.image_width - bgr.cols) / 2;
  const int y = (config_.image_height - bgr.rows) / 2;
  bgr.copyTo(out(cv::Rect(x, y, bgr.cols, bgr.rows)));
  cv::cvtColor(out, out, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace terraclean::env
