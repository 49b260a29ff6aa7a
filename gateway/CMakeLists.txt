# mact::gateway: mocap poses -> observations -> policy -> wheel commands for
# E-puck2 robots, with the safety layer (all logic, testable without DDS).
add_library(mact_gateway
  epuck_link.cpp
  epuck_protocol.cpp
  mocap_frame.cpp
  safety.cpp
  velocity_estimator.cpp
)
add_library(mact::gateway ALIAS mact_gateway)
target_include_directories(mact_gateway PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_gateway PUBLIC mact::sim mact::util PRIVATE mact_warnings)
add_subdirectory(emulator)
