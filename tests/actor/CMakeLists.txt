# tests for actor/
mact_add_test(NAME actor_rollout_test SOURCES rollout_test.cpp LIBS mact::actor LABEL unit TIMEOUT 120)
