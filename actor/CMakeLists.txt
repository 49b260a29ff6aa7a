# actor: mact_simulate (go-to-goal controller in the arena simulator); the
# actor process itself is added by its issue.
add_executable(mact_simulate simulate_main.cpp)
target_link_libraries(mact_simulate PRIVATE mact::sim CLI11::CLI11 mact_warnings)

# mact_actor: the actor side's own library (no DDS): mact_evaluate's report
# (tables, CSV, plots). The rollout and the evaluation protocol it runs are
# shared with the learner and live in common/rollout.
add_library(mact_actor
  evaluation_report.cpp
)
add_library(mact::actor ALIAS mact_actor)
target_include_directories(mact_actor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_actor PUBLIC mact::rollout PRIVATE mact_warnings)

# mact_evaluate: APF / ORCA / go-to-goal / learned policies through the
# evaluation protocol; comparison tables and trajectory plots.
add_executable(mact_evaluate evaluate_main.cpp)
target_link_libraries(mact_evaluate PRIVATE mact::actor mact::policy_factory CLI11::CLI11
  mact_warnings)

# The actor process: Rollout + DDS (actor_service.cpp is its adapter).
add_library(mact_actor_service actor_service.cpp)
add_library(mact::actor_service ALIAS mact_actor_service)
target_link_libraries(mact_actor_service PUBLIC mact::rollout mact::dds_messages spdlog::spdlog PRIVATE mact_warnings)
add_executable(mact_actor_process actor_main.cpp)
set_target_properties(mact_actor_process PROPERTIES OUTPUT_NAME mact_actor)
target_link_libraries(mact_actor_process PRIVATE mact::actor_service CLI11::CLI11 mact_warnings)
