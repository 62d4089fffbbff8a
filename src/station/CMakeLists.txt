# The ground station: transports (serial port, the emulated firmware, the native simulator
# speaking MAVLink), the link, logs and missions, and the FIL scenarios flown through it.
add_library(microrov_station
  command_limits.cpp
  dead_reckoning.cpp
  fil_scenario.cpp
  fil_transport.cpp
  gains_file.cpp
  live_state.cpp
  mission.cpp
  mission_run.cpp
  serial_transport.cpp
  sim_transport.cpp
  station.cpp
  survey.cpp
  telemetry_log.cpp
  udp_relay.cpp)
add_library(microrov::station ALIAS microrov_station)
target_include_directories(microrov_station PUBLIC ${PROJECT_SOURCE_DIR}/include
                                            PRIVATE ${PROJECT_SOURCE_DIR}/firmware)  # fw::Vehicle for --sim
target_link_libraries(microrov_station PUBLIC microrov::link microrov::vehicle nlohmann_json::nlohmann_json
                                       PRIVATE microrov::fil microrov::report microrov::io fmt::fmt tomlplusplus::tomlplusplus)
microrov_warnings(microrov_station)

# The dashboard: cpp-httplib (Debian builds it as a library, with TLS and compression switched on,
# so its compile definitions come from pkg-config) and its page, served from the build tree with
# uPlot, which the build installs from npm (station/web/package.json, pinned by its lock file).
# The server is a module the station loads when it serves the dashboard: httplib brings OpenSSL,
# brotli and zlib, about 6 ms of loading on every start of every program linking the station
# (the CLI's --version included) otherwise.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
add_library(microrov_dashboard_http MODULE dashboard_http.cpp)
target_include_directories(microrov_dashboard_http PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(microrov_dashboard_http PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
microrov_warnings(microrov_dashboard_http)
target_sources(microrov_station PRIVATE dashboard.cpp)
target_link_libraries(microrov_station PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(microrov_station microrov_dashboard_http)
target_compile_definitions(microrov_station PRIVATE MICROROV_DASHBOARD_MODULE="$<TARGET_FILE:microrov_dashboard_http>")
set(assets ${CMAKE_BINARY_DIR}/station/web)
foreach(f index.html dashboard.js dashboard.css)
  configure_file(web/${f} ${assets}/${f} COPYONLY)
endforeach()
set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
configure_file(web/package.json ${npm_dir}/package.json COPYONLY)
configure_file(web/package-lock.json ${npm_dir}/package-lock.json COPYONLY)
find_program(MICROROV_NPM npm)
if(MICROROV_NPM)
  add_custom_command(OUTPUT ${assets}/uPlot.iife.min.js ${assets}/uPlot.min.css
                     COMMAND ${MICROROV_NPM} ci --prefix ${npm_dir} --no-audit --no-fund --loglevel=error
                     COMMAND ${CMAKE_COMMAND} -E copy ${npm_dir}/node_modules/uplot/dist/uPlot.iife.min.js ${assets}/
                     COMMAND ${CMAKE_COMMAND} -E copy ${npm_dir}/node_modules/uplot/dist/uPlot.min.css ${assets}/
                     DEPENDS ${npm_dir}/package.json ${npm_dir}/package-lock.json
                     COMMENT "npm ci: uPlot for the dashboard" VERBATIM)
  add_custom_target(dashboard_assets ALL DEPENDS ${assets}/uPlot.iife.min.js ${assets}/uPlot.min.css)
else()
  message(WARNING "npm not found: the dashboard's chart library is not installed (install npm)")
endif()
target_compile_definitions(microrov_station PRIVATE MICROROV_STATION_ASSETS="${assets}")
