# Compile examples/*.json into the library, so names like "kegelring" work
# without a checkout. Editing an example re-runs the configure step.
file(GLOB example_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.json)
list(SORT example_files)
set(TERRACLEAN_EXAMPLE_ENTRIES "")
foreach(example_file IN LISTS example_files)
  get_filename_component(example_name ${example_file} NAME_WE)
  file(READ ${example_file} example_text)
  string(APPEND TERRACLEAN_EXAMPLE_ENTRIES
    "    {\"${example_name}\", R\"terraclean_json(${example_text})terraclean_json\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${example_file})
endforeach()
configure_file(src/example_texts.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/example_texts.cpp @ONLY)

add_library(terraclean_scenario
  src/scenario.cpp
  src/problem.cpp
  src/number_text.cpp
  src/short_text.cpp
  src/validate.cpp
  src/json_read.cpp
  src/json_text.cpp
  src/json_write.cpp
  src/json_writers.cpp
  src/json_layout.cpp
  src/scenario_file.cpp
  src/summary.cpp
  src/file_io.cpp
  src/examples.cpp
  src/rng.cpp
  src/generator.cpp
  src/placement.cpp
  src/uniform_layout.cpp
  src/ring_layout.cpp
  src/cluster_layout.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/example_texts.cpp)
add_library(terraclean::scenario ALIAS terraclean_scenario)
target_include_directories(terraclean_scenario
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(terraclean_scenario PUBLIC terraclean::geometry nlohmann_json::nlohmann_json)
terraclean_target_defaults(terraclean_scenario)
