# mact::policy_factory: "NAME[=FILE]" to a Policy (apf, orca, go_to_goal or a
# GaussianPolicy file), shared by mact_evaluate and the gateway.
add_library(mact_policy_factory policy_factory.cpp)
add_library(mact::policy_factory ALIAS mact_policy_factory)
target_include_directories(mact_policy_factory PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_policy_factory PUBLIC mact::baselines mact::sim mact::nn mact::util
  PRIVATE mact_warnings)
