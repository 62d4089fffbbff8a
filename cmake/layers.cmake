# The libraries in layers, bottom up (docs/architecture.md): a library links only libraries of
# lower layers, and includes only the headers of what it links. tests/architecture checks both.
set(MICROROV_LAYERS
  "io excitation lti control link scaleout"
  "sysid vehicle report"
  "tune fil ensemble"
  "station")

# microrov_write_links(file): each library's direct links to the others, as CMake set() lines
# for tests/architecture/check_layers.cmake. Called once every library is defined.
function(microrov_write_links file)
  set(text "")
  foreach(layer IN LISTS MICROROV_LAYERS)
    separate_arguments(libs UNIX_COMMAND "${layer}")
    foreach(lib IN LISTS libs)
      get_target_property(type microrov_${lib} TYPE)
      if(type STREQUAL "INTERFACE_LIBRARY")
        get_target_property(links microrov_${lib} INTERFACE_LINK_LIBRARIES)
      else()
        get_target_property(links microrov_${lib} LINK_LIBRARIES)
      endif()
      set(deps "")
      foreach(l IN LISTS links)
        if(l MATCHES "^microrov::([a-z_]+)$")
          list(APPEND deps ${CMAKE_MATCH_1})
        endif()
      endforeach()
      string(APPEND text "set(links_${lib} \"${deps}\")\n")
    endforeach()
  endforeach()
  file(WRITE ${file} "${text}")
endfunction()
