# PC side of the robot link: transports (UDP, serial) under the firmware's
# frame codec, a URL factory, and the PC end of the protocol.
add_library(terraclean_link
  src/camera_streamer.cpp
  src/counters_json.cpp
  src/file_descriptor.cpp
  src/udp_link.cpp
  src/serial_link.cpp
  src/link_url.cpp
  src/signing_clock.cpp
  src/robot_connection.cpp
  src/link_robot_driver.cpp
  src/robot_simulator.cpp
  src/signing_key_file.cpp
  src/tcp_listener.cpp
  src/connection_server.cpp
  src/mjpeg_server.cpp
  src/frame_grabber.cpp)
add_library(terraclean::link ALIAS terraclean_link)
target_include_directories(terraclean_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_link PUBLIC terraclean::firmware)
# The real-robot path: the executive's driver over the link, the simulated
# robot running the firmware, and the MJPEG camera stream.
find_package(Threads REQUIRED)
target_link_libraries(terraclean_link PUBLIC terraclean::behavior terraclean::sim terraclean::vision Threads::Threads PRIVATE opencv_imgcodecs)
terraclean_target_defaults(terraclean_link)
