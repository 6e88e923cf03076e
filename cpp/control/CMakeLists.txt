add_library(terraclean_control
  src/differential_drive.cpp
  src/path_follower.cpp
  src/positioner.cpp
  src/push_controller.cpp)
add_library(terraclean::control ALIAS terraclean_control)
target_include_directories(terraclean_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_control PUBLIC terraclean::scenario)
terraclean_target_defaults(terraclean_control)
