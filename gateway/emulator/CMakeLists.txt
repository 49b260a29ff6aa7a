# mact_lab_emulator: simulated E-puck2 robots behind the real robots'
# interfaces (mocap poses out; E-puck2 Wi-Fi TCP, mact/wheel_cmd and ROS 2
# cmd_vel in). First its DDS-free parts: the mocap sampler and the per-robot
# E-puck2 TCP server.
add_library(mact_lab_emulator_lib
  mocap_sampler.cpp
  epuck_tcp_server.cpp
)
add_library(mact::lab_emulator ALIAS mact_lab_emulator_lib)
target_include_directories(mact_lab_emulator_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_lab_emulator_lib PUBLIC mact::gateway mact::util PRIVATE mact_warnings)
