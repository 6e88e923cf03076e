# PC side of the robot link: transports (UDP, serial) under the firmware's
# frame codec, a URL factory, and the PC end of the protocol.
add_library(terraclean_link
  src/file_descriptor.cpp
  src/udp_link.cpp
  src/serial_link.cpp
  src/link_url.cpp
  src/signing_clock.cpp
  src/robot_connection.cpp)
add_library(terraclean::link ALIAS terraclean_link)
target_include_directories(terraclean_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_link PUBLIC terraclean::firmware)
terraclean_target_defaults(terraclean_link)
