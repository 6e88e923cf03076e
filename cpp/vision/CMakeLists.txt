# The overhead camera: pinhole model and calibration, the synthetic camera
# that renders a simulator state, and the detector and tracker that read
# frames back into floor coordinates (docs/architecture.md, "Layers":
# cpp/vision).
add_library(terraclean_vision
  src/camera.cpp
  src/camera_renderer.cpp
  src/camera_noise.cpp
  src/calibration.cpp
  src/calibration_json.cpp
  src/chessboard.cpp
  src/chessboard_renderer.cpp
  src/lens_calibration.cpp
  src/frame_source.cpp
  src/detection_overlay.cpp
  src/scene_calibration.cpp
  src/frame_pixels.cpp
  src/floor_contour.cpp
  src/territory_outline.cpp
  src/detector.cpp
  src/tracker.cpp
  src/detections_json.cpp)
add_library(terraclean::vision ALIAS terraclean_vision)
target_include_directories(terraclean_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_vision
  PUBLIC terraclean::scenario opencv_core opencv_imgproc opencv_videoio
  PRIVATE opencv_calib3d opencv_aruco)
terraclean_target_defaults(terraclean_vision)
