# mact::gateway: mocap poses -> observations -> policy -> wheel commands for
# E-puck2 robots, with the safety layer, and the robots' transitions as
# TransitionChunks (all logic, testable without DDS).
add_library(mact_gateway
  epuck_link.cpp
  epuck_protocol.cpp
  gateway_config.cpp
  gateway_core.cpp
  lab_transitions.cpp
  mocap_frame.cpp
  safety.cpp
  velocity_estimator.cpp
)
add_library(mact::gateway ALIAS mact_gateway)
target_include_directories(mact_gateway PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_gateway PUBLIC mact::sim mact::nn mact::util PRIVATE mact_warnings)

# The gateway process: GatewayCore + DDS + E-puck2 links (gateway_service.cpp
# is its adapter), and the operator's tools around it.
add_library(mact_gateway_service gateway_service.cpp)
add_library(mact::gateway_service ALIAS mact_gateway_service)
target_link_libraries(mact_gateway_service PUBLIC mact::gateway mact::dds_messages mact::policy_factory
  spdlog::spdlog PRIVATE mact_warnings)
add_executable(mact_gateway_process gateway_main.cpp)
set_target_properties(mact_gateway_process PROPERTIES OUTPUT_NAME mact_gateway)
target_link_libraries(mact_gateway_process PRIVATE mact::gateway_service CLI11::CLI11 mact_warnings)
foreach(tool estop promote watchdog)
  add_executable(mact_${tool} ${tool}_main.cpp)
  target_link_libraries(mact_${tool} PRIVATE mact::gateway mact::dds_messages spdlog::spdlog CLI11::CLI11
    mact_warnings)
endforeach()

add_subdirectory(emulator)
