# Fuzz harnesses. Each file defines LLVMFuzzerTestOneInput; with Clang and
# TERRACLEAN_LIBFUZZER=ON it links libFuzzer, otherwise a built-in driver
# (standalone_driver.cpp) mutates a seed corpus for a bounded time, so the
# harness runs with GCC too. Build with TERRACLEAN_SANITIZE=address,undefined.
option(TERRACLEAN_LIBFUZZER "Link the harnesses with libFuzzer (Clang only)" OFF)

function(terraclean_add_fuzzer name library)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library})
  terraclean_target_defaults(${name})
  if(TERRACLEAN_LIBFUZZER)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name} PRIVATE standalone_driver.cpp)
  endif()
endfunction()

terraclean_add_fuzzer(fuzz_scenario_loader terraclean::scenario)
terraclean_add_fuzzer(fuzz_plan_loader terraclean::planning)
terraclean_add_fuzzer(fuzz_planner terraclean::planning)
terraclean_add_fuzzer(fuzz_frame_decoder terraclean::firmware)
if(NOT TERRACLEAN_LIBFUZZER)
  target_link_libraries(fuzz_frame_decoder PRIVATE terraclean::scenario)  # the standalone driver's Rng
endif()
