# tests/discriminator: the discriminator process's parts without DDS.
mact_add_test(NAME discriminator_step_budget_test SOURCES step_budget_test.cpp
  LIBS mact::discriminator_service LABEL unit TIMEOUT 60)
mact_add_test(NAME discriminator_config_test SOURCES config_test.cpp
  LIBS mact::discriminator_service LABEL unit TIMEOUT 60)
