add_executable(station_tests station_test.cpp dashboard_test.cpp survey_test.cpp gains_file_test.cpp telemetry_log_test.cpp)
target_link_libraries(station_tests PRIVATE microrov::station microrov::sysid microrov::fil microrov::report PkgConfig::HTTPLIB
                                            GTest::gtest_main)
target_compile_definitions(station_tests PRIVATE MICROROV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
microrov_warnings(station_tests)
microrov_test_headers(station_tests <nlohmann/json.hpp>)
if(TARGET firmware)
  add_dependencies(station_tests firmware)
endif()
# simavr keeps its symbol table and IRQ names until exit (as in tests/fil). Real-time links (a
# pseudo-terminal, UDP, the dashboard's HTTP) run alone, not beside another suite.
gtest_discover_tests(station_tests TEST_PREFIX station. DISCOVERY_TIMEOUT 60
                     PROPERTIES RUN_SERIAL TRUE
                                ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/fil/lsan.supp:print_suppressions=0")

# Interoperability with node-mavlink from npm (tests/station/interop): `npm ci` into the build
# tree as a CTest fixture (it needs the npm registry, so the build itself stays offline), then
# both directions.
find_program(MICROROV_NODE node)
find_program(MICROROV_NPM npm)
if(MICROROV_NODE AND MICROROV_NPM)
  set(interop_dir ${CMAKE_CURRENT_BINARY_DIR}/interop)
  foreach(f package.json package-lock.json decode_tlog.mjs encode_frames.mjs run.sh)
    configure_file(interop/${f} ${interop_dir}/${f} COPYONLY)
  endforeach()
  add_test(NAME station.InteropNpmCi
           COMMAND ${MICROROV_NPM} ci --prefix ${interop_dir} --no-audit --no-fund --loglevel=error)
  set_tests_properties(station.InteropNpmCi PROPERTIES FIXTURES_SETUP node_mavlink TIMEOUT 600)
  add_test(NAME station.InteropNodeMavlinkDecodesOurTraffic COMMAND bash ${interop_dir}/run.sh $<TARGET_FILE:microrov> ${interop_dir})
  set_tests_properties(station.InteropNodeMavlinkDecodesOurTraffic PROPERTIES FIXTURES_REQUIRED node_mavlink)
  add_executable(station_interop_tests interop_test.cpp)
  target_link_libraries(station_interop_tests PRIVATE microrov::station GTest::gtest_main)
  target_compile_definitions(station_interop_tests PRIVATE MICROROV_INTEROP_DIR="${interop_dir}")
  microrov_warnings(station_interop_tests)
  add_test(NAME station.InteropOurDecoderTakesNodeMavlinkFrames COMMAND station_interop_tests)
  set_tests_properties(station.InteropOurDecoderTakesNodeMavlinkFrames PROPERTIES FIXTURES_REQUIRED node_mavlink)
else()
  message(WARNING "node/npm not found: the MAVLink interoperability tests are skipped (install nodejs npm)")
endif()
