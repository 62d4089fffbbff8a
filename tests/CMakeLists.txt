include(GoogleTest)

# microrov_test_headers(target [headers..]): a suite's heavy headers, GoogleTest and the given
# ones, parsed once for all its files instead of once per file (3-4 s of compile a file).
function(microrov_test_headers target)
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> ${ARGN})
endfunction()

# microrov_fuzzer(NAME name SOURCES src.. [LINK target] [SIDE_SOURCES src..] [FLAGS flag..]
# [DEPENDS file..]): a libFuzzer program, its path in ${name}_exe (empty when no clang++ can link a
# fuzzer: the caller skips its test). Only clang ships -fsanitize=fuzzer: with a clang build it is
# an ordinary target of SOURCES linking LINK; otherwise clang++ compiles SOURCES and SIDE_SOURCES
# (what LINK would bring) on the side with FLAGS, as the firmware is built with avr-g++.
function(microrov_fuzzer)
  cmake_parse_arguments(F "" "NAME;LINK" "SOURCES;SIDE_SOURCES;FLAGS;DEPENDS" ${ARGN})
  set(exe "")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_executable(${F_NAME} ${F_SOURCES})
    target_link_libraries(${F_NAME} PRIVATE ${F_LINK})
    target_compile_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
    target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
    microrov_warnings(${F_NAME})
    set(exe $<TARGET_FILE:${F_NAME}>)
  else()
    find_program(MICROROV_CLANGXX NAMES clang++ clang++-14)
    if(MICROROV_CLANGXX AND NOT DEFINED MICROROV_FUZZ_PROBE_RC)
      set(probe ${PROJECT_BINARY_DIR}/fuzz_probe.cpp)
      file(WRITE ${probe} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
      execute_process(COMMAND ${MICROROV_CLANGXX} -fsanitize=fuzzer ${probe} -o ${PROJECT_BINARY_DIR}/fuzz_probe
                      RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      set(MICROROV_FUZZ_PROBE_RC ${rc} CACHE INTERNAL "whether clang++ links a libFuzzer program (0: yes)")
    endif()
    if(MICROROV_CLANGXX AND MICROROV_FUZZ_PROBE_RC EQUAL 0)
      set(exe ${CMAKE_CURRENT_BINARY_DIR}/${F_NAME})
      add_custom_command(OUTPUT ${exe}
                         COMMAND ${MICROROV_CLANGXX} -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                                 -I${PROJECT_SOURCE_DIR}/include ${F_FLAGS} ${F_SOURCES} ${F_SIDE_SOURCES} -o ${exe}
                         DEPENDS ${F_SOURCES} ${F_SIDE_SOURCES} ${F_DEPENDS}
                         COMMENT "clang++ ${F_NAME} (libFuzzer)" VERBATIM)
      add_custom_target(${F_NAME}_build ALL DEPENDS ${exe})
    else()
      message(WARNING "clang++ with libFuzzer not found: ${F_NAME}'s test is skipped (install clang libclang-rt-14-dev)")
    endif()
  endif()
  set(${F_NAME}_exe ${exe} PARENT_SCOPE)
endfunction()

# The MPI tests' environment (tests/scaleout, tests/cli), for Open MPI's mpirun in a container or a CI machine:
# - the tests may run as root (containers), which mpirun refuses without both of these;
# - two ranks on a machine with one core: Open MPI gives one slot a core and refuses more
#   ("not enough slots") unless allowed to oversubscribe;
# - large shared-memory transfers between ranks use cross-memory attach (process_vm_readv), which
#   a container without CAP_SYS_PTRACE or with a strict seccomp profile refuses mid-run ("Read -1,
#   expected ..., errno = 1"): plain copies through the shared segment instead (where attach is
#   allowed this changes nothing the tests see);
# - the sanitizer build: Open MPI and PMIx leave allocations behind after MPI_Finalize, some made
#   by components they have unloaded by then (frames of no module, which no LeakSanitizer
#   suppression by library can match), and the leak report would change the ranks' exit codes.
#   The library's own code is leak-checked by scaleout_tests.
set(mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
            OMPI_MCA_btl_vader_single_copy_mechanism=none ASAN_OPTIONS=detect_leaks=0)
# Without the module (MPI not found) there is nothing to run: the tests say they are skipped.
set(mpiexec "")
if(TARGET microrov_scaleout_mpi)
  set(mpiexec ${MPIEXEC_EXECUTABLE})
endif()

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
