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
option(MICROROV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MICROROV_BUILD_BENCH "Build the Google Benchmark programs" ON)

include(cmake/warnings.cmake)
include(cmake/layers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(Pagmo REQUIRED)
find_package(Threads REQUIRED)

if(MICROROV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its own aligned allocator unless told that malloc aligns (it
  # does, to 16 bytes, here too). libpagmo was built without ASan and frees the Eigen members of
  # its algorithms with plain free(): both sides must use the same allocator.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

add_subdirectory(src/io)
add_subdirectory(src/excitation)
add_subdirectory(src/lti)
add_subdirectory(src/control)
add_subdirectory(src/link)
add_subdirectory(src/scaleout)
add_subdirectory(src/sysid)
add_subdirectory(src/vehicle)
add_subdirectory(src/tune)
add_subdirectory(src/ensemble)
add_subdirectory(src/report)
add_subdirectory(firmware)
add_subdirectory(src/fil)
add_subdirectory(src/station)
add_subdirectory(apps/microrov)

# What each library links, for the architecture test.
set(MICROROV_LINKS_FILE ${CMAKE_BINARY_DIR}/library_links.cmake)
microrov_write_links(${MICROROV_LINKS_FILE})

if(MICROROV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(MICROROV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
