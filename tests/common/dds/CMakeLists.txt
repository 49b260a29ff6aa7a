# tests for common/dds and the IDL contract.

# Unit: profile loading, topic names, profile file consistency. No DDS traffic.
mact_add_test(NAME dds_profiles_test SOURCES dds_profiles_test.cpp
  LIBS mact::dds LABEL unit TIMEOUT 60)
target_compile_definitions(dds_profiles_test PRIVATE MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Unit: the service: block of a training config.
mact_add_test(NAME dds_service_config_test SOURCES service_config_test.cpp
  LIBS mact::dds_messages LABEL unit TIMEOUT 60)

# Integration: every IDL type written by one participant and read by another
# over the default profile. Registered by hand (not mact_add_test) so that it
# runs inside a private network namespace when permitted (see run_isolated.sh).
add_executable(dds_roundtrip_test dds_roundtrip_test.cpp)
target_link_libraries(dds_roundtrip_test PRIVATE mact::dds mact::idl
  GTest::gtest GTest::gtest_main mact_warnings)
target_compile_definitions(dds_roundtrip_test PRIVATE MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME dds_roundtrip_test
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_isolated.sh $<TARGET_FILE:dds_roundtrip_test>)
set_tests_properties(dds_roundtrip_test PROPERTIES LABELS integration TIMEOUT 120 SKIP_RETURN_CODE 77
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Unit: the wire <-> core conversions of the process adapters (no DDS traffic).
mact_add_test(NAME dds_messages_test SOURCES messages_test.cpp LIBS mact::dds_messages LABEL unit TIMEOUT 60)
