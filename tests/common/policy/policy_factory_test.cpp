#include "common/policy/policy_factory.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "common/nn/gaussian_policy.h"
#include "common/sim/observation.h"
#include "common/util/config_error.h"
#include "common/util/rng.h"
#include "tests/common/process/process_test_util.h"

namespace mact::common {
namespace {

using process::testing::ScratchDir;

// The ConfigError message of make_policy(spec), or "" when it built.
std::string make_error(const PolicySpec& spec, const ScenarioConfig& scenario) {
  try {
    (void)make_policy(spec, scenario, BaselinesConfig{});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(PolicySpecTest, ParsesClassicalAndLearnedNames) {
  for (const std::string name : {"apf", "orca", "go_to_goal"}) {
    const PolicySpec spec = parse_policy_spec(name);
    EXPECT_EQ(spec.name, name);
    EXPECT_TRUE(spec.file.empty());
    EXPECT_TRUE(is_classical_policy(name));
  }
  const PolicySpec learned = parse_policy_spec("mact=runs/a=b/policy.bin");
  EXPECT_EQ(learned.name, "mact");
  EXPECT_EQ(learned.file, "runs/a=b/policy.bin");  // split at the first '='
  EXPECT_FALSE(is_classical_policy("mact"));
}

TEST(PolicySpecTest, RefusesBadText) {
  for (const std::string text : {"", "=policy.bin", "apf=policy.bin", "sac", "sac="}) {
    try {
      parse_policy_spec(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + text + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(PolicyFactoryTest, BuildsTheClassicalControllers) {
  const ScenarioConfig scenario;
  for (const std::string name : {"apf", "orca", "go_to_goal"}) {
    const std::unique_ptr<Policy> policy = make_policy({name, ""}, scenario, BaselinesConfig{});
    ASSERT_NE(policy, nullptr);
    EXPECT_EQ(policy->name(), name);
    EXPECT_EQ(policy->obs_spec_hash(), 0U);
  }
  EXPECT_NE(make_error({"sac", ""}, scenario).find("needs a file"), std::string::npos);
}

class LearnedPolicyFactoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Rng rng(5);
    network_ = GaussianPolicy(spec_.dim(), 2, {16, 16}, spec_.hash(), rng);
    network_.save(path_);
  }
  const ScenarioConfig scenario_;
  const ObservationSpec spec_ = make_observation_spec(scenario_);
  ScratchDir dir_{"mact_policy_factory_test"};
  const std::string path_ = dir_.file("policy.bin");
  GaussianPolicy network_;
};

TEST_F(LearnedPolicyFactoryTest, LoadsTheFileAndActsWithTheMeanAction) {
  std::unique_ptr<Policy> policy = make_policy({"mact", path_}, scenario_, BaselinesConfig{});
  EXPECT_EQ(policy->name(), "mact");
  EXPECT_EQ(policy->obs_spec_hash(), spec_.hash());
  Rng rng(9);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  RowMatrix obs(4, spec_.dim());
  for (int i = 0; i < obs.rows(); ++i) {
    for (int j = 0; j < obs.cols(); ++j) obs(i, j) = uniform(rng);
  }
  RowMatrix actions, expected;
  policy->act(obs, actions);
  network_.act_deterministic(obs, expected);
  ASSERT_EQ(actions.rows(), 4);
  ASSERT_EQ(actions.cols(), 2);
  EXPECT_EQ(actions, expected);  // the same network, bit for bit
}

TEST_F(LearnedPolicyFactoryTest, RefusesMissingCorruptTruncatedAndMismatchedFiles) {
  const std::string missing = dir_.file("missing.bin");
  EXPECT_NE(make_error({"mact", missing}, scenario_).find(missing), std::string::npos);

  const std::vector<char> bytes = read_bytes(path_);
  ASSERT_GT(bytes.size(), 100U);
  std::vector<char> corrupt = bytes;
  corrupt[bytes.size() / 2] = static_cast<char>(corrupt[bytes.size() / 2] ^ 0x5a);
  const std::string corrupt_path = dir_.file("corrupt.bin");
  write_bytes(corrupt_path, corrupt);
  EXPECT_NE(make_error({"mact", corrupt_path}, scenario_).find(corrupt_path), std::string::npos);

  const std::string truncated_path = dir_.file("truncated.bin");
  write_bytes(truncated_path, std::vector<char>(bytes.begin(), bytes.begin() + 40));
  EXPECT_NE(make_error({"mact", truncated_path}, scenario_).find(truncated_path), std::string::npos);

  // The same file read for a scenario with another observation spec.
  ScenarioConfig other = scenario_;
  other.observation.max_neighbours += 1;
  ASSERT_NE(make_observation_spec(other).hash(), spec_.hash());
  EXPECT_NE(make_error({"mact", path_}, other).find(path_), std::string::npos);

  // The right hash on a network of the wrong size is refused too.
  Rng rng(6);
  const std::string wrong_size = dir_.file("wrong_size.bin");
  GaussianPolicy(spec_.dim(), 3, {8}, spec_.hash(), rng).save(wrong_size);
  const std::string error = make_error({"mact", wrong_size}, scenario_);
  EXPECT_NE(error.find(wrong_size), std::string::npos) << error;
  EXPECT_NE(error.find("-> 3"), std::string::npos) << error;
}

// Every shipped policy file (docs/results) carries the hash of the paper's
// observation: a new observation field must leave that hash alone while off,
// and a spec with it on must refuse those files.
TEST(PolicyFactoryTest, ShippedPoliciesLoadAndTheRadiusFeatureRefusesThem) {
  const ScenarioConfig scenario = load_scenario_config("deploy/configs/scenario_10.yaml");
  const std::string file = "docs/results/final/10_mact_s1/policy.bin";
  EXPECT_EQ(make_error({"mact", file}, scenario), "");
  ScenarioConfig with_radius = scenario;
  with_radius.observation.obstacle_radius = true;
  EXPECT_NE(make_error({"mact", file}, with_radius).find(file), std::string::npos);
}

}  // namespace
}  // namespace mact::common
