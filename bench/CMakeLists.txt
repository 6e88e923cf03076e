# Google Benchmark programs (TERRACLEAN_BUILD_BENCHMARKS=ON). Run with
#   build/.../bench/bench_scenario --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_scenario bench_scenario.cpp)
target_link_libraries(bench_scenario PRIVATE terraclean::scenario benchmark::benchmark)
terraclean_target_defaults(bench_scenario)

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE terraclean::render benchmark::benchmark)
terraclean_target_defaults(bench_render)

add_executable(bench_grid_astar bench_grid_astar.cpp)
target_link_libraries(bench_grid_astar PRIVATE terraclean::planning benchmark::benchmark)
terraclean_target_defaults(bench_grid_astar)

add_executable(bench_planning bench_planning.cpp)
target_link_libraries(bench_planning PRIVATE terraclean::planning benchmark::benchmark)
terraclean_target_defaults(bench_planning)

add_executable(bench_behavior bench_behavior.cpp)
target_link_libraries(bench_behavior PRIVATE terraclean::sim_loop benchmark::benchmark)
terraclean_target_defaults(bench_behavior)

add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE terraclean::sim benchmark::benchmark)
terraclean_target_defaults(bench_sim)

add_executable(bench_env bench_env.cpp)
target_link_libraries(bench_env PRIVATE terraclean::env benchmark::benchmark)
terraclean_target_defaults(bench_env)

add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE terraclean::vision benchmark::benchmark)
terraclean_target_defaults(bench_vision)

add_executable(bench_lens_calibration bench_lens_calibration.cpp)
target_link_libraries(bench_lens_calibration PRIVATE terraclean::vision benchmark::benchmark)
terraclean_target_defaults(bench_lens_calibration)

add_executable(bench_vision_detect bench_vision_detect.cpp)
target_link_libraries(bench_vision_detect PRIVATE terraclean::vision benchmark::benchmark)
terraclean_target_defaults(bench_vision_detect)

# The detector's accuracy sweep over noise levels and cameras (plain main).
add_executable(bench_vision_accuracy vision_accuracy.cpp)
target_link_libraries(bench_vision_accuracy PRIVATE terraclean::vision)
terraclean_target_defaults(bench_vision_accuracy)

# The extended planner's decision and plan times (plain main).
add_executable(bench_extended_planner_timing extended_planner_timing.cpp)
target_link_libraries(bench_extended_planner_timing PRIVATE terraclean::planning)
terraclean_target_defaults(bench_extended_planner_timing)
