# common/replay: what the learner and the discriminator both use - the
# transition chunk (the core form of mact/transitions), the training batch,
# the continuous-transition buffer, mixup and the Beta(beta, beta) sampler.
add_library(mact_replay
  continuous_buffer.cpp
  mixup.cpp
)
add_library(mact::replay ALIAS mact_replay)
target_include_directories(mact_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_replay PUBLIC Eigen3::Eigen mact::util mact::nn PRIVATE mact_warnings)
