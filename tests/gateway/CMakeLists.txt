# tests for gateway/
mact_add_test(NAME epuck_link_test SOURCES epuck_link_test.cpp
  LIBS mact::gateway LABEL unit TIMEOUT 60)
mact_add_test(NAME epuck_protocol_test SOURCES epuck_protocol_test.cpp
  LIBS mact::gateway LABEL unit TIMEOUT 60)
mact_add_test(NAME gateway_core_test SOURCES gateway_core_test.cpp
  LIBS mact::gateway LABEL unit TIMEOUT 60)
mact_add_test(NAME lab_transitions_test SOURCES lab_transitions_test.cpp
  LIBS mact::gateway mact::replay LABEL unit TIMEOUT 60)
mact_add_test(NAME mocap_frame_test SOURCES mocap_frame_test.cpp
  LIBS mact::gateway LABEL unit TIMEOUT 60)
mact_add_test(NAME safety_test SOURCES safety_test.cpp
  LIBS mact::gateway LABEL unit TIMEOUT 60)
mact_add_test(NAME velocity_estimator_test SOURCES velocity_estimator_test.cpp
  LIBS mact::gateway LABEL unit TIMEOUT 60)
add_subdirectory(emulator)
