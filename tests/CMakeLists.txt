include(GoogleTest)
add_subdirectory(lti)
