# discriminator/: the discriminator process. Its parts (energy model, beta
# solver, the discriminator step) are shared with the learner and the
# in-process trainer and live in common/energy; never links mact::learner.
# The discriminator process: DiscriminatorCore + its own buffer + DDS.
add_library(mact_discriminator_service discriminator_service.cpp)
add_library(mact::discriminator_service ALIAS mact_discriminator_service)
target_link_libraries(mact_discriminator_service PUBLIC mact::energy mact::dds_messages mact::sim
  spdlog::spdlog PRIVATE mact_warnings)
add_executable(mact_discriminator_process discriminator_main.cpp)
set_target_properties(mact_discriminator_process PROPERTIES OUTPUT_NAME mact_discriminator)
target_link_libraries(mact_discriminator_process PRIVATE mact::discriminator_service CLI11::CLI11 mact_warnings)
