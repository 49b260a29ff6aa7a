# actor: mact_simulate (go-to-goal controller in the arena simulator); the
# actor process itself is added by its issue.
add_executable(mact_simulate simulate_main.cpp)
target_link_libraries(mact_simulate PRIVATE mact::sim CLI11::CLI11 mact_warnings)
