include(GoogleTest)

# microrov_test_headers(target [headers..]): a suite's heavy headers, GoogleTest and the given
# ones, parsed once for all its files instead of once per file (3-4 s of compile a file).
function(microrov_test_headers target)
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> ${ARGN})
endfunction()

add_subdirectory(architecture)
add_subdirectory(io)
add_subdirectory(excitation)
add_subdirectory(lti)
add_subdirectory(control)
add_subdirectory(link)
add_subdirectory(scaleout)
add_subdirectory(sysid)
add_subdirectory(vehicle)
add_subdirectory(tune)
add_subdirectory(ensemble)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(fil)
add_subdirectory(firmware)
add_subdirectory(station)
