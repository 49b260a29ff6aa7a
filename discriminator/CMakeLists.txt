# discriminator/: energy model f_phi(s, a) -> (s', r, d) and the beta solver.
# Plain libraries (no DDS), used in-process by the trainer and by the
# discriminator service. Shares the batch, buffer and Beta sampler with the
# learner through common/replay; never links mact::learner.
add_library(mact_discriminator
  energy_model.cpp
  beta_solver.cpp
  discriminator_core.cpp
)
add_library(mact::discriminator ALIAS mact_discriminator)
target_include_directories(mact_discriminator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_discriminator PUBLIC mact::nn mact::util mact::replay Eigen3::Eigen
  PRIVATE mact_warnings)
