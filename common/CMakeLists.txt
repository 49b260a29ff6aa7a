# common/: what two or more processes share. One library per part, so each
# can be built and tested alone; mact::common bundles them.
add_library(mact_util
  util/config_error.cpp
  util/yaml_fields.cpp
  util/sha256.cpp
)
add_library(mact::util ALIAS mact_util)
target_include_directories(mact_util PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_util PUBLIC yaml-cpp spdlog::spdlog PRIVATE mact_warnings)

add_subdirectory(sim)
add_subdirectory(nn)
add_subdirectory(dds)
add_subdirectory(baselines)
add_subdirectory(policy)
add_subdirectory(process)
add_subdirectory(replay)
add_subdirectory(rollout)
add_subdirectory(energy)

add_library(mact_common INTERFACE)
add_library(mact::common ALIAS mact_common)
target_link_libraries(mact_common INTERFACE mact::util mact::sim mact::nn mact::dds mact::baselines
  mact::policy_factory mact::process mact::replay mact::rollout mact::energy)
