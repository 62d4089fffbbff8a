add_executable(station_tests station_test.cpp dashboard_test.cpp survey_test.cpp gains_file_test.cpp hostile_link_test.cpp
                             command_limits_test.cpp mission_test.cpp mission_soak_test.cpp telemetry_log_test.cpp)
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

# The station as a process (the CLI's signals and summary), apart so that station_tests does not
# wait for the CLI to build.
add_executable(station_process_tests station_signal_test.cpp)
target_link_libraries(station_process_tests PRIVATE microrov::link nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(station_process_tests PRIVATE MICROROV_BIN="$<TARGET_FILE:microrov>")
add_dependencies(station_process_tests microrov)
microrov_warnings(station_process_tests)
gtest_discover_tests(station_process_tests TEST_PREFIX station. DISCOVERY_TIMEOUT 60
                     PROPERTIES RUN_SERIAL TRUE
                                ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/fil/lsan.supp:print_suppressions=0")

# The receive path's soak (see receive_soak.cpp): a fixed seed and frame count in CI, as the link
# decoder's fuzz runs a bounded campaign; longer ones: station_receive_soak --seed N --seconds 600
add_executable(station_receive_soak receive_soak.cpp)
target_link_libraries(station_receive_soak PRIVATE microrov::station)
microrov_warnings(station_receive_soak)
add_test(NAME station.ReceiveSoak COMMAND station_receive_soak --seed 1 --frames 200000 --seconds 120)
set_tests_properties(station.ReceiveSoak PROPERTIES TIMEOUT 300)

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

# The mission parser's libFuzzer program: the parser's own sources against the toml++ and fmt
# libraries the station uses.
file(GLOB station_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/microrov/station/*.hpp)
microrov_fuzzer(NAME station_mission_fuzz LINK microrov::station
                SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mission_fuzz.cpp
                SIDE_SOURCES ${PROJECT_SOURCE_DIR}/src/station/mission.cpp ${PROJECT_SOURCE_DIR}/src/station/gains_file.cpp
                             ${PROJECT_SOURCE_DIR}/src/station/command_limits.cpp ${PROJECT_SOURCE_DIR}/src/io/read_file.cpp
                FLAGS -std=c++20 -I${PROJECT_SOURCE_DIR}/firmware -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1
                      $<TARGET_FILE:tomlplusplus::tomlplusplus> $<TARGET_FILE:fmt::fmt>
                DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mission_invariants.hpp ${station_headers} ${PROJECT_SOURCE_DIR}/firmware/logic/params.hpp)
set(mission_fuzz_exe ${station_mission_fuzz_exe})
if(mission_fuzz_exe)
  # A bounded campaign from a fixed seed, from the shipped missions and the grammar's tokens; new
  # inputs go to a fresh directory in the build tree. Longer: station_mission_fuzz -max_total_time=600 -dict=... DIR
  set(mission_corpus ${CMAKE_CURRENT_BINARY_DIR}/mission_fuzz_corpus)
  add_test(NAME station.MissionParserFuzz
           COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && exec \"$0\" -seed=1 -runs=30000 -rss_limit_mb=1024 -print_final_stats=1 -dict=\"$2\" \"$1\" \"$3\""
                   ${mission_fuzz_exe} ${mission_corpus} ${CMAKE_CURRENT_SOURCE_DIR}/mission_fuzz.dict ${PROJECT_SOURCE_DIR}/data/missions)
endif()
