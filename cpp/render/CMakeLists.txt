add_library(terraclean_render
  src/canvas.cpp
  src/top_down.cpp
  src/observation_image.cpp
  src/plan_overlay.cpp
  src/run_picture.cpp)
add_library(terraclean::render ALIAS terraclean_render)
target_include_directories(terraclean_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_render
  PUBLIC terraclean::scenario terraclean::planning terraclean::behavior terraclean::sim opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs)
terraclean_target_defaults(terraclean_render)
