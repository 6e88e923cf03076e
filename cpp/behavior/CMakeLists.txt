# The executive: what to push next, and the skill that pushes it, behind the
# Perception and RobotDriver interfaces. It knows nothing of the simulator or
# the camera: sim_loop and perception adapt those to it.
add_library(terraclean_behavior
  src/run.cpp
  src/push_skill.cpp
  src/executive.cpp
  src/policy.cpp
  src/run_json.cpp)
add_library(terraclean::behavior ALIAS terraclean_behavior)
target_include_directories(terraclean_behavior PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_behavior PUBLIC terraclean::planning terraclean::control terraclean::scenario)
terraclean_target_defaults(terraclean_behavior)
