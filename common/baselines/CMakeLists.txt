# mact::baselines: the classical controllers behind the one policy interface
# (APF, ORCA, go-to-goal), reading the same observation the learned policies see.
add_library(mact_baselines
  observation_view.cpp
  observation_policy.cpp
  drive.cpp
  apf.cpp
  orca.cpp
  baselines_config.cpp
)
add_library(mact::baselines ALIAS mact_baselines)
target_include_directories(mact_baselines PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_baselines PUBLIC mact::sim mact::nn mact::util PRIVATE mact_warnings)
