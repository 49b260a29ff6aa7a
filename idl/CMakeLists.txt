# idl/: the DDS wire contract. C++ is generated at build time by fastddsgen
# into ${CMAKE_BINARY_DIR}/generated/idl and never committed.
#
# Consumers include the generated headers as "idl/<name>.h" and
# "idl/<name>PubSubTypes.h" (e.g. "idl/policyPubSubTypes.h"). Only DDS
# adapters at a process's edge should do so; core headers never.

find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

# One IDL per topic family. fastddsgen also generates every IDL that a listed
# one #includes, so all of them are run in ONE command (two commands writing
# the same file would race under a parallel build).
set(MACT_IDL_NAMES
  ros2_builtin_interfaces
  ros2_std_msgs
  ros2_geometry_msgs
  transitions
  policy
  beta
  episode
  stats
  mocap
  wheel_cmd
  estop
)

set(MACT_IDL_GENERATED_ROOT ${CMAKE_BINARY_DIR}/generated)
set(MACT_IDL_OUTPUT_DIR ${MACT_IDL_GENERATED_ROOT}/idl)

set(MACT_IDL_FILES "")
set(MACT_IDL_SOURCES "")
set(MACT_IDL_HEADERS "")
foreach(name IN LISTS MACT_IDL_NAMES)
  list(APPEND MACT_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND MACT_IDL_SOURCES
    ${MACT_IDL_OUTPUT_DIR}/${name}.cxx
    ${MACT_IDL_OUTPUT_DIR}/${name}PubSubTypes.cxx)
  list(APPEND MACT_IDL_HEADERS
    ${MACT_IDL_OUTPUT_DIR}/${name}.h
    ${MACT_IDL_OUTPUT_DIR}/${name}PubSubTypes.h)
endforeach()

add_custom_command(
  OUTPUT ${MACT_IDL_SOURCES} ${MACT_IDL_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MACT_IDL_OUTPUT_DIR}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${MACT_IDL_OUTPUT_DIR}
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${MACT_IDL_FILES}
  DEPENDS ${MACT_IDL_FILES}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "fastddsgen: generating C++ for the MACT DDS types"
  VERBATIM
)

# Generated code gets the default warnings only (not mact_warnings).
add_library(mact_idl ${MACT_IDL_SOURCES} ${MACT_IDL_HEADERS})
add_library(mact::idl ALIAS mact_idl)
target_include_directories(mact_idl SYSTEM PUBLIC ${MACT_IDL_GENERATED_ROOT})
# Generated headers include their siblings without the idl/ prefix.
target_include_directories(mact_idl PRIVATE ${MACT_IDL_OUTPUT_DIR})
target_link_libraries(mact_idl PUBLIC fastrtps fastcdr)
set_target_properties(mact_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
