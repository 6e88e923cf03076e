# The pybind11 module terraclean._core: one bind_<part>.cpp per part, thin
# wrappers over the same library targets that the CLI links.
pybind11_add_module(_core
  module.cpp
  json_convert.cpp
  conversions.cpp
  env_options.cpp
  bind_scenario.cpp
  bind_render.cpp
  bind_grid_astar.cpp
  bind_planning.cpp
  bind_behavior.cpp
  bind_env.cpp
  bind_vector_env.cpp
  bind_vision.cpp
  bind_lens_calibration.cpp
  bind_link.cpp)
target_link_libraries(_core PRIVATE terraclean::scenario terraclean::planning terraclean::behavior terraclean::perception terraclean::sim_loop terraclean::env terraclean::render terraclean::vision terraclean::link opencv_imgcodecs opencv_imgproc)
target_compile_definitions(_core PRIVATE TERRACLEAN_VERSION="${PROJECT_VERSION}")
terraclean_target_defaults(_core)
install(TARGETS _core LIBRARY DESTINATION terraclean)
