# common/energy: the energy model f_phi(s, a) -> (s', r, d), the beta solver
# and the discriminator step that drives both. The discriminator process runs
# them over DDS; the in-process trainer and the learner (whose checkpoint holds
# the energy model) use them too. No DDS.
add_library(mact_energy
  energy_model.cpp
  beta_solver.cpp
  discriminator_core.cpp
)
add_library(mact::energy ALIAS mact_energy)
target_include_directories(mact_energy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_energy PUBLIC mact::nn mact::util mact::replay Eigen3::Eigen
  PRIVATE mact_warnings)
