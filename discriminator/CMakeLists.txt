# discriminator/: energy model f_phi(s, a) -> (s', r, d) and the beta solver.
# Plain libraries (no DDS), used in-process by the trainer and by the
# discriminator service. Uses only header-only types from learner/
# (TransitionBatch, SymmetricBetaSampler), so it does not link mact::learner
# and the learner may link it without a cycle.
add_library(mact_discriminator
  energy_model.cpp
  beta_solver.cpp
)
add_library(mact::discriminator ALIAS mact_discriminator)
target_include_directories(mact_discriminator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_discriminator PUBLIC mact::nn mact::util Eigen3::Eigen
  PRIVATE mact_warnings)
