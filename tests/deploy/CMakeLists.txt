# tests for deploy/tools (mact_launch).

# Unit: the cluster YAML and the argv built from it.
mact_add_test(NAME cluster_config_test SOURCES cluster_config_test.cpp
  LIBS mact::cluster LABEL unit TIMEOUT 60)
target_compile_definitions(cluster_config_test PRIVATE MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Unit: a staged training config on the cluster (one cluster per stage, the
# combined curve, the progress line's stage).
mact_add_test(NAME cluster_stages_test SOURCES cluster_stages_test.cpp
  LIBS mact::cluster LABEL unit TIMEOUT 60)
target_compile_definitions(cluster_stages_test PRIVATE MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Integration: the real mact_launch over stand-in children (fake_bin/, shell
# scripts; staged runs included); no DDS.
mact_add_test(NAME launch_test SOURCES launch_test.cpp
  LIBS mact::process mact::util LABEL integration TIMEOUT 120)
target_compile_definitions(launch_test PRIVATE MACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MACT_LAUNCH="$<TARGET_FILE:mact_launch>")
add_dependencies(launch_test mact_launch)

# Unit: the monitor's view of the cluster (no DDS).
mact_add_test(NAME monitor_test SOURCES monitor_test.cpp LIBS mact::monitor LABEL unit TIMEOUT 60)

# Unit: deploy/shm_clean.sh removes the data-sharing segments nothing maps
# and keeps a mapped one (in a temp folder, never /dev/shm).
add_test(NAME shm_clean_test COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/shm_clean_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(shm_clean_test PROPERTIES LABELS unit TIMEOUT 60)
