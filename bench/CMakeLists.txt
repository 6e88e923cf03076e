# Google Benchmark programs (TERRACLEAN_BUILD_BENCHMARKS=ON). Run with
#   build/.../bench/bench_scenario --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_scenario bench_scenario.cpp)
target_link_libraries(bench_scenario PRIVATE terraclean::scenario benchmark::benchmark)
terraclean_target_defaults(bench_scenario)

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE terraclean::render benchmark::benchmark)
terraclean_target_defaults(bench_render)
