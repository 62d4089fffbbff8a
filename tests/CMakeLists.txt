include(GoogleTest)
add_subdirectory(lti)
add_subdirectory(cli)
