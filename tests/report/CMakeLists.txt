add_executable(report_tests document_test.cpp figure_test.cpp table_test.cpp)
target_link_libraries(report_tests PRIVATE microrov::report GTest::gtest_main)
microrov_warnings(report_tests)
microrov_test_headers(report_tests)
# Prefixed so that `ctest -R report` selects the whole library.
gtest_discover_tests(report_tests TEST_PREFIX report. DISCOVERY_TIMEOUT 60)
