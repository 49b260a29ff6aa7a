# tests for gateway/emulator (the lab emulator)
mact_add_test(NAME lab_emulator_mocap_sampler_test SOURCES mocap_sampler_test.cpp
  LIBS mact::lab_emulator LABEL unit TIMEOUT 60)
mact_add_test(NAME lab_emulator_tcp_server_test SOURCES epuck_tcp_server_test.cpp
  LIBS mact::lab_emulator LABEL unit TIMEOUT 60)
mact_add_test(NAME lab_emulator_test SOURCES lab_emulator_test.cpp
  LIBS mact::lab_emulator LABEL unit TIMEOUT 60)

# mact_lab_emulator as a real process over real DDS and TCP, in a private
# network namespace (run_isolated.sh; skipped where none can be made). DDS
# domains 70-74. The test binary is also the TCP client it kills (own main).
add_executable(lab_emulator_process_test lab_emulator_process_test.cpp)
target_link_libraries(lab_emulator_process_test PRIVATE mact::gateway mact::dds mact::idl mact::process
  GTest::gtest mact_warnings)
target_include_directories(lab_emulator_process_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lab_emulator_process_test PRIVATE
  MACT_LAB_EMULATOR="$<TARGET_FILE:mact_lab_emulator>")
add_dependencies(lab_emulator_process_test mact_lab_emulator)
add_test(NAME lab_emulator_process_test
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/common/dds/run_isolated.sh $<TARGET_FILE:lab_emulator_process_test>)
set_tests_properties(lab_emulator_process_test PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
