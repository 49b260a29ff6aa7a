#pragma once
/// The baselines' parameter file (deploy/configs/baselines.yaml): one `apf`
/// and one `orca` mapping, read strictly (unknown keys are errors).

#include <string>

#include "common/baselines/apf.h"
#include "common/baselines/orca.h"

namespace mact::common {

struct BaselinesConfig {
  ApfConfig apf;
  OrcaConfig orca;
};

/// Reads and validates the file; missing keys keep the defaults. Throws
/// ConfigError naming the file and field.
BaselinesConfig load_baselines_config(const std::string& path);

}  // namespace mact::common
