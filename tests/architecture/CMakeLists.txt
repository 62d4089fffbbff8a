# The layout rule and the direction of dependencies (check_layers.cmake), and the architecture
# document against what exists (check_docs.cmake).
add_test(NAME architecture.LibrariesLinkAndIncludeDownwards
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DLINKS=${MICROROV_LINKS_FILE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
# The check itself fails on a graph with an upward link.
add_test(NAME architecture.AnUpwardLinkIsRefused
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DLINKS=${CMAKE_CURRENT_SOURCE_DIR}/upward_links.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(architecture.AnUpwardLinkIsRefused PROPERTIES
                     PASS_REGULAR_EXPRESSION "vehicle \\(layer 1\\) links tune \\(layer 2\\): links must point to a lower layer")
