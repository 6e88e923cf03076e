# The executive's perception from camera frames: detector and tracker, for
# the synthetic camera and a real one alike.
add_library(terraclean_perception
  src/vision_perception.cpp)
add_library(terraclean::perception ALIAS terraclean_perception)
target_include_directories(terraclean_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_perception PUBLIC terraclean::behavior terraclean::vision)
terraclean_target_defaults(terraclean_perception)
