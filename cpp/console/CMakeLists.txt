# The live operator console (docs/console.md): an HTTP and server-sent-event
# server with an embedded page, fed by the control loop through latest-value
# slots; and the pieces of the self-contained run report.
set(_console_web ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(_console_assets console.html console.css map.js console.js report.html report.js)
foreach(_asset ${_console_assets})
  string(MAKE_C_IDENTIFIER ${_asset} _name)
  string(TOUPPER ${_name} _name)
  file(READ ${_console_web}/${_asset} ${_name})
  if(${_name} MATCHES "\\)terraclean_asset\"")
    message(FATAL_ERROR "${_asset} must not contain the raw-string delimiter )terraclean_asset\"")
  endif()
  list(APPEND _console_asset_paths ${_console_web}/${_asset})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_console_asset_paths})
configure_file(src/web_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp @ONLY)

add_library(terraclean_console
  src/access_token.cpp
  src/http_request.cpp
  src/snapshot_json.cpp
  src/event_tracker.cpp
  src/frame_overlay.cpp
  src/snapshot_of.cpp
  src/run_report.cpp
  src/report_of_control_log.cpp
  src/report_of_simulation.cpp
  src/console_server.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_library(terraclean::console ALIAS terraclean_console)
target_include_directories(terraclean_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(terraclean_console PUBLIC terraclean::behavior terraclean::link terraclean::vision terraclean::planning
  PRIVATE terraclean::sim_loop opencv_imgcodecs opencv_imgproc)
terraclean_target_defaults(terraclean_console)
