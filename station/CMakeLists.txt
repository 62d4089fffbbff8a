# The ground station: transports (serial port, the emulated firmware, the native simulator
# speaking MAVLink), the link, logs and missions.
add_library(microrov_station
  fil_transport.cpp
  live_state.cpp
  mission.cpp
  serial_transport.cpp
  sim_transport.cpp
  station.cpp
  telemetry_log.cpp
  udp_relay.cpp)
add_library(microrov::station ALIAS microrov_station)
target_include_directories(microrov_station PUBLIC ${PROJECT_SOURCE_DIR}/include
                                            PRIVATE ${PROJECT_SOURCE_DIR}/firmware)  # fw::Vehicle for --sim
target_link_libraries(microrov_station PUBLIC microrov::link microrov::vehicle nlohmann_json::nlohmann_json
                                       PRIVATE microrov::fil fmt::fmt tomlplusplus::tomlplusplus)
microrov_warnings(microrov_station)
