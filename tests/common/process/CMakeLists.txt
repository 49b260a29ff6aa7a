# tests for common/process: real child processes (sh, sleep), no DDS.
mact_add_test(NAME process_child_process_test SOURCES child_process_test.cpp
  LIBS mact::process LABEL unit TIMEOUT 60)
mact_add_test(NAME process_supervisor_test SOURCES supervisor_test.cpp
  LIBS mact::process LABEL unit TIMEOUT 60)
