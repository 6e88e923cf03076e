#pragma once
/// The synthetic overhead camera served as a network camera: a thread that
/// renders the newest scene it was handed and publishes it on an
/// MjpegServer, as `terraclean robot-sim --camera-stream` serves it.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "terraclean/link/mjpeg_server.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/vision/camera.hpp"
#include "terraclean/vision/camera_renderer.hpp"

namespace terraclean::link {

class CameraStreamer {
 public:
  /// Renders `scenario` through `camera` with `noise`, served as `server`
  /// says. Throws what MjpegServer throws when it cannot bind.
  CameraStreamer(const scenario::Scenario& scenario, const vision::PinholeCamera& camera,
                 const vision::CameraNoise& noise, const MjpegServerConfig& server);
  /// Stops the thread (a scene not rendered yet is dropped) and the server.
  ~CameraStreamer();
  CameraStreamer(const CameraStreamer&) = delete;
  CameraStreamer& operator=(const CameraStreamer&) = delete;

  /// The scene now, to render next; it replaces one the thread has not
  /// rendered yet, so a slow renderer skips frames rather than lagging.
  /// Thread-safe.
  void capture(vision::SceneState scene);

  /// The stream's URL (MjpegServer::url()).
  std::string url() const { return server_.url(); }
  MjpegStats stats() const { return server_.stats(); }
  /// Frames taken for rendering so far; frame k is rendered with noise index k.
  std::uint64_t rendered() const;

 private:
  void run();

  vision::CameraRenderer renderer_;
  MjpegServer server_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<vision::SceneState> pending_;
  std::uint64_t index_ = 0;
  bool stopping_ = false;
  std::thread thread_;  ///< Last: starts once everything above exists.
};

}  // namespace terraclean::link
