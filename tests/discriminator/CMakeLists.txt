# tests for discriminator
mact_add_test(NAME discriminator_energy_model_test SOURCES energy_model_test.cpp
  LIBS mact::discriminator LABEL unit TIMEOUT 120)
mact_add_test(NAME discriminator_beta_solver_test SOURCES beta_solver_test.cpp
  LIBS mact::discriminator LABEL unit TIMEOUT 120)
