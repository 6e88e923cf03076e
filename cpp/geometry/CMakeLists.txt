add_library(terraclean_geometry
  src/types.cpp
  src/polygon.cpp
  src/convex_region.cpp
  src/oriented_rect.cpp
  src/sweep.cpp
  src/separation.cpp)
add_library(terraclean::geometry ALIAS terraclean_geometry)
target_include_directories(terraclean_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_geometry PUBLIC Eigen3::Eigen)
terraclean_target_defaults(terraclean_geometry)
