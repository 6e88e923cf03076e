#include "terraclean/vision/frame_source.hpp"

#include <filesystem>
#include <system_error>

namespace terraclean::vision {

namespace {

/// "0", "1", ...: a camera device index.
std::optional<int> device_index(const std::string& source) {
  if (source.empty() || source.size() > 3 || source.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  return std::stoi(source);
}

}  // namespace

CaptureSource::CaptureSource(const std::string& source) {
  std::error_code error;
  file_ = std::filesystem::is_regular_file(source, error);
  bool opened = false;
  if (const auto index = device_index(source); index && !file_) {
    opened = capture_.open(*index);
  } else {
    opened = capture_.open(source);
  }
  if (!opened || !capture_.isOpened()) {
    throw CameraError("cannot open camera source '" + source +
                      "' (a device index, a video file or a stream URL that OpenCV's VideoCapture can read)");
  }
  opened_ = std::chrono::steady_clock::now();
}

std::optional<Frame> CaptureSource::next() {
  Frame frame;
  if (!capture_.read(frame.image) || frame.image.empty()) {
    return std::nullopt;
  }
  if (!file_) {
    frame.arrived = std::chrono::steady_clock::now();
  }
  // After a read, FFmpeg's position is the time stamp of the frame just read.
  frame.time = file_ ? capture_.get(cv::CAP_PROP_POS_MSEC) / 1000.0
                     : std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count();
  frame.index = index_++;
  return frame;
}

}  // namespace terraclean::vision
