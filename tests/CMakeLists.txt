include(GoogleTest)

# microrov_test_headers(target [headers..]): a suite's heavy headers, GoogleTest and the given
# ones, parsed once for all its files instead of once per file (3-4 s of compile a file).
function(microrov_test_headers target)
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> ${ARGN})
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
