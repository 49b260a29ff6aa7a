# tests for actor/
mact_add_test(NAME actor_rollout_test SOURCES rollout_test.cpp LIBS mact::actor LABEL unit TIMEOUT 120)
mact_add_test(NAME actor_evaluation_test SOURCES evaluation_test.cpp LIBS mact::actor LABEL unit
  TIMEOUT 60)
