# The process's cluster (docs/scaleout.md): one process, or the ranks of an MPI launch. MPI lives in
# a module loaded only under mpirun or srun, so that nothing linking scaleout links libmpi: the CLI
# starts as fast as without it and runs where MPI is not installed.
add_library(microrov_scaleout cluster.cpp launch.cpp single_process.cpp slice.cpp)
add_library(microrov::scaleout ALIAS microrov_scaleout)
target_include_directories(microrov_scaleout PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(microrov_scaleout PRIVATE ${CMAKE_DL_LIBS})
microrov_warnings(microrov_scaleout)

# The MPI module, through MPI's C API (the project's only language is C++, so FindMPI's CXX
# component, without the deprecated C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(microrov_scaleout_mpi MODULE mpi_cluster.cpp)
  target_include_directories(microrov_scaleout_mpi PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(microrov_scaleout_mpi PRIVATE MPI::MPI_CXX)
  # Loaded with RTLD_GLOBAL (for libmpi's components): it exports its entry point only.
  set_target_properties(microrov_scaleout_mpi PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  microrov_warnings(microrov_scaleout_mpi)
  add_dependencies(microrov_scaleout microrov_scaleout_mpi)
  target_compile_definitions(microrov_scaleout PRIVATE MICROROV_SCALEOUT_MPI_MODULE="$<TARGET_FILE:microrov_scaleout_mpi>")
else()
  message(WARNING "MPI not found: microrov runs as one process only, and refuses an mpirun launch "
                  "(install libopenmpi-dev openmpi-bin)")
  target_compile_definitions(microrov_scaleout PRIVATE MICROROV_SCALEOUT_MPI_MODULE="")
endif()
