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
#include "terraclean/env/task_pool.hpp"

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
  std::span<MacroFailure> macro_failures{};  ///< N, macro mode: StepResult::macro_failure.
  std::span<std::string> truncations{};      ///< N, macro mode: StepResult::truncation.
  std::span<double> path_length{};           ///< N: StepResult::path_length [m].
  std::span<std::uint64_t> pushes_attempted{};  ///< N, macro mode: StepResult::pushes_attempted.
  std::span<std::uint64_t> pushes_succeeded{};  ///< N, macro mode: StepResult::pushes_succeeded.
  std::span<std::uint64_t> contact_pushes{};    ///< N, macro mode: StepResult::contact_pushes.
};

/// N Envs built from one ScenarioSource and EnvConfig, and the threads that
/// step them: a TaskPool of the calling thread and num_threads - 1 workers
/// (with one thread, everything runs in the calling thread). Each thread
/// steps its own contiguous share of the envs, batch after batch, so that
/// their state stays in its core's caches, and then takes over what is left
/// of the others' shares, so that a slow env (a long macro) or a late
/// thread does not hold up the batch. Envs that are not stepped cost no CPU.
///
/// A step can also run asynchronously, as EnvPool's send and recv do:
/// start_step() hands the batch to the workers and returns at once, the
/// caller works meanwhile (a policy's forward pass), and finish_step() takes
/// the envs no worker has started and waits for the rest. The results are
/// those of step(), bit for bit.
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
  /// Finishes a started step (its `out` must still be valid), then stops
  /// and joins the worker threads.
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  /// N: the number of envs.
  std::size_t size() const { return envs_.size(); }
  /// Threads that step the envs, the calling thread included.
  std::size_t threads() const { return pool_->threads(); }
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

  /// step() and step_macro() in two halves: start_*() checks the arguments
  /// (throwing as step() does, before any env runs), copies the actions and
  /// seeds, and returns while the workers step the envs; `out` must stay
  /// valid, and unread, until finish_step(). finish_step() returns when the
  /// batch is done and rethrows an env's exception as step() does. Any other
  /// call between the two throws std::logic_error; so does finish_step()
  /// without a started step. With one thread, finish_step() does all the
  /// work.
  void start_step(std::span<const double> wheel_speeds, std::span<const std::uint64_t> autoreset_seeds,
                  const VectorOutputs& out);
  void start_step_macro(std::span<const std::int64_t> actions, std::span<const std::uint64_t> autoreset_seeds,
                        const VectorOutputs& out);
  void finish_step();
  /// True between start_step() (or start_step_macro()) and finish_step().
  bool step_started() const;

  /// The running batch's work for env i; an exception goes to the batch's
  /// errors. For the pool's threads only.
  void run_task(std::size_t i);

  /// One flag per env: 1 where the previous step ended the episode, so that
  /// the next step resets the env.
  std::span<const std::uint8_t> autoreset_pending() const { return pending_; }

  /// Macro mode: every env's Env::action_mask(), N x action_count() flags,
  /// computed in the threads. Throws std::logic_error in velocity mode or
  /// before reset().
  void action_masks(std::span<std::uint8_t> masks);

 private:
  /// What a batch does for each env.
  enum class BatchKind { reset, step, step_macro, masks };
  struct Batch {
    BatchKind kind = BatchKind::reset;
    VectorOutputs out;
  };

  /// Hands batch `kind` to the pool; its inputs are in the members below.
  void start_batch(BatchKind kind, const VectorOutputs& out);
  /// Waits for the started batch; rethrows the exception of the
  /// lowest-numbered env that threw.
  void finish_batch();
  /// Runs batch `kind` whole (TaskPool::run()).
  void run_batch(BatchKind kind, const VectorOutputs& out);
  void rethrow_first_error();
  /// Checks a step's arguments and copies them for the batch.
  void prepare_step(std::span<const double> wheel_speeds, std::span<const std::uint64_t> autoreset_seeds,
                    const VectorOutputs& out);
  void prepare_step_macro(std::span<const std::int64_t> actions, std::span<const std::uint64_t> autoreset_seeds,
                          const VectorOutputs& out);
  void check_index(std::size_t i) const;
  void check_outputs(const VectorOutputs& out) const;
  void check_started(const char* what) const;
  /// Throws std::logic_error naming `what` while a started step runs.
  void check_not_started(const char* what) const;
  /// Resets env i with `seed` and writes its row.
  void reset_one(std::size_t i, std::uint64_t seed, const VectorOutputs& out);
  /// Draws env i's Env::image() into its row of out.images.
  void copy_image(std::size_t i, const VectorOutputs& out) const;
  /// Writes env i's row after a step.
  void write_row(std::size_t i, const StepResult& result, const VectorOutputs& out);

  EnvConfig config_;
  std::vector<Env> envs_;
  std::vector<std::uint8_t> pending_;
  bool started_ = false;
  std::vector<std::exception_ptr> errors_;
  std::mutex call_mutex_;
  // The inputs of the batch that runs, copied so that the caller's may go.
  Batch batch_;
  std::vector<std::uint64_t> seeds_;         ///< N: reset or autoreset seeds.
  std::vector<std::uint8_t> reset_mask_;     ///< N, or empty for every env.
  std::vector<double> wheel_speeds_;         ///< N x 2.
  std::vector<std::int64_t> macro_actions_;  ///< N.
  std::span<std::uint8_t> masks_;            ///< N x action_count(), for action_masks().
  std::unique_ptr<TaskPool> pool_;
};

}  // namespace terraclean::env
