# Integration tests of the service: mact_actor, mact_learner and
# mact_discriminator as real processes over real DDS, inside a private network
# namespace (run_isolated.sh; skipped, never run on the host network, where no
# namespace can be made).
add_executable(service_test service_test.cpp)
target_link_libraries(service_test PRIVATE mact::dds mact::dds_messages mact::sim mact::nn mact::idl mact::process
  GTest::gtest GTest::gtest_main mact_warnings)
target_include_directories(service_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(service_test PRIVATE MACT_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(service_test mact_actor_process mact_learner_process mact_discriminator_process mact_monitor_tool cyclone_count)
add_test(NAME service_test
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/common/dds/run_isolated.sh $<TARGET_FILE:service_test>)
set_tests_properties(service_test PROPERTIES LABELS integration TIMEOUT 400 SKIP_RETURN_CODE 77
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Must-show (7): two network namespaces joined by veth as two hosts, UDP only,
# a discovery server (fastdds discovery). Needs root; skipped where it cannot.
add_test(NAME multihost_test COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(multihost_test PROPERTIES LABELS integration TIMEOUT 200 SKIP_RETURN_CODE 77
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# mact_evaluate and mact_train given bad policy / checkpoint files (no DDS).
mact_add_test(NAME policy_files_test SOURCES policy_files_test.cpp
  LIBS mact::process mact::local_trainer LABEL integration TIMEOUT 300)
target_compile_definitions(policy_files_test PRIVATE MACT_EVALUATE="$<TARGET_FILE:mact_evaluate>"
  MACT_TRAIN="$<TARGET_FILE:mact_train>")
add_dependencies(policy_files_test mact_evaluate mact_train)

# The gateway in closed loop with the lab emulator (issue 13's must-shows):
# real processes, loopback TCP, DDS in a private network namespace.
add_executable(gateway_test gateway_test.cpp)
target_link_libraries(gateway_test PRIVATE mact::dds_messages mact::sim mact::nn mact::idl mact::process
  GTest::gtest GTest::gtest_main mact_warnings)
target_include_directories(gateway_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(gateway_test PRIVATE MACT_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(gateway_test mact_gateway_process mact_lab_emulator mact_promote mact_watchdog)
add_test(NAME gateway_test
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/common/dds/run_isolated.sh $<TARGET_FILE:gateway_test>)
set_tests_properties(gateway_test PROPERTIES LABELS integration TIMEOUT 600 SKIP_RETURN_CODE 77
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
