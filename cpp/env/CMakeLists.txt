add_library(terraclean_env
  src/env.cpp
  src/env_image.cpp
  src/macro.cpp
  src/macro_failure.cpp
  src/primitive_controller.cpp
  src/task_pool.cpp
  src/vector_env.cpp)
add_library(terraclean::env ALIAS terraclean_env)
target_include_directories(terraclean_env PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_env PUBLIC terraclean::sim terraclean::scenario terraclean::behavior terraclean::sim_loop
  PRIVATE terraclean::render)
terraclean_target_defaults(terraclean_env)
# TaskPool's worker threads.
find_package(Threads REQUIRED)
target_link_libraries(terraclean_env PRIVATE Threads::Threads)
