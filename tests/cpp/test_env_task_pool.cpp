// TaskPool runs every task of every batch exactly once, in the calling
// thread and its workers, whole or started and finished later.

#include "terraclean/env/task_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace terraclean::env {
namespace {

/// A batch that counts how often each task ran, and in which thread.
struct Tally {
  explicit Tally(std::size_t tasks) : runs(tasks) {}
  std::vector<std::atomic<int>> runs;
  std::atomic<int> total{0};
  std::atomic<int> off_caller{0};  ///< Tasks run in a thread other than the caller's.
  std::thread::id caller = std::this_thread::get_id();

  static void count(const void* context, std::size_t task) {
    auto& tally = *static_cast<Tally*>(const_cast<void*>(context));
    tally.runs[task].fetch_add(1);
    tally.total.fetch_add(1);
    if (std::this_thread::get_id() != tally.caller) {
      tally.off_caller.fetch_add(1);
    }
  }

  void expect_each_ran(int times) const {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      EXPECT_EQ(runs[i].load(), times) << "task " << i;
    }
  }
};

TEST(EnvTaskPool, EveryTaskRunsOnceABatchForAnyThreadCount) {
  for (const std::size_t threads : {1U, 2U, 3U, 8U}) {
    for (const std::size_t tasks : {1U, 2U, 7U, 64U}) {
      TaskPool pool(threads, tasks);
      Tally tally(tasks);
      for (int batch = 0; batch < 200; ++batch) {
        pool.run(&Tally::count, &tally);
        ASSERT_EQ(tally.total.load(), (batch + 1) * static_cast<int>(tasks)) << threads << " threads, " << tasks;
      }
      tally.expect_each_ran(200);
    }
  }
}

TEST(EnvTaskPool, OneThreadRunsEverythingInTheCaller) {
  TaskPool pool(1, 5);
  Tally tally(5);
  pool.start(&Tally::count, &tally);
  EXPECT_EQ(tally.total.load(), 0);  // no worker: finish() does the work
  pool.finish();
  tally.expect_each_ran(1);
  EXPECT_EQ(tally.off_caller.load(), 0);
}

TEST(EnvTaskPool, WorkersRunAStartedBatchWhileTheCallerIsAway) {
  TaskPool pool(2, 6);
  Tally tally(6);
  pool.start(&Tally::count, &tally);
  EXPECT_TRUE(pool.started());
  // The worker takes its own share and then the caller's. A generous bound:
  // the worker only has to be scheduled once in ten seconds.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (tally.total.load() < 6 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(tally.off_caller.load(), 6);
  pool.finish();
  EXPECT_FALSE(pool.started());
  tally.expect_each_ran(1);
}

TEST(EnvTaskPool, StartedBatchesFollowEachOther) {
  TaskPool pool(3, 10);
  Tally tally(10);
  for (int batch = 0; batch < 500; ++batch) {
    pool.start(&Tally::count, &tally);
    pool.finish();
  }
  tally.expect_each_ran(500);
}

TEST(EnvTaskPool, MisuseIsRefused) {
  EXPECT_THROW(TaskPool(0, 4), std::invalid_argument);
  EXPECT_THROW(TaskPool(2, 0), std::invalid_argument);
  TaskPool pool(2, 4);
  Tally tally(4);
  EXPECT_THROW(pool.finish(), std::logic_error);
  pool.start(&Tally::count, &tally);
  EXPECT_THROW(pool.start(&Tally::count, &tally), std::logic_error);
  pool.finish();
  tally.expect_each_ran(1);
}

TEST(EnvTaskPool, APoolGoneWithAStartedBatchFinishesItFirst) {
  Tally tally(8);
  {
    TaskPool pool(2, 8);
    pool.start(&Tally::count, &tally);
  }
  tally.expect_each_ran(1);
}

}  // namespace
}  // namespace terraclean::env
