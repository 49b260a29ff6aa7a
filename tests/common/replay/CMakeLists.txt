# tests for common/replay: continuous-transition buffer + mixup
mact_add_test(NAME replay_continuous_buffer_test SOURCES continuous_buffer_test.cpp
  LIBS mact::replay LABEL unit TIMEOUT 120)
mact_add_test(NAME replay_mixup_test SOURCES mixup_test.cpp
  LIBS mact::replay LABEL unit TIMEOUT 120)
