#pragma once
// The integration tests' fixture: named child processes with a log each in a
// scratch folder of the test's own, stopped (SIGKILL at the latest) when the
// test ends, also when an assertion fails; the DDS profiles loaded once.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/dds/profiles.h"
#include "common/process/child_process.h"
#include "tests/common/process/process_test_util.h"

namespace mact::testing {

class ProcessFixture : public ::testing::Test {
 protected:
  explicit ProcessFixture(const std::string& scratch_prefix) : dir_(scratch_prefix) {}
  static void SetUpTestSuite() { common::dds::load_profiles(common::dds::default_profiles_path()); }

  std::string log_path(const std::string& name) const { return dir_.file(name + ".log"); }
  std::string log(const std::string& name) const { return process::testing::read_file(log_path(name)); }

  /// Starts `argv` as child `name` (a running child of that name is stopped first).
  process::ChildProcess& start(const std::string& name, std::vector<std::string> argv) {
    process::ProcessSpec spec;
    spec.name = name;
    spec.argv = std::move(argv);
    spec.log_path = log_path(name);
    children_.erase(name);
    return children_.emplace(name, process::ChildProcess::start(spec)).first->second;
  }
  process::ChildProcess& child(const std::string& name) { return children_.at(name); }

  process::testing::ScratchDir dir_;
  std::map<std::string, process::ChildProcess> children_;  // destroyed (stopped) before dir_
};

}  // namespace mact::testing
