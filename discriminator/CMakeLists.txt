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

# The discriminator process: DiscriminatorCore + its own buffer + DDS.
add_library(mact_discriminator_service discriminator_service.cpp)
add_library(mact::discriminator_service ALIAS mact_discriminator_service)
target_link_libraries(mact_discriminator_service PUBLIC mact::discriminator mact::dds_messages mact::sim
  spdlog::spdlog PRIVATE mact_warnings)
add_executable(mact_discriminator_process discriminator_main.cpp)
set_target_properties(mact_discriminator_process PROPERTIES OUTPUT_NAME mact_discriminator)
target_link_libraries(mact_discriminator_process PRIVATE mact::discriminator_service CLI11::CLI11 mact_warnings)
