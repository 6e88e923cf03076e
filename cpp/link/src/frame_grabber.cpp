// The newest frame of a camera read on its own thread.

#include "terraclean/link/frame_grabber.hpp"

namespace terraclean::link {

/// State the reader thread shares with the grabber; it outlives the grabber
/// when the reader has to be left behind.
struct FrameGrabber::Shared {
  std::unique_ptr<vision::FrameSource> source;
  std::mutex mutex;
  std::condition_variable changed;
  std::optional<vision::Frame> latest;  ///< Not yet taken.
  bool ended = false;                   ///< The source gave no more frames.
  bool stopping = false;
  bool reader_done = false;
  std::uint64_t skipped = 0;
};

FrameGrabber::FrameGrabber(std::unique_ptr<vision::FrameSource> source, std::chrono::milliseconds timeout)
    : shared_(std::make_shared<Shared>()), timeout_(timeout) {
  shared_->source = std::move(source);
  reader_ = std::thread([shared = shared_] {
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(shared->mutex);
        if (shared->stopping) {
          break;
        }
      }
      std::optional<vision::Frame> frame;
      try {
        frame = shared->source->next();
      } catch (...) {
        frame.reset();
      }
      std::lock_guard<std::mutex> lock(shared->mutex);
      if (!frame) {
        shared->ended = true;
        break;
      }
      if (shared->latest) {
        ++shared->skipped;
      }
      shared->latest = std::move(frame);
      shared->changed.notify_all();
    }
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->reader_done = true;
    shared->ended = true;
    shared->changed.notify_all();
  });
}

FrameGrabber::~FrameGrabber() {
  std::unique_lock<std::mutex> lock(shared_->mutex);
  shared_->stopping = true;
  const bool done = shared_->changed.wait_for(lock, std::chrono::seconds(1), [&] { return shared_->reader_done; });
  lock.unlock();
  if (done) {
    reader_.join();
  } else {
    reader_.detach();  // it holds `shared_` and ends when its read returns
  }
}

bool FrameGrabber::wait_for_frame(std::chrono::milliseconds timeout) {
  if (lost_) {
    return true;
  }
  std::unique_lock<std::mutex> lock(shared_->mutex);
  return shared_->changed.wait_for(lock, timeout, [&] { return shared_->latest.has_value() || shared_->ended; });
}

std::optional<vision::Frame> FrameGrabber::next() {
  if (lost_) {
    return std::nullopt;
  }
  std::unique_lock<std::mutex> lock(shared_->mutex);
  shared_->changed.wait_for(lock, timeout_, [&] { return shared_->latest.has_value() || shared_->ended; });
  if (!shared_->latest) {
    lost_ = true;
    return std::nullopt;
  }
  vision::Frame frame = std::move(*shared_->latest);
  shared_->latest.reset();
  frame.index = index_++;
  return frame;
}

std::uint64_t FrameGrabber::skipped() const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->skipped;
}

}  // namespace terraclean::link
