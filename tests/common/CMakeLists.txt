mact_add_test(NAME util_config_test SOURCES util/config_test.cpp LIBS mact::util LABEL unit TIMEOUT 60)
add_subdirectory(sim)
add_subdirectory(nn)
add_subdirectory(dds)
