# tests for common/nn
mact_add_test(NAME nn_mlp_test SOURCES mlp_test.cpp LIBS mact::nn LABEL unit TIMEOUT 60)
mact_add_test(NAME nn_optimizer_test SOURCES optimizer_test.cpp LIBS mact::nn LABEL unit TIMEOUT 60)
mact_add_test(NAME nn_serialization_test SOURCES serialization_test.cpp LIBS mact::nn
  LABEL unit TIMEOUT 60)
mact_add_test(NAME nn_gaussian_policy_test SOURCES gaussian_policy_test.cpp LIBS mact::nn
  LABEL unit TIMEOUT 60)
