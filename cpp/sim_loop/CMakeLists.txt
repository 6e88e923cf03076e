# The executive on the simulator: ground-truth perception, a driver that
# steps the physics, the synthetic camera, and simulate(), a whole run.
add_library(terraclean_sim_loop
  src/sim_perception.cpp
  src/sim_camera.cpp
  src/simulate.cpp
  src/run_conditions.cpp)
add_library(terraclean::sim_loop ALIAS terraclean_sim_loop)
target_include_directories(terraclean_sim_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_sim_loop PUBLIC terraclean::behavior terraclean::perception terraclean::sim terraclean::vision
  PRIVATE opencv_imgcodecs)
terraclean_target_defaults(terraclean_sim_loop)
