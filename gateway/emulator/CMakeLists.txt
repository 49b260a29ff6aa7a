# mact_lab_emulator: simulated E-puck2 robots behind the real robots'
# interfaces (mocap poses out; E-puck2 Wi-Fi TCP, mact/wheel_cmd and ROS 2
# cmd_vel in). The library holds all the logic; LabCore (no DDS) is what the
# unit tests drive, lab_emulator_dds.cpp is the DDS edge and the real-time loop.
add_library(mact_lab_emulator_lib
  mocap_sampler.cpp
  epuck_tcp_server.cpp
  lab_emulator.cpp
  lab_emulator_dds.cpp
)
add_library(mact::lab_emulator ALIAS mact_lab_emulator_lib)
target_include_directories(mact_lab_emulator_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_lab_emulator_lib PUBLIC mact::gateway mact::sim mact::dds mact::util
  PRIVATE mact::idl spdlog::spdlog mact_warnings)

add_executable(mact_lab_emulator emulator_main.cpp)
target_link_libraries(mact_lab_emulator PRIVATE mact::lab_emulator CLI11::CLI11 mact_warnings)
