#include "terraclean/env/vector_env.hpp"

#include <algorithm>
#include <stdexcept>

namespace terraclean::env {

namespace {

/// Throws std::invalid_argument unless `buffer` is empty or holds `size` values.
template <class T>
void check_size(std::span<T> buffer, std::size_t size, const char* name) {
  if (!buffer.empty() && buffer.size() != size) {
    throw std::invalid_argument(std::string("VectorEnv: ") + name + " must hold " + std::to_string(size) +
                                " values, got " + std::to_string(buffer.size()));
  }
}

template <class T>
void check_input(std::span<const T> values, std::size_t size, const char* name) {
  if (values.size() != size) {
    throw std::invalid_argument(std::string("VectorEnv: ") + name + " must hold " + std::to_string(size) +
                                " values, got " + std::to_string(values.size()));
  }
}

template <class T>
void put(std::span<T> buffer, std::size_t i, T value) {
  if (!buffer.empty()) {
    buffer[i] = std::move(value);
  }
}

}  // namespace

VectorEnv::VectorEnv(ScenarioSource source, const EnvConfig& config, std::size_t num_envs, std::size_t num_threads)
    : config_(config) {
  if (num_envs == 0 || num_envs > 0xFFFF'FFFFU) {
    throw std::invalid_argument("num_envs must be in [1, 2^32 - 1], got " + std::to_string(num_envs));
  }
  if (num_threads == 0) {
    throw std::invalid_argument("num_threads must be at least 1, got 0");
  }
  envs_.reserve(num_envs);  // no reallocation: the envs are never moved
  for (std::size_t i = 0; i < num_envs; ++i) {
    envs_.emplace_back(source, config);
  }
  pending_.assign(num_envs, 0);
  errors_.resize(num_envs);
  seeds_.resize(num_envs);
  pool_ = std::make_unique<TaskPool>(std::min(num_threads, num_envs), num_envs);
}

VectorEnv::~VectorEnv() = default;

std::size_t VectorEnv::image_size() const {
  return static_cast<std::size_t>(std::max(0, config_.image_width)) *
         static_cast<std::size_t>(std::max(0, config_.image_height)) * 3;
}

Env& VectorEnv::env(std::size_t i) {
  check_index(i);
  return envs_[i];
}

const Env& VectorEnv::env(std::size_t i) const {
  check_index(i);
  return envs_[i];
}

void VectorEnv::check_index(std::size_t i) const {
  if (i >= envs_.size()) {
    throw std::out_of_range("env index " + std::to_string(i) + " is outside [0, " + std::to_string(envs_.size()) +
                            ")");
  }
}

namespace {

/// TaskPool's call for VectorEnv: env i's part of the batch.
void run_env_task(const void* self, std::size_t i) { static_cast<VectorEnv*>(const_cast<void*>(self))->run_task(i); }

}  // namespace

void VectorEnv::start_batch(BatchKind kind, const VectorOutputs& out) {
  batch_ = {kind, out};
  pool_->start(&run_env_task, this);
}

void VectorEnv::finish_batch() {
  pool_->finish();
  rethrow_first_error();
}

void VectorEnv::run_batch(BatchKind kind, const VectorOutputs& out) {
  batch_ = {kind, out};
  pool_->run(&run_env_task, this);  // a whole batch: the workers spin for the next one
  rethrow_first_error();
}

void VectorEnv::rethrow_first_error() {
  const auto first =
      std::find_if(errors_.begin(), errors_.end(), [](const std::exception_ptr& e) { return e != nullptr; });
  if (first != errors_.end()) {
    const std::exception_ptr error = *first;
    std::fill(errors_.begin(), errors_.end(), nullptr);
    std::rethrow_exception(error);
  }
}

void VectorEnv::run_task(std::size_t i) {
  try {
    switch (batch_.kind) {
      case BatchKind::reset:
        if (reset_mask_.empty() || reset_mask_[i] != 0) {
          reset_one(i, seeds_[i], batch_.out);
        }
        break;
      case BatchKind::step:
        if (pending_[i] != 0) {
          reset_one(i, seeds_[i], batch_.out);
        } else {
          write_row(i, envs_[i].step(wheel_speeds_[2 * i], wheel_speeds_[2 * i + 1]), batch_.out);
        }
        break;
      case BatchKind::step_macro:
        if (pending_[i] != 0) {
          reset_one(i, seeds_[i], batch_.out);
        } else {
          write_row(i, envs_[i].step_macro(static_cast<std::size_t>(macro_actions_[i])), batch_.out);
        }
        break;
      case BatchKind::masks: {
        const std::size_t count = action_count();
        const std::vector<std::uint8_t> mask = envs_[i].action_mask();
        if (mask.size() != count) {
          throw std::logic_error("VectorEnv: env " + std::to_string(i) + " gave " + std::to_string(mask.size()) +
                                 " mask flags, not " + std::to_string(count));
        }
        std::copy(mask.begin(), mask.end(), masks_.begin() + i * count);
        break;
      }
    }
  } catch (...) {
    errors_[i] = std::current_exception();
  }
}

void VectorEnv::check_outputs(const VectorOutputs& out) const {
  const std::size_t n = envs_.size();
  check_size(out.observations, n * observation_size(), "observations");
  check_size(out.images, n * image_size(), "images");
  check_size(out.rewards, n, "rewards");
  check_size(out.terminated, n, "terminated");
  check_size(out.truncated, n, "truncated");
  check_size(out.removed, n, "removed");
  check_size(out.sim_time, n, "sim_time");
  check_size(out.path_length, n, "path_length");
  check_size(out.pushes_attempted, n, "pushes_attempted");
  check_size(out.pushes_succeeded, n, "pushes_succeeded");
  check_size(out.contact_pushes, n, "contact_pushes");
  check_size(out.physics_steps, n, "physics_steps");
  check_size(out.planning_seconds, n, "planning_seconds");
  check_size(out.physics_seconds, n, "physics_seconds");
  check_size(out.macro_failures, n, "macro_failures");
  check_size(out.truncations, n, "truncations");
}

void VectorEnv::check_started(const char* what) const {
  if (!started_) {
    throw std::logic_error(std::string("VectorEnv: reset() must be called before ") + what + "()");
  }
}

void VectorEnv::copy_image(std::size_t i, const VectorOutputs& out) const {
  envs_[i].draw_image(out.images.subspan(i * image_size(), image_size()));
}

void VectorEnv::reset_one(std::size_t i, std::uint64_t seed, const VectorOutputs& out) {
  Env& e = envs_[i];
  const std::vector<float> observation = e.reset(seed);
  if (!out.observations.empty()) {
    std::copy(observation.begin(), observation.end(), out.observations.begin() + i * observation.size());
  }
  if (!out.images.empty()) {
    copy_image(i, out);
  }
  put(out.rewards, i, 0.0);
  put(out.terminated, i, std::uint8_t{0});
  put(out.truncated, i, std::uint8_t{0});
  put(out.removed, i, std::uint64_t{0});
  put(out.sim_time, i, 0.0);
  put(out.physics_steps, i, std::uint64_t{0});
  put(out.planning_seconds, i, 0.0);
  put(out.physics_seconds, i, 0.0);
  put(out.macro_failures, i, MacroFailure::none);
  put(out.truncations, i, std::string());
  put(out.path_length, i, 0.0);
  put(out.pushes_attempted, i, std::uint64_t{0});
  put(out.pushes_succeeded, i, std::uint64_t{0});
  put(out.contact_pushes, i, std::uint64_t{0});
  pending_[i] = 0;
}

void VectorEnv::write_row(std::size_t i, const StepResult& result, const VectorOutputs& out) {
  if (!out.observations.empty()) {
    std::copy(result.observation.begin(), result.observation.end(),
              out.observations.begin() + i * result.observation.size());
  }
  if (!out.images.empty()) {
    copy_image(i, out);
  }
  put(out.rewards, i, result.reward);
  put(out.terminated, i, static_cast<std::uint8_t>(result.terminated));
  put(out.truncated, i, static_cast<std::uint8_t>(result.truncated));
  put(out.removed, i, static_cast<std::uint64_t>(result.removed));
  put(out.sim_time, i, result.sim_time);
  put(out.physics_steps, i, static_cast<std::uint64_t>(result.physics_steps));
  put(out.planning_seconds, i, result.planning_seconds);
  put(out.physics_seconds, i, result.physics_seconds);
  put(out.macro_failures, i, result.macro_failure);
  put(out.truncations, i, result.truncation);
  put(out.path_length, i, result.path_length);
  put(out.pushes_attempted, i, static_cast<std::uint64_t>(result.pushes_attempted));
  put(out.pushes_succeeded, i, static_cast<std::uint64_t>(result.pushes_succeeded));
  put(out.contact_pushes, i, static_cast<std::uint64_t>(result.contact_pushes));
  pending_[i] = static_cast<std::uint8_t>(result.terminated || result.truncated);
}

void VectorEnv::check_not_started(const char* what) const {
  if (pool_->started()) {
    throw std::logic_error(std::string("VectorEnv: ") + what +
                           "() while a step started by start_step() runs; call finish_step() first");
  }
}

void VectorEnv::reset(std::span<const std::uint64_t> seeds, const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  check_not_started("reset");
  check_input(seeds, envs_.size(), "seeds");
  check_outputs(out);
  std::copy(seeds.begin(), seeds.end(), seeds_.begin());
  reset_mask_.clear();
  run_batch(BatchKind::reset, out);
  started_ = true;
}

void VectorEnv::reset(std::span<const std::uint64_t> seeds, std::span<const std::uint8_t> mask,
                      const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  check_not_started("reset");
  check_input(seeds, envs_.size(), "seeds");
  check_input(mask, envs_.size(), "mask");
  check_outputs(out);
  if (!started_ && std::find(mask.begin(), mask.end(), std::uint8_t{0}) != mask.end()) {
    throw std::logic_error("VectorEnv: the first reset() must reset every env");
  }
  std::copy(seeds.begin(), seeds.end(), seeds_.begin());
  reset_mask_.assign(mask.begin(), mask.end());
  run_batch(BatchKind::reset, out);
  started_ = true;
}

void VectorEnv::step(std::span<const double> wheel_speeds, std::span<const std::uint64_t> autoreset_seeds,
                     const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  prepare_step(wheel_speeds, autoreset_seeds, out);
  run_batch(BatchKind::step, out);
}

void VectorEnv::start_step(std::span<const double> wheel_speeds, std::span<const std::uint64_t> autoreset_seeds,
                           const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  prepare_step(wheel_speeds, autoreset_seeds, out);
  start_batch(BatchKind::step, out);
}

void VectorEnv::prepare_step(std::span<const double> wheel_speeds, std::span<const std::uint64_t> autoreset_seeds,
                             const VectorOutputs& out) {
  if (config_.action_mode != ActionMode::velocity) {
    throw std::logic_error("VectorEnv: step() takes wheel speeds, in velocity mode; use step_macro() in macro mode");
  }
  check_not_started("step");
  check_started("step");
  check_input(wheel_speeds, 2 * envs_.size(), "wheel_speeds (2 per env)");
  check_input(autoreset_seeds, envs_.size(), "autoreset_seeds");
  check_outputs(out);
  wheel_speeds_.assign(wheel_speeds.begin(), wheel_speeds.end());
  std::copy(autoreset_seeds.begin(), autoreset_seeds.end(), seeds_.begin());
}

void VectorEnv::step_macro(std::span<const std::int64_t> actions, std::span<const std::uint64_t> autoreset_seeds,
                           const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  prepare_step_macro(actions, autoreset_seeds, out);
  run_batch(BatchKind::step_macro, out);
}

void VectorEnv::start_step_macro(std::span<const std::int64_t> actions,
                                 std::span<const std::uint64_t> autoreset_seeds, const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  prepare_step_macro(actions, autoreset_seeds, out);
  start_batch(BatchKind::step_macro, out);
}

void VectorEnv::prepare_step_macro(std::span<const std::int64_t> actions,
                                   std::span<const std::uint64_t> autoreset_seeds, const VectorOutputs& out) {
  if (config_.action_mode != ActionMode::macro) {
    throw std::logic_error("VectorEnv: step_macro() is for macro mode; use step() in velocity mode");
  }
  check_not_started("step_macro");
  check_started("step_macro");
  check_input(actions, envs_.size(), "actions");
  check_input(autoreset_seeds, envs_.size(), "autoreset_seeds");
  check_outputs(out);
  const auto count = static_cast<std::int64_t>(action_count());
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (actions[i] < 0 || actions[i] >= count) {
      throw std::out_of_range("VectorEnv: action " + std::to_string(actions[i]) + " of env " + std::to_string(i) +
                              " is outside [0, " + std::to_string(count) + ")");
    }
  }
  macro_actions_.assign(actions.begin(), actions.end());
  std::copy(autoreset_seeds.begin(), autoreset_seeds.end(), seeds_.begin());
}

void VectorEnv::finish_step() {
  const std::lock_guard lock(call_mutex_);
  if (!pool_->started()) {
    throw std::logic_error("VectorEnv: finish_step() without a step started by start_step() or start_step_macro()");
  }
  finish_batch();
}

bool VectorEnv::step_started() const { return pool_->started(); }

void VectorEnv::action_masks(std::span<std::uint8_t> masks) {
  const std::lock_guard lock(call_mutex_);
  if (config_.action_mode != ActionMode::macro) {
    throw std::logic_error("VectorEnv: action_masks() is for macro mode");
  }
  check_not_started("action_masks");
  check_started("action_masks");
  check_input(std::span<const std::uint8_t>(masks), envs_.size() * action_count(), "masks");
  masks_ = masks;
  run_batch(BatchKind::masks, {});
}

}  // namespace terraclean::env
