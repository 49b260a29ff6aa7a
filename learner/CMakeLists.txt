# learner/: SAC update, continuous-transition buffer and mixup.
# Each engineer edits only their own source lines.
add_library(mact_learner
  # SAC update
  sac.cpp
  # continuous-transition buffer + mixup
  continuous_buffer.cpp
  mixup.cpp
)
add_library(mact::learner ALIAS mact_learner)
target_include_directories(mact_learner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_learner PUBLIC Eigen3::Eigen mact::util mact::nn PRIVATE mact_warnings)
