# tests for actor/: mact_evaluate's report (the rollout and the evaluation
# protocol are tested in tests/common/rollout)
mact_add_test(NAME actor_evaluation_report_test SOURCES evaluation_report_test.cpp
  LIBS mact::actor mact::baselines LABEL unit TIMEOUT 60)
mact_add_test(NAME actor_step_pacer_test SOURCES step_pacer_test.cpp
  LIBS mact::actor_service LABEL unit TIMEOUT 60)
mact_add_test(NAME actor_config_test SOURCES actor_config_test.cpp
  LIBS mact::actor_service LABEL unit TIMEOUT 60)
