# `cmake --install`: the libraries below the station, their headers, and microrovConfig.cmake with
# the targets microrov::<lib> (docs/architecture.md, "Using microrov as a library"). The firmware,
# FIL, station and CLI are programs of this project and are not installed.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MICROROV_INSTALLED_LIBS io excitation lti control link scaleout sysid vehicle report tune ensemble)
set(MICROROV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/microrov)

# Only the libraries this build defines (a subproject may leave out those whose dependencies are missing).
set(installed "")
foreach(lib IN LISTS MICROROV_INSTALLED_LIBS)
  if(TARGET microrov_${lib})
    set_target_properties(microrov_${lib} PROPERTIES EXPORT_NAME ${lib})
    list(APPEND installed ${lib})
  endif()
endforeach()
list(TRANSFORM installed PREPEND microrov_ OUTPUT_VARIABLE targets)
install(TARGETS ${targets} EXPORT microrovTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(lib IN LISTS installed)
  install(DIRECTORY include/microrov/${lib} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/microrov)
endforeach()
install(EXPORT microrovTargets NAMESPACE microrov:: DESTINATION ${MICROROV_CMAKE_DIR})

# The config finds each dependency only for the libraries installed (static libraries: what each
# links, public or private).
set(deps_lti "Eigen3 3.4 NO_MODULE")
set(deps_sysid "Eigen3 3.4 NO_MODULE")
set(deps_io "nlohmann_json 3.10")
set(deps_vehicle "nlohmann_json 3.10" tomlplusplus)
set(deps_tune Pagmo Threads)
set(deps_ensemble Threads)
set(deps "")
foreach(lib IN LISTS installed)
  list(APPEND deps ${deps_${lib}})
endforeach()
list(REMOVE_DUPLICATES deps)
set(MICROROV_FIND_DEPENDENCIES "")
foreach(dep IN LISTS deps)
  string(APPEND MICROROV_FIND_DEPENDENCIES "find_dependency(${dep})\n")
endforeach()
set(MICROROV_CONFIG_LIBS ${installed})
configure_package_config_file(cmake/microrovConfig.cmake.in ${PROJECT_BINARY_DIR}/microrovConfig.cmake
                              INSTALL_DESTINATION ${MICROROV_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/microrovConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/microrovConfig.cmake ${PROJECT_BINARY_DIR}/microrovConfigVersion.cmake
        DESTINATION ${MICROROV_CMAKE_DIR})
