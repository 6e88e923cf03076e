#include "terraclean/env/task_pool.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

namespace terraclean::env {

namespace {

using Clock = std::chrono::steady_clock;

/// How long a thread spins before it sleeps: a worker waiting for the next
/// batch, or the calling thread waiting for the workers' last tasks. Waking
/// a sleeping thread takes tens of microseconds (more on a virtual machine),
/// as long as a whole batch of velocity steps; spinning this long catches a
/// batch that follows the last one closely. A worker whose last wait was
/// longer than this does not spin before the next one.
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

// Each chunk's cursor packs the batch's generation (high 32 bits) with its
// next task (low 32 bits), so that a thread that comes late can never claim
// a task of a later batch.
constexpr std::uint64_t kIndex = 0xFFFF'FFFFU;

std::uint64_t tag(std::uint64_t generation) { return (generation & kIndex) << 32U; }

}  // namespace

TaskPool::TaskPool(std::size_t threads, std::size_t tasks) : count_(tasks) {
  if (threads == 0) {
    throw std::invalid_argument("TaskPool: threads must be at least 1, got 0");
  }
  if (tasks == 0 || tasks > kIndex) {
    throw std::invalid_argument("TaskPool: tasks must be in [1, 2^32 - 1], got " + std::to_string(tasks));
  }
  chunk_count_ = threads;
  chunks_ = std::make_unique<Chunk[]>(threads);
  for (std::size_t t = 0; t < threads; ++t) {
    chunks_[t].begin = t * tasks / threads;
    chunks_[t].end = (t + 1) * tasks / threads;
  }
  workers_.reserve(threads - 1);
  for (std::size_t t = 1; t < threads; ++t) {
    workers_.emplace_back([this, t] { work(t); });
  }
}

TaskPool::~TaskPool() {
  if (started_) {
    finish();
  }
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

void TaskPool::run(Call call, const void* context) {
  if (started_) {
    throw std::logic_error("TaskPool: run() while a batch is started; finish() it first");
  }
  publish(call, context, /*workers_spin_after=*/true);
  finish();
}

void TaskPool::start(Call call, const void* context) {
  if (started_) {
    throw std::logic_error("TaskPool: start() while a batch is started; finish() it first");
  }
  // The caller is away until finish(), doing its own work: workers that
  // spin after this batch would only take its core.
  publish(call, context, /*workers_spin_after=*/false);
}

void TaskPool::finish() {
  if (!started_) {
    throw std::logic_error("TaskPool: finish() without a started batch");
  }
  drain(0, started_generation_, started_call_, started_context_);
  wait_done();
  started_ = false;
}

void TaskPool::publish(Call call, const void* context, bool workers_spin_after) {
  bool sleepers = false;
  {
    const std::lock_guard lock(mutex_);
    const std::uint64_t generation = ++generation_;
    call_ = call;
    context_ = context;
    spin_after_ = workers_spin_after;
    published_at_ = Clock::now();
    done_count_.store(0, std::memory_order_relaxed);
    for (std::size_t t = 0; t < chunk_count_; ++t) {
      chunks_[t].cursor.store(tag(generation) | chunks_[t].begin, std::memory_order_release);
    }
    sleepers = sleeping_ > 0;
    started_generation_ = generation;
  }
  // Only now, with the mutex free: a spinning worker that sees the batch
  // takes the mutex next, and one that found it held would sleep in the
  // kernel, costing the batch a wake-up (tens of microseconds).
  published_.store(started_generation_, std::memory_order_release);
  started_call_ = call;
  started_context_ = context;
  started_ = true;
  if (sleepers) {
    wake_.notify_all();
  }
}

void TaskPool::wait_done() {
  const auto done = [&] { return done_count_.load(std::memory_order_acquire) == count_; };
  if (!spin_until(done)) {
    std::unique_lock lock(mutex_);
    caller_waiting_ = true;
    done_.wait(lock, done);
    caller_waiting_ = false;
  }
}

/// Claims and runs tasks of batch `generation`: thread t's own chunk first,
/// then what is left of the others'.
void TaskPool::drain(std::size_t t, std::uint64_t generation, Call call, const void* context) {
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
      call(context, static_cast<std::size_t>(cursor & kIndex));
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

void TaskPool::work(std::size_t t) {
  std::uint64_t seen = 0;
  bool spin = true;
  for (;;) {
    // Spin only while batches follow each other within kSpin: a caller
    // that takes longer between batches (a policy's forward pass) gets a
    // worker that sleeps at once, instead of one that burns kSpin a batch.
    // idle_since: this thread is done with its last batch.
    const Clock::time_point idle_since = Clock::now();
    if (spin) {
      spin_until([&] {
        return published_.load(std::memory_order_acquire) != seen || stopping_flag_.load(std::memory_order_acquire);
      });
    }
    Call call = nullptr;
    const void* context = nullptr;
    bool spin_after = true;
    Clock::time_point published_at;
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
      context = context_;
      spin_after = spin_after_;
      published_at = published_at_;
    }
    // The caller's pace, not this thread's: the gap between the end of the
    // last batch and this one's publication, without the time a sleeping
    // worker takes to wake (which on a virtual machine can itself exceed
    // kSpin, and would keep a worker asleep for good).
    spin = spin_after && published_at - idle_since < kSpin;
    drain(t, seen, call, context);
  }
}

}  // namespace terraclean::env
