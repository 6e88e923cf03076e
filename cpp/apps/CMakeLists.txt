# The native command-line program `terraclean` (docs/architecture.md, "The
# command-line contract"). pip install puts it on the environment's PATH.
add_executable(terraclean_cli
  main.cpp
  exit_codes.cpp
  validate_command.cpp
  generate_command.cpp
  plan_command.cpp
  simulate_command.cpp
  render_command.cpp
  examples_command.cpp
  detect_command.cpp
  calibrate_command.cpp
  calibrate_lens.cpp
  stop_signal.cpp
  robot_sim_command.cpp
  operator_console.cpp
  control_command.cpp
  report_command.cpp)
set_target_properties(terraclean_cli PROPERTIES OUTPUT_NAME terraclean)
target_link_libraries(terraclean_cli PRIVATE terraclean::scenario terraclean::planning terraclean::behavior terraclean::perception terraclean::sim_loop terraclean::render terraclean::vision terraclean::link terraclean::console opencv_videoio opencv_imgcodecs CLI11::CLI11)
target_compile_definitions(terraclean_cli PRIVATE TERRACLEAN_VERSION="${PROJECT_VERSION}")
terraclean_target_defaults(terraclean_cli)

if(DEFINED SKBUILD_SCRIPTS_DIR)
  install(TARGETS terraclean_cli RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
else()
  install(TARGETS terraclean_cli RUNTIME DESTINATION bin)
endif()
