# tests for common/rollout: the rollout and the evaluation protocol
mact_add_test(NAME rollout_rollout_test SOURCES rollout_test.cpp LIBS mact::rollout LABEL unit TIMEOUT 120)
mact_add_test(NAME rollout_evaluation_test SOURCES evaluation_test.cpp LIBS mact::rollout LABEL unit
  TIMEOUT 60)
