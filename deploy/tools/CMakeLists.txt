# deploy/tools: mact_launch, the local-cluster launcher (learner, discriminator
# and actors as supervised child processes). No DDS; see docs/CLUSTER.md.
add_library(mact_cluster
  cluster_config.cpp
  cluster_launcher.cpp
)
add_library(mact::cluster ALIAS mact_cluster)
target_include_directories(mact_cluster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_cluster PUBLIC mact::process mact::util spdlog::spdlog
  PRIVATE mact_warnings)

add_executable(mact_launch launch_main.cpp)
target_link_libraries(mact_launch PRIVATE mact::cluster CLI11::CLI11 mact_warnings)
