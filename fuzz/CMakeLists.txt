# Fuzz harnesses. Each file defines LLVMFuzzerTestOneInput; with Clang and
# TERRACLEAN_LIBFUZZER=ON it links libFuzzer, otherwise a built-in driver
# (standalone_driver.cpp) mutates a seed corpus for a bounded time, so the
# harness runs with GCC too. Build with TERRACLEAN_SANITIZE=address,undefined.
option(TERRACLEAN_LIBFUZZER "Link the harnesses with libFuzzer (Clang only)" OFF)

add_executable(fuzz_scenario_loader fuzz_scenario_loader.cpp)
target_link_libraries(fuzz_scenario_loader PRIVATE terraclean::scenario)
terraclean_target_defaults(fuzz_scenario_loader)
if(TERRACLEAN_LIBFUZZER)
  target_compile_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer)
else()
  target_sources(fuzz_scenario_loader PRIVATE standalone_driver.cpp)
endif()
