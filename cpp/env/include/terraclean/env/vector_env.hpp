#pragma once
/// N environments stepped together by a fixed pool of threads, for
/// vectorised reinforcement learning (no Python here): reset() and step()
/// fill caller-provided buffers, one row per env, and an env whose episode
/// ended is reset on its next step instead of stepping (Gymnasium's
/// NEXT_STEP autoreset). The envs share nothing, so the results do not
/// depend on the number of threads or on how the work is scheduled.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "terraclean/env/env.hpp"

namespace terraclean::env {

/// Where VectorEnv's reset() and step() write, one row per env (N =
/// VectorEnv::size()). Every buffer is optional: an empty span is not
/// written; a non-empty one must have exactly the size given, or the call
/// throws std::invalid_argument naming it.
///
/// The row of an env that was reset holds its reset observation (and
/// image), reward 0, terminated and truncated 0, removed 0, sim_time 0, no
/// physics steps and no macro failure.
struct VectorOutputs {
  std::span<float> observations{};           ///< N x observation_size().
  std::span<std::uint8_t> images{};          ///< N x image_size(): Env::image(), drawn only when given.
  std::span<double> rewards{};               ///< N.
  std::span<std::uint8_t> terminated{};      ///< N: 1 when the territory is clear.
  std::span<std::uint8_t> truncated{};       ///< N: 1 when the scenario's time limit passed (macro mode: or nothing can be pushed).
  std::span<std::uint64_t> removed{};        ///< N: objects outside the territory.
  std::span<double> sim_time{};              ///< N [s].
  std::span<std::uint64_t> physics_steps{};  ///< N: simulator steps taken.
  std::span<double> planning_seconds{};      ///< N, macro mode [s, wall clock].
  std::span<double> physics_seconds{};       ///< N, macro mode [s, wall clock].
  std::span<std::string> macro_failures{};   ///< N, macro mode: StepResult::macro_failure.
  std::span<std::string> truncations{};      ///< N, macro mode: StepResult::truncation.
  std::span<double> path_length{};           ///< N: StepResult::path_length [m].
  std::span<std::uint64_t> pushes_attempted{};  ///< N, macro mode: StepResult::pushes_attempted.
  std::span<std::uint64_t> pushes_succeeded{};  ///< N, macro mode: StepResult::pushes_succeeded.
  std::span<std::uint64_t> contact_pushes{};    ///< N, macro mode: StepResult::contact_pushes.
};

/// N Envs built from one ScenarioSource and EnvConfig, and the threads that
/// step them: the calling thread and num_threads - 1 workers (with one
/// thread, everything runs in the calling thread). Each thread steps its own
/// contiguous share of the envs, batch after batch, so that their state
/// stays in its core's caches, and then takes over what is left of the
/// others' shares, so that a slow env (a long macro) or a late thread does
/// not hold up the batch. Between batches a worker spins for at most 100
/// microseconds (waking a sleeping thread takes about as long as a batch of
/// velocity steps), then sleeps on a condition variable; it does not spin
/// at all while the batches come further apart than that. Envs that are not
/// stepped cost no CPU.
///
/// Env i keeps its own episode: reset() and the autoreset seeds choose it,
/// as Env::reset() does. An exception thrown by an env inside a batch is
/// caught in its thread, the other envs finish the batch, and the one of
/// the lowest-numbered env is rethrown in the calling thread; the outputs of
/// that batch are then incomplete. Calls from several threads at once are
/// serialised.
class VectorEnv {
 public:
  /// Throws std::invalid_argument naming num_envs or num_threads when 0, and
  /// what Env's constructor throws for a bad source or config. num_threads
  /// is capped at num_envs.
  VectorEnv(ScenarioSource source, const EnvConfig& config, std::size_t num_envs, std::size_t num_threads);
  /// Stops and joins the worker threads.
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  /// N: the number of envs.
  std::size_t size() const { return envs_.size(); }
  /// Threads that step the envs, the calling thread included.
  std::size_t threads() const { return threads_; }
  const EnvConfig& config() const { return config_; }
  const ObservationLayout& layout() const { return envs_.front().layout(); }
  std::size_t observation_size() const { return layout().size(); }
  /// Bytes of one env's image: image_height x image_width x 3.
  std::size_t image_size() const;
  /// Macro mode: K D actions per env; 0 in velocity mode.
  std::size_t action_count() const { return envs_.front().action_count(); }

  /// Env i (throws std::out_of_range). Not to be used while a batch runs.
  Env& env(std::size_t i);
  const Env& env(std::size_t i) const;

  /// Starts an episode in every env, env i with seeds[i] (N seeds), and
  /// writes every row of `out`. No autoreset is pending afterwards.
  void reset(std::span<const std::uint64_t> seeds, const VectorOutputs& out);
  /// Starts an episode in the envs with mask[i] != 0 only (N flags), with
  /// seeds[i], and writes their rows; the other envs keep their episodes and
  /// pending autoresets, and their rows of `out` are not written.
  void reset(std::span<const std::uint64_t> seeds, std::span<const std::uint8_t> mask, const VectorOutputs& out);

  /// Velocity mode: env i drives with wheel speeds wheel_speeds[2 i] (left)
  /// and wheel_speeds[2 i + 1] (right) for one control period, as
  /// Env::step(), or, when its previous step ended its episode (terminated
  /// or truncated), is reset with autoreset_seeds[i] instead and ignores its
  /// action. N x 2 speeds and N seeds (the seeds of envs that are not reset
  /// are ignored). Throws std::logic_error in macro mode or before reset(),
  /// std::invalid_argument for wrong sizes, before any env runs.
  void step(std::span<const double> wheel_speeds, std::span<const std::uint64_t> autoreset_seeds,
            const VectorOutputs& out);
  /// Macro mode: as step(), with env i running Env::step_macro(actions[i]).
  /// Throws std::out_of_range for an action outside [0, action_count()),
  /// std::logic_error in velocity mode or before reset(), before any env
  /// runs.
  void step_macro(std::span<const std::int64_t> actions, std::span<const std::uint64_t> autoreset_seeds,
                  const VectorOutputs& out);

  /// One flag per env: 1 where the previous step ended the episode, so that
  /// the next step resets the env.
  std::span<const std::uint8_t> autoreset_pending() const { return pending_; }

  /// Macro mode: every env's Env::action_mask(), N x action_count() flags,
  /// computed in the threads. Throws std::logic_error in velocity mode or
  /// before reset().
  void action_masks(std::span<std::uint8_t> masks);

 private:
  class Pool;

  /// Calls task(i) for every env i in the threads and returns when all are
  /// done; rethrows the exception of the lowest-numbered env that threw.
  template <class Task>
  void for_each_env(const Task& task);
  void run(void (*call)(const void*, std::size_t), const void* task);
  void check_index(std::size_t i) const;
  void check_outputs(const VectorOutputs& out) const;
  void check_started(const char* what) const;
  /// Resets env i with `seed` and writes its row.
  void reset_one(std::size_t i, std::uint64_t seed, const VectorOutputs& out);
  /// Copies env i's Env::image() into its row of out.images.
  void copy_image(std::size_t i, const VectorOutputs& out) const;
  /// Writes env i's row after a step.
  void write_row(std::size_t i, const StepResult& result, const VectorOutputs& out);

  EnvConfig config_;
  std::vector<Env> envs_;
  std::size_t threads_ = 1;
  std::vector<std::uint8_t> pending_;
  bool started_ = false;
  std::vector<std::exception_ptr> errors_;
  std::mutex call_mutex_;
  std::unique_ptr<Pool> pool_;
};

}  // namespace terraclean::env
