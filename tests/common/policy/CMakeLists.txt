# tests for common/policy
mact_add_test(NAME policy_factory_test SOURCES policy_factory_test.cpp LIBS mact::policy_factory
  LABEL unit TIMEOUT 60)
