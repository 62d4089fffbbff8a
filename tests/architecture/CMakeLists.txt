# The layout rule and the direction of dependencies (check_layers.cmake), and the architecture
# document against what exists (check_docs.cmake).
add_test(NAME architecture.LibrariesLinkAndIncludeDownwards
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DLINKS=${MICROROV_LINKS_FILE}
                 -DGRAPH=${PROJECT_SOURCE_DIR}/docs/img/libraries.dot
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
# The check itself fails on a graph with an upward link.
add_test(NAME architecture.AnUpwardLinkIsRefused
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DLINKS=${CMAKE_CURRENT_SOURCE_DIR}/upward_links.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(architecture.AnUpwardLinkIsRefused PROPERTIES
                     PASS_REGULAR_EXPRESSION "vehicle \\(layer 1\\) links tune \\(layer 2\\): links must point to a lower layer")

add_executable(architecture_tests docs_test.cpp)
target_link_libraries(architecture_tests PRIVATE GTest::gtest_main)
target_compile_definitions(architecture_tests PRIVATE MICROROV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      MICROROV_CLI="$<TARGET_FILE:microrov>")
add_dependencies(architecture_tests microrov)
microrov_warnings(architecture_tests)
gtest_discover_tests(architecture_tests TEST_PREFIX architecture. DISCOVERY_TIMEOUT 60)
