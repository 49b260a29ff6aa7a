# tests for gateway/emulator (the lab emulator)
mact_add_test(NAME lab_emulator_mocap_sampler_test SOURCES mocap_sampler_test.cpp
  LIBS mact::lab_emulator LABEL unit TIMEOUT 60)
mact_add_test(NAME lab_emulator_tcp_server_test SOURCES epuck_tcp_server_test.cpp
  LIBS mact::lab_emulator LABEL unit TIMEOUT 60)
mact_add_test(NAME lab_emulator_test SOURCES lab_emulator_test.cpp
  LIBS mact::lab_emulator LABEL unit TIMEOUT 60)
