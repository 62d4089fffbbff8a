add_library(microrov_tune
  campaign.cpp
  cluster_bfe.cpp
  cost.cpp
  evaluator.cpp
  mpa.cpp
  mprl.cpp
  problem.cpp
  robust_cost.cpp)
add_library(microrov::tune ALIAS microrov_tune)
target_include_directories(microrov_tune PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# pagmo from its static archive where there is one: the shared libpagmo builds the data of all its
# benchmark problems (CEC 2006-2014 tables) in static constructors, copying megabytes before
# main on every start of every program that links it (70 ms of `microrov --version`'s 90 ms).
# The archive links only the objects the algorithms use. It needs TBB, which the shared library
# brought along.
find_library(MICROROV_PAGMO_ARCHIVE NAMES libpagmo.a)
if(MICROROV_PAGMO_ARCHIVE)
  find_package(TBB REQUIRED CONFIG)
  add_library(pagmo_static INTERFACE)
  get_target_property(pagmo_includes Pagmo::pagmo INTERFACE_INCLUDE_DIRECTORIES)
  get_target_property(pagmo_links Pagmo::pagmo INTERFACE_LINK_LIBRARIES)
  target_include_directories(pagmo_static SYSTEM INTERFACE ${pagmo_includes})
  target_link_libraries(pagmo_static INTERFACE ${MICROROV_PAGMO_ARCHIVE} ${pagmo_links} TBB::tbb)
  set(pagmo_target pagmo_static)
else()
  set(pagmo_target Pagmo::pagmo)
endif()
# Installed, tune links the shared libpagmo: the archive and its TBB are this build's choice.
target_link_libraries(microrov_tune PUBLIC microrov::lti microrov::vehicle microrov::control microrov::scaleout
                      $<BUILD_INTERFACE:${pagmo_target}> $<INSTALL_INTERFACE:Pagmo::pagmo> Threads::Threads)
microrov_warnings(microrov_tune)
