add_executable(io_tests atomic_file_test.cpp csv_table_test.cpp json_text_test.cpp read_file_test.cpp)
target_link_libraries(io_tests PRIVATE microrov::io GTest::gtest_main)
microrov_warnings(io_tests)
gtest_discover_tests(io_tests TEST_PREFIX io. DISCOVERY_TIMEOUT 60)
