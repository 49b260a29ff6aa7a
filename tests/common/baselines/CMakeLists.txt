# tests for common/baselines
mact_add_test(NAME baselines_observation_view_test SOURCES observation_view_test.cpp
  LIBS mact::baselines LABEL unit TIMEOUT 60)
mact_add_test(NAME baselines_orca_test SOURCES orca_test.cpp
  LIBS mact::baselines LABEL unit TIMEOUT 120)
mact_add_test(NAME baselines_apf_test SOURCES apf_test.cpp
  LIBS mact::baselines LABEL unit TIMEOUT 120)
