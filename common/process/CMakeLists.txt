# mact::process: starting, stopping and supervising real child processes
# (POSIX fork/exec, no DDS). Used by deploy/tools/mact_launch and by
# integration tests that start real processes.
add_library(mact_process
  child_process.cpp
  supervisor.cpp
)
add_library(mact::process ALIAS mact_process)
target_include_directories(mact_process PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_process PRIVATE mact_warnings)
