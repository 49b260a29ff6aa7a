# tests for common/energy: the energy model and the beta solver
mact_add_test(NAME energy_energy_model_test SOURCES energy_model_test.cpp
  LIBS mact::energy LABEL unit TIMEOUT 120)
mact_add_test(NAME energy_beta_solver_test SOURCES beta_solver_test.cpp
  LIBS mact::energy LABEL unit TIMEOUT 120)
