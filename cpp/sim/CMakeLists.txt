add_library(terraclean_sim
  src/box2d_timer.cpp
  src/motor_model.cpp
  src/simulator.cpp)
add_library(terraclean::sim ALIAS terraclean_sim)
target_include_directories(terraclean_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_sim PUBLIC terraclean::scenario PRIVATE box2d::box2d)
terraclean_target_defaults(terraclean_sim)
