include(GoogleTest)

set(terraclean_test_parts geometry scenario planning sim vision control behavior perception sim_loop env render
  firmware link console)

# One test program per part, from the files named test_<part>_*.cpp (those of
# a longer part's name, such as sim_loop's for sim, excluded). Each links the
# same library target that the CLI and the Python module link.
function(terraclean_add_gtest part)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_${part}_*.cpp)
  foreach(other ${terraclean_test_parts})
    if(NOT other STREQUAL part AND other MATCHES "^${part}_")
      list(FILTER sources EXCLUDE REGEX "/test_${other}_[^/]*$")
    endif()
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(test_${part} ${sources})
  target_link_libraries(test_${part} PRIVATE terraclean::${part} GTest::gtest_main)
  target_include_directories(test_${part} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${part} PRIVATE
    TERRACLEAN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  terraclean_target_defaults(test_${part})
  gtest_discover_tests(test_${part} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(part ${terraclean_test_parts})
  if(TARGET terraclean::${part})
    terraclean_add_gtest(${part})
  endif()
endforeach()

# The planning tests check every plan with an independent checker that shares
# no code with the planner.
if(TARGET test_planning)
  target_sources(test_planning PRIVATE support/plan_checker.cpp support/checker_geometry.cpp)
endif()


# The vision tests also run `terraclean detect` on a picture they draw.
if(TARGET test_vision AND TARGET terraclean_cli)
  target_compile_definitions(test_vision PRIVATE TERRACLEAN_CLI="$<TARGET_FILE:terraclean_cli>")
  add_dependencies(test_vision terraclean_cli)
endif()

# The executive and camera perception are tested in closed loop, on the
# simulator and its synthetic camera; so are the link's camera stream and
# the console's run report.
foreach(part behavior perception link console)
  if(TARGET test_${part})
    target_link_libraries(test_${part} PRIVATE terraclean::sim_loop)
  endif()
endforeach()

# The sim tests also reach Box2D itself, to check its timer's replacement.
if(TARGET test_sim)
  target_link_libraries(test_sim PRIVATE box2d::box2d)
endif()
