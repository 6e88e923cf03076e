#pragma once
/// A fixed pool of threads that runs batches of tasks 0 .. N-1, for
/// VectorEnv: every batch runs every task exactly once, whichever thread
/// takes it.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace terraclean::env {

/// `threads` threads, the calling thread and threads - 1 workers, that run
/// batches of `tasks` tasks. Thread t (0 is the calling thread) owns a
/// contiguous share of the tasks, so that a task runs in the same thread
/// batch after batch and its data stays in that core's caches; a thread
/// that is done with its share takes the remaining tasks of the others, so
/// that a thread the OS does not schedule in time only means that the
/// others do more.
///
/// A batch is either run() whole, or start()ed and later finish()ed: between
/// the two the calling thread is free for other work (a policy's forward
/// pass) while the workers run the tasks, and finish() takes what they have
/// not claimed yet. With one thread there are no workers, and finish() runs
/// every task.
///
/// Between batches a worker spins for at most 100 microseconds (waking a
/// sleeping thread takes about as long as a batch of short tasks, or
/// longer), then sleeps on a condition variable; it does not spin at all
/// while the caller publishes batches further apart than that, nor after a batch that was start()ed (its
/// caller is busy with its own work, and spinning would take its core). A
/// pool with no batch costs no CPU.
///
/// Not thread-safe: one thread at a time calls run(), start() and finish().
class TaskPool {
 public:
  /// Runs one task: `context` is the batch's, `task` in [0, tasks). It must
  /// not throw.
  using Call = void (*)(const void* context, std::size_t task);

  /// Throws std::invalid_argument when threads or tasks is 0, or tasks is
  /// 2^32 or more.
  TaskPool(std::size_t threads, std::size_t tasks);
  /// Finishes a started batch, then stops and joins the workers.
  ~TaskPool();
  TaskPool(const TaskPool&) = delete;
  TaskPool& operator=(const TaskPool&) = delete;

  std::size_t threads() const { return chunk_count_; }
  std::size_t tasks() const { return count_; }
  /// True between start() and finish().
  bool started() const { return started_; }

  /// Runs call(context, i) for every task i, in the workers and the calling
  /// thread, and returns when all are done.
  void run(Call call, const void* context);
  /// Hands a batch to the workers and returns at once; `context` must stay
  /// valid until finish(). Throws std::logic_error when a batch is started.
  void start(Call call, const void* context);
  /// Runs the started batch's tasks that no worker has claimed, then waits
  /// for the others. Throws std::logic_error when no batch is started.
  void finish();

 private:
  /// A thread's share of the tasks, and the next one not yet claimed.
  struct alignas(64) Chunk {
    std::atomic<std::uint64_t> cursor{0};
    std::size_t begin = 0;
    std::size_t end = 0;
  };

  /// Hands the batch to the workers; `workers_spin_after` says whether they
  /// spin for the next batch when done with this one.
  void publish(Call call, const void* context, bool workers_spin_after);
  void drain(std::size_t t, std::uint64_t generation, Call call, const void* context);
  void wait_done();
  void work(std::size_t t);

  const std::size_t count_;
  std::size_t chunk_count_ = 0;
  std::unique_ptr<Chunk[]> chunks_;
  std::vector<std::thread> workers_;
  bool started_ = false;
  // The started batch, for finish(); the calling thread's own copy.
  std::uint64_t started_generation_ = 0;
  Call started_call_ = nullptr;
  const void* started_context_ = nullptr;

  std::mutex mutex_;
  std::condition_variable wake_;  ///< A batch was published, or the pool stops.
  std::condition_variable done_;  ///< The batch's last task is done.
  // Guarded by mutex_:
  std::uint64_t generation_ = 0;
  Call call_ = nullptr;
  const void* context_ = nullptr;
  bool spin_after_ = true;
  std::chrono::steady_clock::time_point published_at_{};  ///< When the batch was published.
  bool stopping_ = false;
  std::size_t sleeping_ = 0;     ///< Workers waiting on wake_.
  bool caller_waiting_ = false;  ///< The calling thread waits on done_.
  // Read without the mutex:
  std::atomic<std::uint64_t> published_{0};  ///< generation_, for spinning workers.
  std::atomic<bool> stopping_flag_{false};   ///< stopping_, for spinning workers.
  std::atomic<std::size_t> done_count_{0};
};

}  // namespace terraclean::env
