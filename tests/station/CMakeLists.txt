add_executable(station_tests station_test.cpp)
target_link_libraries(station_tests PRIVATE microrov::station microrov::sysid GTest::gtest_main)
microrov_warnings(station_tests)
if(TARGET firmware)
  add_dependencies(station_tests firmware)
endif()
# simavr keeps its symbol table and IRQ names until exit (as in tests/fil).
gtest_discover_tests(station_tests TEST_PREFIX station. DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/fil/lsan.supp:print_suppressions=0")
