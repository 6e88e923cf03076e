add_library(terraclean_behavior
  src/run.cpp
  src/push_skill.cpp
  src/executive.cpp
  src/policy.cpp
  src/sim_link.cpp
  src/sim_camera.cpp
  src/vision_perception.cpp
  src/run_json.cpp)
add_library(terraclean::behavior ALIAS terraclean_behavior)
target_include_directories(terraclean_behavior PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_behavior PUBLIC terraclean::planning terraclean::control terraclean::sim terraclean::vision
  PRIVATE opencv_imgcodecs)
terraclean_target_defaults(terraclean_behavior)
