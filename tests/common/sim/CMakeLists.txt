# tests for common/sim
mact_add_test(NAME sim_scenario_config_test SOURCES scenario_config_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
mact_add_test(NAME sim_observation_test SOURCES observation_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
mact_add_test(NAME sim_reward_test SOURCES reward_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
mact_add_test(NAME sim_metrics_test SOURCES metrics_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
mact_add_test(NAME sim_arena_test SOURCES arena_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 120)
mact_add_test(NAME sim_layout_test SOURCES layout_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
