# A fresh project using an installed microrov: find_package and the libraries below the station.
cmake_minimum_required(VERSION 3.25)
project(microrov_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(microrov 0.1 REQUIRED COMPONENTS lti sysid excitation vehicle tune control link)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE microrov::lti microrov::sysid microrov::excitation microrov::vehicle microrov::tune
                                       microrov::control microrov::link)
