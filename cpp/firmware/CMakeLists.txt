# Portable robot-side code: the wire codec (frames, messages, CRC, SHA-256
# signing), the robot's command handling and its C API. Written for a
# microcontroller: no heap, no exceptions, no RTTI, fixed buffers. Built here
# for the host with the same restrictions, so the tests test what runs on the
# robot.
add_library(terraclean_firmware
  src/sha256.cpp
  src/messages.cpp
  src/signing.cpp
  src/frame_writer.cpp
  src/frame_decoder.cpp
  src/motion_limits.cpp
  src/odometry.cpp
  src/transmit_queue.cpp
  src/robot_config.cpp
  src/robot_core.cpp
  src/tc_robot.cpp)
add_library(terraclean::firmware ALIAS terraclean_firmware)
target_include_directories(terraclean_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(terraclean_firmware PRIVATE -fno-exceptions -fno-rtti)
terraclean_target_defaults(terraclean_firmware)

# The C API header must stay C: compile it as C99 with strict warnings.
if(TERRACLEAN_BUILD_TESTS)
  include(CheckLanguage)
  check_language(C)
  if(CMAKE_C_COMPILER)
    enable_language(C)
    add_library(terraclean_firmware_c_header_check OBJECT src/c_header_check.c)
    target_include_directories(terraclean_firmware_c_header_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    set_target_properties(terraclean_firmware_c_header_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(terraclean_firmware_c_header_check PRIVATE -Wall -Wextra -Wpedantic -Werror)
    add_dependencies(terraclean_firmware terraclean_firmware_c_header_check)
  endif()
endif()
