add_library(terraclean_planning
  src/plan.cpp
  src/plan_json.cpp
  src/corridor.cpp
  src/kinematic_push.cpp
  src/object_index.cpp
  src/occupancy_grid.cpp
  src/grid_astar.cpp
  src/path_finder.cpp
  src/free_components.cpp
  src/planning_state.cpp
  src/push_conditions.cpp
  src/push_time.cpp
  src/relocation_search.cpp
  src/extended_planner.cpp
  src/planner.cpp
  src/naive_push.cpp
  src/plan_summary.cpp)
add_library(terraclean::planning ALIAS terraclean_planning)
target_include_directories(terraclean_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_planning PUBLIC terraclean::geometry terraclean::scenario)
terraclean_target_defaults(terraclean_planning)
