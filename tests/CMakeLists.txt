add_subdirectory(lti)
