#include "terraclean/link/camera_streamer.hpp"

#include <utility>

namespace terraclean::link {

CameraStreamer::CameraStreamer(const scenario::Scenario& scenario, const vision::PinholeCamera& camera,
                               const vision::CameraNoise& noise, const MjpegServerConfig& server)
    : renderer_(scenario, camera, noise), server_(server), thread_([this] { run(); }) {}

CameraStreamer::~CameraStreamer() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void CameraStreamer::capture(vision::SceneState scene) {
  {
    const std::lock_guard lock(mutex_);
    pending_ = std::move(scene);
  }
  changed_.notify_all();
}

std::uint64_t CameraStreamer::rendered() const {
  const std::lock_guard lock(mutex_);
  return index_;
}

void CameraStreamer::run() {
  cv::Mat image;
  for (;;) {
    vision::SceneState scene;
    std::uint64_t index = 0;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || pending_.has_value(); });
      if (stopping_) {
        return;
      }
      scene = std::move(*pending_);
      pending_.reset();
      index = index_++;
    }
    renderer_.render(scene, index, image);
    server_.publish(image);
  }
}

}  // namespace terraclean::link
