#pragma once
/// The lab emulator's config reader for experiment_configs_test.cpp, behind a
/// plain function in its own file: gateway/emulator/lab_emulator.h (through
/// mocap_sampler.h) and gateway/gateway_config.h each define a different
/// mact::gateway::MocapConfig, so no file can include both.

#include <string>

namespace mact::learner::testing {

/// Reads `path` with gateway::load_lab_emulator_config (throws what it throws).
void read_lab_emulator_config(const std::string& path);

}  // namespace mact::learner::testing
