cmake_minimum_required(VERSION 3.25)
project(microrov VERSION 0.1.0 LANGUAGES CXX)

# Host code is C++20; the freestanding libraries shared with the firmware
# (control, link) set their own C++14 standard.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MICROROV_WERROR "Treat compiler warnings as errors" OFF)
option(MICROROV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Built as a subproject (add_subdirectory), only the libraries by default.
option(MICROROV_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(MICROROV_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(MICROROV_BUILD_FIRMWARE "Build the ATmega328P firmware (avr-g++)" ${PROJECT_IS_TOP_LEVEL})
option(MICROROV_BUILD_STATION "Build the FIL, the ground station and the microrov CLI" ${PROJECT_IS_TOP_LEVEL})
if(MICROROV_BUILD_TESTS AND NOT (MICROROV_BUILD_FIRMWARE AND MICROROV_BUILD_STATION))
  message(FATAL_ERROR "MICROROV_BUILD_TESTS=ON tests the whole project: it needs MICROROV_BUILD_FIRMWARE=ON "
                      "and MICROROV_BUILD_STATION=ON (or set MICROROV_BUILD_TESTS=OFF)")
endif()

include(cmake/warnings.cmake)
include(cmake/layers.cmake)

# The whole project needs every dependency. The libraries alone need Eigen (lti, sysid; control
# and link need nothing): a subproject building only them leaves out a library whose dependencies
# are missing (io, sysid, report: nlohmann-json; vehicle, ensemble: also toml++; tune: also pagmo2).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(MICROROV_BUILD_STATION OR MICROROV_BUILD_TESTS OR MICROROV_BUILD_BENCH)
  set(microrov_need REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(fmt REQUIRED)
else()
  set(microrov_need QUIET)
endif()
find_package(nlohmann_json 3.10 ${microrov_need})
find_package(tomlplusplus ${microrov_need})
find_package(Pagmo ${microrov_need})
find_package(Threads ${microrov_need})

if(MICROROV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its own aligned allocator unless told that malloc aligns (it
  # does, to 16 bytes, here too). libpagmo was built without ASan and frees the Eigen members of
  # its algorithms with plain free(): both sides must use the same allocator.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

set(microrov_json ${nlohmann_json_FOUND})
set(microrov_vehicle OFF)
if(nlohmann_json_FOUND AND tomlplusplus_FOUND AND Threads_FOUND)
  set(microrov_vehicle ON)
endif()
if(microrov_json)
  add_subdirectory(src/io)
endif()
add_subdirectory(src/excitation)
add_subdirectory(src/lti)
add_subdirectory(src/control)
add_subdirectory(src/link)
add_subdirectory(src/scaleout)
if(microrov_json)
  add_subdirectory(src/sysid)
endif()
if(microrov_vehicle)
  add_subdirectory(src/vehicle)
endif()
if(microrov_vehicle AND Pagmo_FOUND)
  add_subdirectory(src/tune)
endif()
if(microrov_vehicle)
  add_subdirectory(src/ensemble)
endif()
if(microrov_json)
  add_subdirectory(src/report)
endif()
if(MICROROV_BUILD_FIRMWARE)
  add_subdirectory(firmware)
endif()
if(MICROROV_BUILD_STATION)
  add_subdirectory(src/fil)
  add_subdirectory(src/station)
  add_subdirectory(apps/microrov)
endif()

include(cmake/install.cmake)

if(MICROROV_BUILD_TESTS)
  # What each library links, for the architecture test.
  set(MICROROV_LINKS_FILE ${CMAKE_BINARY_DIR}/library_links.cmake)
  microrov_write_links(${MICROROV_LINKS_FILE})

  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)

  # The install, used by a fresh project through find_package (tests/cli/consumer). Under the
  # sanitizers the consumer is built with them too: the installed archives call their runtime.
  set(consumer_flags "")
  if(MICROROV_SANITIZE)
    set(consumer_flags "-fsanitize=address,undefined -fno-sanitize-recover=all -DEIGEN_MALLOC_ALREADY_ALIGNED=1")
  endif()
  set(consumer_dir ${PROJECT_BINARY_DIR}/consumer)
  add_test(NAME cli.ConsumerBuildsAgainstTheInstall
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${consumer_dir}/prefix
                   -DWORK=${consumer_dir}/build -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR}
                   "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" "-DFLAGS=${consumer_flags}"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/consumer/run_consumer.cmake)
  set_tests_properties(cli.ConsumerBuildsAgainstTheInstall PROPERTIES TIMEOUT 120 COST 500)
  # As a subproject with only Eigen to find (tests/cli/subproject): the libraries alone.
  set(no_packages "")
  foreach(p nlohmann_json tomlplusplus Pagmo CLI11 fmt GTest benchmark)
    list(APPEND no_packages -DCMAKE_DISABLE_FIND_PACKAGE_${p}=ON)
  endforeach()
  add_test(NAME cli.SubprojectNeedsOnlyEigenForLti
           COMMAND ${CMAKE_COMMAND} --fresh -S ${PROJECT_SOURCE_DIR}/tests/cli/subproject -B ${PROJECT_BINARY_DIR}/subproject
                   -G ${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DMICROROV_SOURCE_DIR=${PROJECT_SOURCE_DIR} ${no_packages})
  set_tests_properties(cli.SubprojectNeedsOnlyEigenForLti PROPERTIES TIMEOUT 120)
endif()

if(MICROROV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
