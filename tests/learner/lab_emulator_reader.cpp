#include "tests/learner/lab_emulator_reader.h"

#include "gateway/emulator/lab_emulator.h"

namespace mact::learner::testing {

void read_lab_emulator_config(const std::string& path) { gateway::load_lab_emulator_config(path); }

}  // namespace mact::learner::testing
