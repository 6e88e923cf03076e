#include "terraclean/env/env.hpp"

#include "macro.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "terraclean/render/observation_image.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::env {

using geometry::Vec2;

namespace {

/// Bounds of the normalised quantities (coordinates can leave the territory
/// once objects are pushed out, so they get room beyond +-1).
constexpr float kCoordinate = 4.0F;
constexpr float kRate = 1.5F;

void add(ObservationLayout& layout, std::string name, float low, float high) {
  layout.names.push_back(std::move(name));
  layout.low.push_back(low);
  layout.high.push_back(high);
}

ObservationLayout make_layout(std::size_t slots) {
  ObservationLayout layout;
  add(layout, "robot_x", -kCoordinate, kCoordinate);
  add(layout, "robot_y", -kCoordinate, kCoordinate);
  add(layout, "robot_cos", -1.0F, 1.0F);
  add(layout, "robot_sin", -1.0F, 1.0F);
  add(layout, "robot_speed", -kRate, kRate);
  add(layout, "robot_turn_rate", -kRate, kRate);
  for (std::size_t k = 0; k < slots; ++k) {
    const std::string slot = "object" + std::to_string(k) + "_";
    add(layout, slot + "x", -kCoordinate, kCoordinate);
    add(layout, slot + "y", -kCoordinate, kCoordinate);
    add(layout, slot + "radius", 0.0F, 1.0F);
    add(layout, slot + "present", 0.0F, 1.0F);
    add(layout, slot + "boundary_distance", -kCoordinate, kCoordinate);
  }
  add(layout, "territory_is_circle", 0.0F, 1.0F);
  add(layout, "territory_half_width", 0.0F, 1.0F);
  add(layout, "territory_half_height", 0.0F, 1.0F);
  add(layout, "territory_line_width", 0.0F, 1.0F);
  return layout;
}

}  // namespace

Env::Env(ScenarioSource source, const EnvConfig& config) : source_(std::move(source)), config_(config) {
  if (source_.scenarios.empty() && !source_.generator) {
    throw std::invalid_argument("the environment needs a scenario, a list of scenarios, or generator options");
  }
  if (!(config_.control_period > 0.0) || !std::isfinite(config_.control_period)) {
    throw std::invalid_argument("control_period must be a finite number of seconds > 0, got " +
                                std::to_string(config_.control_period));
  }
  if (config_.object_slots == 0 || config_.object_slots > 1024) {
    throw std::invalid_argument("object_slots must be in [1, 1024], got " + std::to_string(config_.object_slots));
  }
  for (const auto& [name, jitter] :
       {std::pair{"start_heading_jitter", config_.start_heading_jitter}, {"start_position_jitter", config_.start_position_jitter}}) {
    if (!(jitter >= 0.0) || !std::isfinite(jitter)) {
      throw std::invalid_argument(std::string(name) + " must be a finite number >= 0, got " + std::to_string(jitter));
    }
  }
  if (config_.direction_bins == 0 || config_.direction_bins > 360) {
    throw std::invalid_argument("direction_bins must be in [1, 360], got " + std::to_string(config_.direction_bins));
  }
  for (const auto& [name, size] : {std::pair{"image_width", config_.image_width}, {"image_height", config_.image_height}}) {
    if (size < 16 || size > 4096) {
      throw std::invalid_argument(std::string(name) + " must be in [16, 4096] pixels, got " + std::to_string(size));
    }
  }
  layout_ = make_layout(config_.object_slots);
  if (config_.action_mode == ActionMode::macro) {
    macro_ = std::make_unique<Macro>(config_);  // checks the planner settings
  }
}

Env::~Env() = default;
Env::Env(Env&&) noexcept = default;
Env& Env::operator=(Env&&) noexcept = default;

const scenario::Scenario& Env::scenario() const {
  if (!scenario_) {
    throw std::logic_error("reset() must be called before the environment is used");
  }
  return *scenario_;
}

const sim::Simulator& Env::simulator() const {
  if (!simulator_) {
    throw std::logic_error("reset() must be called before the environment is used");
  }
  return *simulator_;
}

std::vector<float> Env::reset(std::uint64_t seed) {
  scenario::Rng rng(seed);
  if (source_.generator) {
    scenario::GeneratorOptions options = *source_.generator;
    options.seed = seed;
    scenario_ = scenario::generate(options);
  } else {
    scenario_ = source_.scenarios[rng.below(source_.scenarios.size())];
  }
  jitter_start(rng);
  sim::SimOptions options;
  options.seed = seed;
  simulator_ = std::make_unique<sim::Simulator>(*scenario_, options);
  substeps_ = std::max(1, static_cast<int>(std::lround(config_.control_period / simulator_->time_step())));
  path_length_ = 0.0;
  pushes_attempted_ = 0;
  pushes_succeeded_ = 0;
  recoveries_ = 0;
  contacts_ = 0;
  if (macro_) {
    macro_->begin_episode();
  }
  ++version_;
  image_.reset();  // the next image() draws this episode's territory
  outside_.assign(scenario_->objects.size(), false);
  for (std::size_t i = 0; i < outside_.size(); ++i) {
    outside_[i] = scenario_->territory.disc_outside(scenario_->objects[i].disc());
  }
  return observe();
}

void Env::jitter_start(scenario::Rng& rng) {
  scenario::Pose& pose = scenario_->robot.pose;
  pose.heading = std::remainder(pose.heading + config_.start_heading_jitter * rng.uniform(-1.0, 1.0),
                                2.0 * std::numbers::pi);
  const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const double distance = config_.start_position_jitter * std::sqrt(rng.uniform());
  const Vec2 moved = pose.position + distance * Vec2(std::cos(angle), std::sin(angle));
  const double radius = scenario_->robot.circumradius();
  const bool clear = std::none_of(scenario_->objects.begin(), scenario_->objects.end(), [&](const auto& object) {
    return (object.position - moved).norm() < object.radius + radius;
  });
  if (clear && scenario_->territory.contains_disc({moved, radius})) {
    pose.position = moved;
  }
}

std::vector<std::uint8_t> Env::present() const {
  std::vector<std::uint8_t> flags(config_.object_slots, 0);
  for (std::size_t k = 0; k < flags.size() && k < outside_.size(); ++k) {
    flags[k] = outside_[k] ? 0 : 1;
  }
  return flags;
}

std::size_t Env::count_outside() const { return static_cast<std::size_t>(std::count(outside_.begin(), outside_.end(), true)); }

StepResult Env::step(double left, double right) {
  if (config_.action_mode != ActionMode::velocity) {
    throw std::logic_error("step(left, right) needs action_mode velocity; this environment is in macro mode");
  }
  if (!simulator_) {
    throw std::logic_error("reset() must be called before step()");
  }
  const double max_speed = scenario_->robot.max_speed;
  const auto wheel = [&](double value) { return std::isfinite(value) ? std::clamp(value, -1.0, 1.0) * max_speed : 0.0; };
  const sim::WheelCommand command{wheel(left), wheel(right)};
  StepResult result;
  double outside_time = 0.0;
  for (int k = 0; k < substeps_; ++k) {
    physics_step(command, result, outside_time);
  }
  score(result, substeps_ * simulator_->time_step(), outside_time);
  return result;
}

void Env::physics_step(const sim::WheelCommand& command, StepResult& result, double& outside_time) {
  const Vec2 before = simulator_->robot().pose.position;
  simulator_->step(command);
  ++version_;
  ++result.physics_steps;
  path_length_ += (simulator_->robot().pose.position - before).norm();
  if (simulator_->robot_outside()) {
    outside_time += simulator_->time_step();
  }
}

void Env::score(StepResult& result, double elapsed, double outside_time) {
  const auto& states = simulator_->objects();
  for (std::size_t i = 0; i < states.size(); ++i) {
    const bool out = scenario_->territory.disc_outside({states[i].position, scenario_->objects[i].radius});
    if (out && !outside_[i]) {
      result.reward += config_.removal_reward;
    } else if (!out && outside_[i]) {
      result.reward -= config_.return_penalty;
    }
    outside_[i] = out;
  }
  result.reward -= config_.time_cost * elapsed + config_.outside_cost * outside_time;
  result.removed = count_outside();
  result.terminated = result.removed == outside_.size();
  if (result.terminated) {
    result.reward += config_.clear_bonus;
  }
  result.sim_time = simulator_->time();
  result.truncated = !result.terminated && result.sim_time >= scenario_->time_limit - 1e-9;
  result.truncation = result.truncated ? "time_limit" : "";
  result.path_length = path_length_;
  result.pushes_attempted = pushes_attempted_;
  result.pushes_succeeded = pushes_succeeded_;
  result.contact_pushes = contacts_;
  result.observation = observe();
}

std::vector<float> Env::observe() const {
  const scenario::Scenario& s = *scenario_;
  const geometry::Bounds bounds = s.territory.bounds();
  const Vec2 centre = 0.5 * (bounds.min + bounds.max);
  const double half = 0.5 * s.territory.extent();
  std::vector<float> values;
  values.reserve(layout_.size());
  const auto push = [&](double value) { values.push_back(static_cast<float>(value)); };
  const sim::RobotState robot = simulator_->robot();
  push((robot.pose.position.x() - centre.x()) / half);
  push((robot.pose.position.y() - centre.y()) / half);
  push(std::cos(robot.pose.heading));
  push(std::sin(robot.pose.heading));
  push(robot.linear_speed / s.robot.max_speed);
  push(robot.angular_speed / s.robot.max_angular_speed);
  const auto& states = simulator_->objects();
  for (std::size_t k = 0; k < config_.object_slots; ++k) {
    if (k >= states.size()) {
      for (int field = 0; field < 5; ++field) {
        push(0.0);
      }
      continue;
    }
    const Vec2& p = states[k].position;
    push((p.x() - centre.x()) / half);
    push((p.y() - centre.y()) / half);
    push(s.objects[k].radius / half);
    push(outside_[k] ? 0.0 : 1.0);
    push(s.territory.signed_distance(p) / half);
  }
  push(s.territory.is_circle() ? 1.0 : 0.0);
  push(0.5 * (bounds.max.x() - bounds.min.x()) / half);
  push(0.5 * (bounds.max.y() - bounds.min.y()) / half);
  push(s.line_width / half);
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = std::clamp(values[i], layout_.low[i], layout_.high[i]);
  }
  return values;
}

}  // namespace terraclean::env
