#pragma once
/// Where camera frames come from: the synthetic camera in the simulator, or
/// anything cv::VideoCapture opens on a real setup (a device index, a video
/// file, a network stream URL).

#include <chrono>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace terraclean::vision {

/// One camera frame.
struct Frame {
  cv::Mat image;           ///< CV_8UC3, BGR.
  double time = 0.0;       ///< When it was taken [s], on the source's clock.
  std::uint64_t index = 0; ///< 0, 1, 2, ... in the order delivered.
  /// When a live source (a camera or stream) delivered it, on this
  /// machine's steady clock, for latencies shown to an operator; the
  /// clock's epoch for frames with no such moment (files, simulations).
  std::chrono::steady_clock::time_point arrived{};
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame, or nullopt once the camera is lost or the stream ended.
  virtual std::optional<Frame> next() = 0;
};

/// A camera that cannot be opened; the message names the source.
class CameraError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Frames from cv::VideoCapture.
class CaptureSource final : public FrameSource {
 public:
  /// `source`: a device index ("0"), a video file, or a stream URL such as
  /// http://host:port/stream.mjpg. Throws CameraError if it cannot be opened.
  explicit CaptureSource(const std::string& source);
  /// A file's frames carry their time stamps in the file; a live source's,
  /// the time since it was opened.
  std::optional<Frame> next() override;

 private:
  cv::VideoCapture capture_;
  bool file_ = false;
  std::chrono::steady_clock::time_point opened_;
  std::uint64_t index_ = 0;
};

}  // namespace terraclean::vision
