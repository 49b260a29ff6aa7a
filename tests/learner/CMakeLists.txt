# tests for learner
# SAC
mact_add_test(NAME learner_sac_test SOURCES sac_test.cpp LIBS mact::learner LABEL unit TIMEOUT 120)
# The update's helper thread: every job runs once, on the helper or taken back by the caller
mact_add_test(NAME learner_update_helper_test SOURCES update_helper_test.cpp LIBS mact::learner LABEL unit TIMEOUT 120)
# In-process trainer end to end (label learning: part of the default test set, minutes)
mact_add_test(NAME learner_sac_learns_test SOURCES sac_learns_test.cpp
  LIBS mact::local_trainer LABEL learning TIMEOUT 600)
# PPO: GAE, clipped surrogate, gradient clipping, config errors, toy task (unit)
mact_add_test(NAME learner_ppo_test SOURCES ppo_test.cpp LIBS mact::ppo LABEL unit TIMEOUT 120)
# PPO trainer end to end on 2 agents (label learning; ~3 s measured)
mact_add_test(NAME learner_ppo_learns_test SOURCES ppo_learns_test.cpp
  LIBS mact::ppo LABEL learning TIMEOUT 600)
# The learner step and the service's rate limiter (unit)
mact_add_test(NAME learner_core_test SOURCES learner_core_test.cpp LIBS mact::learner LABEL unit TIMEOUT 120)
mact_add_test(NAME learner_rate_limiter_test SOURCES rate_limiter_test.cpp LIBS mact::learner_service
  LABEL unit TIMEOUT 60)
# The learner's background evaluation thread: one job at a time, in order, errors rethrown (unit)
mact_add_test(NAME learner_background_job_test SOURCES background_job_test.cpp LIBS mact::learner_service
  LABEL unit TIMEOUT 60)
# When the learner writes its stats: periodic samples and the update-count samples between them (unit)
mact_add_test(NAME learner_stats_clock_test SOURCES stats_clock_test.cpp LIBS mact::learner_service
  LABEL unit TIMEOUT 60)
# Staged training configs: reading and checking stages:, recipe_10.yaml == the two measured configs (unit)
mact_add_test(NAME learner_training_stages_test SOURCES training_stages_test.cpp LIBS mact::local_trainer
  LABEL unit TIMEOUT 60)
# Two stages on a tiny budget: checkpoint carried, combined curve, stop, --from-stage (label learning; seconds)
mact_add_test(NAME learner_training_stages_run_test SOURCES training_stages_run_test.cpp
  LIBS mact::local_trainer LABEL learning TIMEOUT 300)
# Every shipped config loads with its reader; experiment configs are overlays with their own
# output folders and no start in runs/ (issue 12, "Config overlays"; unit, well under a second)
mact_add_test(NAME learner_experiment_configs_test SOURCES experiment_configs_test.cpp
  LIBS mact::local_trainer mact::ppo mact::cluster mact::gateway mact::lab_emulator mact::baselines
  LABEL unit TIMEOUT 60)
# Which policy a run ships: the best on the validation seeds, resumed, off (unit)
mact_add_test(NAME learner_policy_selector_test SOURCES policy_selector_test.cpp
  LIBS mact::local_trainer mact::baselines LABEL unit TIMEOUT 60)
# A resumed learner's wall clock continues its curve (unit)
mact_add_test(NAME learner_training_run_test SOURCES training_run_test.cpp LIBS mact::local_trainer
  LABEL unit TIMEOUT 60)
# MACT through the in-process trainer on a short run: relative tolerance binds, the reference
# M = 0.1 does not, the slot guard acts, SAC mixes nothing (unit; a few seconds)
mact_add_test(NAME learner_mact_trainer_test SOURCES mact_trainer_test.cpp LIBS mact::local_trainer
  LABEL unit TIMEOUT 120)
# Two PPO stages on a tiny budget: PPO's checkpoint carried, combined curve, --from-stage, stop
# (label learning; seconds)
mact_add_test(NAME learner_training_stages_ppo_run_test SOURCES training_stages_ppo_run_test.cpp
  LIBS mact::ppo LABEL learning TIMEOUT 300)
# The service learner's env-step count from chunks: arena steps, as the in-process trainer counts (unit)
mact_add_test(NAME learner_env_step_counter_test SOURCES env_step_counter_test.cpp
  LIBS mact::learner mact::rollout LABEL unit TIMEOUT 60)
