#pragma once
/// A latest-value slot between one producer (the control loop) and any
/// number of consumers (the console's client threads). publish() replaces
/// the value and never waits for a consumer: its lock is held only to swap a
/// pointer, never while a consumer serialises or sends, so a slow or dead
/// browser cannot slow the loop. Consumers see only the newest value, and
/// skip any they were too slow for.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

namespace terraclean::console {

template <typename T>
class LatestSlot {
 public:
  /// Makes `value` the newest. Thread-safe; O(1).
  void publish(std::shared_ptr<const T> value) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      value_.swap(value);
      ++generation_;
    }
    changed_.notify_all();
    // The old value, if this held its last reference, is freed here, outside the lock.
  }

  /// The newest value and its generation (0 and nullptr before the first publish).
  std::pair<std::shared_ptr<const T>, std::uint64_t> latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return {value_, generation_};
  }

  /// Waits up to `timeout` for a value newer than generation `seen`, or for
  /// close(). The newest value and its generation; nullptr when none came.
  std::pair<std::shared_ptr<const T>, std::uint64_t> wait_newer(std::uint64_t seen,
                                                                 std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return closed_ || generation_ != seen; });
    if (generation_ == seen) {
      return {nullptr, seen};
    }
    return {value_, generation_};
  }

  /// Wakes every waiter for good.
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    changed_.notify_all();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::shared_ptr<const T> value_;
  std::uint64_t generation_ = 0;
  bool closed_ = false;
};

}  // namespace terraclean::console
