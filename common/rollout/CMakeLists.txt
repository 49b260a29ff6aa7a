# common/rollout: what the actor process, the in-process trainer and the
# learner's evaluations share - the rollout (arenas + the current policy ->
# per-agent chunks, episode results) and the evaluation protocol (fixed
# seeds, metrics, trajectories). No DDS.
add_library(mact_rollout
  evaluation.cpp
  rollout.cpp
)
add_library(mact::rollout ALIAS mact_rollout)
target_include_directories(mact_rollout PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_rollout PUBLIC mact::sim mact::nn mact::replay PRIVATE mact_warnings)
