# tests/interop: the IDL contract against a second DDS vendor (Cyclone DDS
# 0.10, found in the top-level CMakeLists.txt) and against ROS 2's .msg files.

find_program(MACT_IDLC_EXECUTABLE idlc REQUIRED)

# Unit: Cyclone's idlc accepts every idl/*.idl (globbed when the test runs, so
# a new file is covered at once), and refuses the case collision that
# idl/beta.idl once had (so the check itself can fail).
add_test(NAME idlc_accepts_every_idl
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/idlc_check.sh ${MACT_IDLC_EXECUTABLE}
          ${PROJECT_SOURCE_DIR}/idl ${CMAKE_CURRENT_BINARY_DIR}/idlc_accepts accepted)
add_test(NAME idlc_refuses_case_collision
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/idlc_check.sh ${MACT_IDLC_EXECUTABLE}
          ${CMAKE_CURRENT_SOURCE_DIR}/refused_idl ${CMAKE_CURRENT_BINARY_DIR}/idlc_refuses refused)
set_tests_properties(idlc_accepts_every_idl idlc_refuses_case_collision PROPERTIES
  LABELS unit TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Unit: every idl/msg/*.msg lists the fields of its IDL struct, in order, with
# the ROS 2 type of each IDL type.
mact_add_test(NAME msg_matches_idl_test SOURCES msg_matches_idl_test.cpp
  LABEL unit TIMEOUT 60)
target_compile_definitions(msg_matches_idl_test PRIVATE MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Cyclone C for the monitoring types, generated at build time by idlc (never
# committed). The generated C uses compound literals: it is compiled as C.
enable_language(C)
set(MACT_CYCLONE_GENERATED_ROOT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(MACT_CYCLONE_OUTPUT_DIR ${MACT_CYCLONE_GENERATED_ROOT}/cyclone)
set(MACT_CYCLONE_SOURCES "")
foreach(name IN ITEMS episode stats)
  set(idl ${PROJECT_SOURCE_DIR}/idl/${name}.idl)
  add_custom_command(
    OUTPUT ${MACT_CYCLONE_OUTPUT_DIR}/${name}.c ${MACT_CYCLONE_OUTPUT_DIR}/${name}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${MACT_CYCLONE_OUTPUT_DIR}
    COMMAND ${MACT_IDLC_EXECUTABLE} -I ${PROJECT_SOURCE_DIR}/idl -o ${MACT_CYCLONE_OUTPUT_DIR} ${idl}
    DEPENDS ${idl}
    COMMENT "idlc: generating Cyclone DDS C for ${name}.idl"
    VERBATIM)
  list(APPEND MACT_CYCLONE_SOURCES ${MACT_CYCLONE_OUTPUT_DIR}/${name}.c ${MACT_CYCLONE_OUTPUT_DIR}/${name}.h)
endforeach()
add_library(mact_cyclone_types STATIC ${MACT_CYCLONE_SOURCES})
target_include_directories(mact_cyclone_types SYSTEM PUBLIC ${MACT_CYCLONE_GENERATED_ROOT})
target_link_libraries(mact_cyclone_types PUBLIC CycloneDDS::ddsc)

# cyclone_count: a Cyclone DDS reader that counts samples (see its header).
add_executable(cyclone_count cyclone_count.cpp)
target_link_libraries(cyclone_count PRIVATE mact_cyclone_types CLI11::CLI11 mact_warnings)
target_compile_definitions(cyclone_count PRIVATE MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Integration: a Fast DDS writer (common/dds, default profile) and cyclone_count
# child processes, under plain and ROS 2 names. Registered by hand so that it
# runs inside a private network namespace when permitted (run_isolated.sh).
add_executable(cyclone_interop_test cyclone_interop_test.cpp)
target_link_libraries(cyclone_interop_test PRIVATE mact::dds mact::idl
  GTest::gtest GTest::gtest_main mact_warnings)
target_compile_definitions(cyclone_interop_test PRIVATE
  MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MACT_CYCLONE_COUNT="$<TARGET_FILE:cyclone_count>")
add_dependencies(cyclone_interop_test cyclone_count)
add_test(NAME cyclone_interop_test
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/common/dds/run_isolated.sh
          $<TARGET_FILE:cyclone_interop_test>)
set_tests_properties(cyclone_interop_test PROPERTIES LABELS integration TIMEOUT 120 SKIP_RETURN_CODE 77
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Integration: with a type object registered (episode.idl generated again here
# with -typeobject, into its own library: the same C++ names as mact_idl, so
# never linked together), common/dds keeps XTypes type information out of
# discovery, which Cyclone DDS 0.10 would refuse.
find_program(MACT_FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)
set(MACT_TYPEOBJECT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated_typeobject)
set(MACT_TYPEOBJECT_SOURCES
  ${MACT_TYPEOBJECT_DIR}/episode.cxx
  ${MACT_TYPEOBJECT_DIR}/episodePubSubTypes.cxx
  ${MACT_TYPEOBJECT_DIR}/episodeTypeObject.cxx)
add_custom_command(
  OUTPUT ${MACT_TYPEOBJECT_SOURCES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MACT_TYPEOBJECT_DIR}
  COMMAND ${MACT_FASTDDSGEN_EXECUTABLE} -typeobject -replace -d ${MACT_TYPEOBJECT_DIR}
          ${PROJECT_SOURCE_DIR}/idl/episode.idl
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/episode.idl
  COMMENT "fastddsgen -typeobject: episode.idl for cyclone_interop_type_information_test"
  VERBATIM)
add_library(mact_episode_typeobject STATIC ${MACT_TYPEOBJECT_SOURCES})
target_include_directories(mact_episode_typeobject SYSTEM PUBLIC ${MACT_TYPEOBJECT_DIR})
target_link_libraries(mact_episode_typeobject PUBLIC fastrtps fastcdr)

add_executable(cyclone_interop_type_information_test cyclone_interop_type_information_test.cpp)
target_link_libraries(cyclone_interop_type_information_test PRIVATE mact::dds mact_episode_typeobject
  GTest::gtest GTest::gtest_main mact_warnings)
target_compile_definitions(cyclone_interop_type_information_test PRIVATE
  MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MACT_CYCLONE_COUNT="$<TARGET_FILE:cyclone_count>")
add_dependencies(cyclone_interop_type_information_test cyclone_count)
add_test(NAME cyclone_interop_type_information_test
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/common/dds/run_isolated.sh
          $<TARGET_FILE:cyclone_interop_type_information_test>)
set_tests_properties(cyclone_interop_type_information_test PROPERTIES LABELS integration TIMEOUT 120 SKIP_RETURN_CODE 77
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
