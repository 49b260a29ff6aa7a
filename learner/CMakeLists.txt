# learner/: SAC update, continuous-transition buffer and mixup.
# Each engineer edits only their own source lines.
add_library(mact_learner
  # SAC update (and its optional helper thread for the second critic)
  sac.cpp
  update_helper.cpp
  # the learner step: ingest chunks, update, versioned policy
  learner_core.cpp
)
add_library(mact::learner ALIAS mact_learner)
target_include_directories(mact_learner PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(mact_learner PUBLIC Eigen3::Eigen mact::util mact::nn mact::replay mact::sim Threads::Threads PRIVATE mact::process mact_warnings)

# In-process trainer: the rollout, the learner step and the discriminator step
# (common/rollout, learner/, common/energy) wired in one process.
add_library(mact_local_trainer
  local_trainer.cpp
  training_run.cpp
  learning_curve.cpp
  # which policy a run ships (validation seeds)
  policy_selector.cpp
  # PPO with parameter sharing (baseline of the paper's Table 1): update + in-process
  # trainer (algorithm: ppo); here because a staged config's stages run either trainer
  ppo.cpp
  ppo_trainer.cpp
  # stages: in one config, run one after another (mact_train)
  training_stages.cpp
)
add_library(mact::local_trainer ALIAS mact_local_trainer)
target_link_libraries(mact_local_trainer PUBLIC mact::learner mact::energy mact::rollout mact::dds_messages
  mact::sim mact::nn mact::util spdlog::spdlog PRIVATE mact_warnings)

add_executable(mact_train train_main.cpp)
target_link_libraries(mact_train PRIVATE mact::local_trainer CLI11::CLI11 mact_warnings)

# mact::ppo: the name PPO's users link (its sources are in mact_local_trainer).
add_library(mact_ppo INTERFACE)
add_library(mact::ppo ALIAS mact_ppo)
target_link_libraries(mact_ppo INTERFACE mact::local_trainer)

# The learner process: LearnerCore + RateLimiter + DDS (learner_service.cpp is its adapter).
add_library(mact_learner_service learner_service.cpp rate_limiter.cpp
  # evaluations beside the updates (service.background_evaluation)
  background_job.cpp)
add_library(mact::learner_service ALIAS mact_learner_service)
target_link_libraries(mact_learner_service PUBLIC mact::local_trainer mact::dds_messages spdlog::spdlog
  PRIVATE mact::process mact_warnings)
add_executable(mact_learner_process learner_main.cpp)
set_target_properties(mact_learner_process PROPERTIES OUTPUT_NAME mact_learner)
target_link_libraries(mact_learner_process PRIVATE mact::learner_service CLI11::CLI11 mact_warnings)
