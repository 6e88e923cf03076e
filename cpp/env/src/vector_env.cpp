#include "terraclean/env/vector_env.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <stdexcept>
#include <thread>

namespace terraclean::env {

namespace {

using Clock = std::chrono::steady_clock;

/// How long a thread spins before it sleeps: a worker waiting for the next
/// batch, or the calling thread waiting for the workers' last tasks. Waking
/// a sleeping thread takes tens of microseconds (more on a virtual machine),
/// as long as a whole batch of velocity steps; spinning this long catches a
/// batch that follows the last one closely, and an env that is not stepped
/// costs no CPU. A worker whose last wait was longer than this does not spin
/// before the next one.
constexpr auto kSpin = std::chrono::microseconds(100);

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

/// Spins until done() or kSpin has passed; returns done().
template <class Done>
bool spin_until(const Done& done) {
  const Clock::time_point deadline = Clock::now() + kSpin;
  for (unsigned k = 1;; ++k) {
    if (done()) {
      return true;
    }
    cpu_relax();
    if (k % 64 == 0 && Clock::now() >= deadline) {
      return done();
    }
  }
}

}  // namespace

/// The worker threads. Thread t (0 is the calling thread, 1... the
/// workers) owns a contiguous chunk of the tasks, so that an env is stepped
/// by the same thread batch after batch and its state stays in that core's
/// caches; a thread that is done with its chunk takes the remaining tasks of
/// the others, so that a worker that the OS does not schedule in time only
/// means that the others do more. A batch is published under the mutex with
/// a new generation number, and each chunk's cursor packs that generation
/// (high 32 bits) with its next task (low 32 bits), so that a thread that
/// comes late can never claim a task of a later batch. The calling thread
/// waits for the tasks to be done, not for the workers. Between batches the
/// workers spin for up to kSpin, then sleep on a condition variable.
class VectorEnv::Pool {
 public:
  using Call = void (*)(const void*, std::size_t);

  /// `threads` - 1 workers for batches of `count` tasks.
  Pool(std::size_t threads, std::size_t count) : count_(count), chunks_(std::make_unique<Chunk[]>(threads)) {
    for (std::size_t t = 0; t < threads; ++t) {
      chunks_[t].begin = t * count / threads;
      chunks_[t].end = (t + 1) * count / threads;
    }
    chunk_count_ = threads;
    workers_.reserve(threads - 1);
    for (std::size_t t = 1; t < threads; ++t) {
      workers_.emplace_back([this, t] { work(t); });
    }
  }

  ~Pool() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
      stopping_flag_.store(true, std::memory_order_release);
    }
    wake_.notify_all();
    for (std::thread& worker : workers_) {
      worker.join();
    }
  }

  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  /// Runs call(task, i) for every task i in the workers and this thread;
  /// `call` must not throw.
  void run(Call call, const void* task) {
    std::uint64_t generation = 0;
    bool sleepers = false;
    {
      const std::lock_guard lock(mutex_);
      generation = ++generation_;
      call_ = call;
      task_ = task;
      done_count_.store(0, std::memory_order_relaxed);
      for (std::size_t t = 0; t < chunk_count_; ++t) {
        chunks_[t].cursor.store(tag(generation) | chunks_[t].begin, std::memory_order_release);
      }
      published_.store(generation, std::memory_order_release);
      sleepers = sleeping_ > 0;
    }
    if (sleepers) {
      wake_.notify_all();
    }
    drain(0, generation, call, task);
    const auto done = [&] { return done_count_.load(std::memory_order_acquire) == count_; };
    if (!spin_until(done)) {
      std::unique_lock lock(mutex_);
      caller_waiting_ = true;
      done_.wait(lock, done);
      caller_waiting_ = false;
    }
  }

 private:
  /// A thread's share of the tasks, and the next one not yet claimed.
  struct alignas(64) Chunk {
    std::atomic<std::uint64_t> cursor{0};
    std::size_t begin = 0;
    std::size_t end = 0;
  };

  static constexpr std::uint64_t kIndex = 0xFFFF'FFFFU;
  static std::uint64_t tag(std::uint64_t generation) { return (generation & kIndex) << 32U; }

  /// Claims and runs tasks of batch `generation`: thread t's own chunk
  /// first, then what is left of the others'.
  void drain(std::size_t t, std::uint64_t generation, Call call, const void* task) {
    const std::uint64_t batch = tag(generation);
    for (std::size_t k = 0; k < chunk_count_; ++k) {
      Chunk& chunk = chunks_[(t + k) % chunk_count_];
      std::uint64_t cursor = chunk.cursor.load(std::memory_order_acquire);
      for (;;) {
        if ((cursor & ~kIndex) != batch) {
          return;  // the batch is over
        }
        if ((cursor & kIndex) >= chunk.end) {
          break;  // this chunk is done: help with the next
        }
        if (!chunk.cursor.compare_exchange_weak(cursor, cursor + 1, std::memory_order_acq_rel,
                                                std::memory_order_acquire)) {
          continue;
        }
        call(task, static_cast<std::size_t>(cursor & kIndex));
        if (done_count_.fetch_add(1, std::memory_order_acq_rel) + 1 == count_) {
          const std::lock_guard lock(mutex_);
          if (caller_waiting_) {
            done_.notify_one();
          }
          return;
        }
        cursor = chunk.cursor.load(std::memory_order_acquire);
      }
    }
  }

  void work(std::size_t t) {
    std::uint64_t seen = 0;
    bool spin = true;
    for (;;) {
      // Spin only while batches follow each other within kSpin: a caller
      // that takes longer between steps (a policy's forward pass) gets a
      // worker that sleeps at once, instead of one that burns kSpin a batch.
      const Clock::time_point idle_since = Clock::now();
      if (spin) {
        spin_until([&] {
          return published_.load(std::memory_order_acquire) != seen || stopping_flag_.load(std::memory_order_acquire);
        });
      }
      Call call = nullptr;
      const void* task = nullptr;
      {
        std::unique_lock lock(mutex_);
        if (!stopping_ && generation_ == seen) {
          ++sleeping_;
          wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
          --sleeping_;
        }
        if (stopping_) {
          return;
        }
        seen = generation_;
        call = call_;
        task = task_;
      }
      spin = Clock::now() - idle_since < kSpin;
      drain(t, seen, call, task);
    }
  }

  const std::size_t count_;
  std::unique_ptr<Chunk[]> chunks_;
  std::size_t chunk_count_ = 0;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;  ///< A batch was published, or the pool stops.
  std::condition_variable done_;  ///< The batch's last task is done.
  // Guarded by mutex_:
  std::uint64_t generation_ = 0;
  Call call_ = nullptr;
  const void* task_ = nullptr;
  bool stopping_ = false;
  std::size_t sleeping_ = 0;     ///< Workers waiting on wake_.
  bool caller_waiting_ = false;  ///< The calling thread waits on done_.
  // Read without the mutex:
  std::atomic<std::uint64_t> published_{0};  ///< generation_, for spinning workers.
  std::atomic<bool> stopping_flag_{false};   ///< stopping_, for spinning workers.
  std::atomic<std::size_t> done_count_{0};
};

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
  threads_ = std::min(num_threads, num_envs);
  pending_.assign(num_envs, 0);
  errors_.resize(num_envs);
  if (threads_ > 1) {
    pool_ = std::make_unique<Pool>(threads_, num_envs);
  }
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

void VectorEnv::run(void (*call)(const void*, std::size_t), const void* task) {
  if (pool_) {
    pool_->run(call, task);
  } else {
    for (std::size_t i = 0; i < envs_.size(); ++i) {
      call(task, i);
    }
  }
  const auto first =
      std::find_if(errors_.begin(), errors_.end(), [](const std::exception_ptr& e) { return e != nullptr; });
  if (first != errors_.end()) {
    const std::exception_ptr error = *first;
    std::fill(errors_.begin(), errors_.end(), nullptr);
    std::rethrow_exception(error);
  }
}

template <class Task>
void VectorEnv::for_each_env(const Task& task) {
  struct Context {
    const Task* task;
    std::vector<std::exception_ptr>* errors;
  };
  const Context context{&task, &errors_};
  run(
      [](const void* pointer, std::size_t i) {
        const Context& c = *static_cast<const Context*>(pointer);
        try {
          (*c.task)(i);
        } catch (...) {
          (*c.errors)[i] = std::current_exception();
        }
      },
      &context);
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
  const std::vector<std::uint8_t> image = envs_[i].image();
  if (image.size() != image_size()) {
    throw std::logic_error("VectorEnv: env " + std::to_string(i) + " drew " + std::to_string(image.size()) +
                           " image bytes, not " + std::to_string(image_size()));
  }
  std::copy(image.begin(), image.end(), out.images.begin() + i * image_size());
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
  put(out.macro_failures, i, std::string());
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

void VectorEnv::reset(std::span<const std::uint64_t> seeds, const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  check_input(seeds, envs_.size(), "seeds");
  check_outputs(out);
  for_each_env([&](std::size_t i) { reset_one(i, seeds[i], out); });
  started_ = true;
}

void VectorEnv::reset(std::span<const std::uint64_t> seeds, std::span<const std::uint8_t> mask,
                      const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  check_input(seeds, envs_.size(), "seeds");
  check_input(mask, envs_.size(), "mask");
  check_outputs(out);
  if (!started_ && std::find(mask.begin(), mask.end(), std::uint8_t{0}) != mask.end()) {
    throw std::logic_error("VectorEnv: the first reset() must reset every env");
  }
  for_each_env([&](std::size_t i) {
    if (mask[i] != 0) {
      reset_one(i, seeds[i], out);
    }
  });
  started_ = true;
}

void VectorEnv::step(std::span<const double> wheel_speeds, std::span<const std::uint64_t> autoreset_seeds,
                     const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  if (config_.action_mode != ActionMode::velocity) {
    throw std::logic_error("VectorEnv: step() takes wheel speeds, in velocity mode; use step_macro() in macro mode");
  }
  check_started("step");
  check_input(wheel_speeds, 2 * envs_.size(), "wheel_speeds (2 per env)");
  check_input(autoreset_seeds, envs_.size(), "autoreset_seeds");
  check_outputs(out);
  for_each_env([&](std::size_t i) {
    if (pending_[i] != 0) {
      reset_one(i, autoreset_seeds[i], out);
    } else {
      write_row(i, envs_[i].step(wheel_speeds[2 * i], wheel_speeds[2 * i + 1]), out);
    }
  });
}

void VectorEnv::step_macro(std::span<const std::int64_t> actions, std::span<const std::uint64_t> autoreset_seeds,
                           const VectorOutputs& out) {
  const std::lock_guard lock(call_mutex_);
  if (config_.action_mode != ActionMode::macro) {
    throw std::logic_error("VectorEnv: step_macro() is for macro mode; use step() in velocity mode");
  }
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
  for_each_env([&](std::size_t i) {
    if (pending_[i] != 0) {
      reset_one(i, autoreset_seeds[i], out);
    } else {
      write_row(i, envs_[i].step_macro(static_cast<std::size_t>(actions[i])), out);
    }
  });
}

void VectorEnv::action_masks(std::span<std::uint8_t> masks) {
  const std::lock_guard lock(call_mutex_);
  if (config_.action_mode != ActionMode::macro) {
    throw std::logic_error("VectorEnv: action_masks() is for macro mode");
  }
  check_started("action_masks");
  const std::size_t count = action_count();
  check_input(std::span<const std::uint8_t>(masks), envs_.size() * count, "masks");
  for_each_env([&](std::size_t i) {
    const std::vector<std::uint8_t> mask = envs_[i].action_mask();
    if (mask.size() != count) {
      throw std::logic_error("VectorEnv: env " + std::to_string(i) + " gave " + std::to_string(mask.size()) +
                             " mask flags, not " + std::to_string(count));
    }
    std::copy(mask.begin(), mask.end(), masks.begin() + i * count);
  });
}

}  // namespace terraclean::env
