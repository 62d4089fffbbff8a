# Excitation signals for experiments (multistep, PRBS, random binary): below both the vehicle's
# experiments, which play them, and the identification tests, which fit to them.
add_library(microrov_excitation signals.cpp)
add_library(microrov::excitation ALIAS microrov_excitation)
target_include_directories(microrov_excitation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
microrov_warnings(microrov_excitation)
