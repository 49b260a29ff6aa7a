# deploy/tools: mact_launch, the local-cluster launcher (learner, discriminator
# and actors as supervised child processes; its progress line reads the stats
# topics through mact::monitor), and mact_monitor. See docs/CLUSTER.md.
add_library(mact_cluster
  cluster_config.cpp
  cluster_launcher.cpp
  # a staged training config: one cluster per stage (learner/training_stages.h)
  cluster_stages.cpp
)
add_library(mact::cluster ALIAS mact_cluster)
target_include_directories(mact_cluster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_cluster PUBLIC mact::process mact::util mact::local_trainer spdlog::spdlog
  PRIVATE mact_warnings)

add_executable(mact_launch launch_main.cpp)
target_link_libraries(mact_launch PRIVATE mact::cluster CLI11::CLI11 mact_warnings)

# The monitor: the cluster as the DDS domain shows it (stats and episodes).
add_library(mact_monitor monitor.cpp)
add_library(mact::monitor ALIAS mact_monitor)
target_include_directories(mact_monitor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_monitor PUBLIC mact::dds mact::idl mact::util PRIVATE mact_warnings)
add_executable(mact_monitor_tool monitor_main.cpp)
set_target_properties(mact_monitor_tool PROPERTIES OUTPUT_NAME mact_monitor)
target_link_libraries(mact_monitor_tool PRIVATE mact::monitor CLI11::CLI11 mact_warnings)
target_link_libraries(mact_launch PRIVATE mact::monitor)
