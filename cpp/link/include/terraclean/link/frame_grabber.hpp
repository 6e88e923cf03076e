#pragma once
/// A camera read on its own thread, so that a control loop always gets the
/// newest frame: a network stream (MJPEG over HTTP) or a device delivers
/// frames at its own rate and buffers them, and a loop that reads them in
/// turn falls behind by every frame it was too slow for. The grabber reads
/// continuously and keeps only the latest frame.

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "terraclean/vision/frame_source.hpp"

namespace terraclean::link {

class FrameGrabber final : public vision::FrameSource {
 public:
  /// Starts reading `source` at once. `timeout` [ms]: next() gives up and
  /// reports the camera lost when no new frame comes for this long.
  explicit FrameGrabber(std::unique_ptr<vision::FrameSource> source,
                        std::chrono::milliseconds timeout = std::chrono::milliseconds(1000));
  /// Stops reading. If the source is stuck in a read for more than a second
  /// (a stream whose server vanished), its thread is left to end on its own.
  ~FrameGrabber() override;
  FrameGrabber(const FrameGrabber&) = delete;
  FrameGrabber& operator=(const FrameGrabber&) = delete;

  /// The newest frame not handed out before, waiting for one up to the
  /// timeout; nullopt once the source ended or timed out (then always).
  /// Frames are renumbered 0, 1, 2, ... in the order handed out; `time`
  /// is the source's.
  std::optional<vision::Frame> next() override;

  /// Waits up to `timeout` [ms] for a frame not handed out yet. True if
  /// next() will now return at once: with a frame, or nullopt because the
  /// source ended.
  bool wait_for_frame(std::chrono::milliseconds timeout);

  /// Frames the source delivered that were replaced before anyone took them.
  std::uint64_t skipped() const;

 private:
  struct Shared;
  std::shared_ptr<Shared> shared_;
  std::thread reader_;
  std::chrono::milliseconds timeout_;
  std::uint64_t index_ = 0;
  bool lost_ = false;
};

}  // namespace terraclean::link
