// The `service:` block (common/dds/service_config.h): defaults, a key read,
// out-of-range values and unknown keys refused with the key's name.
#include "common/dds/service_config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "common/util/config_error.h"

namespace mact::common::dds {
namespace {

ServiceConfig read(const std::string& text) {
  FieldReader root(YAML::Load(text), "t.yaml");
  return read_service_config(root);
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ServiceConfigTest, StagingHighWaterDefaultsTo256AndIsReadAndChecked) {
  EXPECT_EQ(read("{}").staging_high_water, 256);
  EXPECT_EQ(read("service: {staging_high_water: 32}").staging_high_water, 32);
  EXPECT_NE(error_of("service: {staging_high_water: 0}").find("staging_high_water"), std::string::npos);
  EXPECT_NE(error_of("service: {staging_high_water: many}").find("staging_high_water"), std::string::npos);
  EXPECT_NE(error_of("service: {staging_high_watr: 32}").find("staging_high_watr"), std::string::npos);
}

TEST(ServiceConfigTest, UpdateThreadsAndHelperCpusAreReadAndChecked) {
  EXPECT_EQ(read("{}").update_threads, 0);
  EXPECT_TRUE(read("{}").update_helper_cpus.empty());
  const ServiceConfig two = read("service: {update_threads: 2, update_helper_cpus: [0, 2]}");
  EXPECT_EQ(two.update_threads, 2);
  EXPECT_EQ(two.update_helper_cpus, (std::vector<int>{0, 2}));
  EXPECT_NE(error_of("service: {update_threads: 3}").find("service.update_threads = 3"), std::string::npos);
  EXPECT_NE(error_of("service: {update_helper_cpus: [1, 1]}").find("each CPU once"), std::string::npos);
  EXPECT_NE(error_of("service: {update_helper_cpus: [-1]}").find("update_helper_cpus"), std::string::npos);
  // One thread: the helper's CPUs (the launcher's --helper-cpus) are unused, not an error.
  EXPECT_EQ(read("service: {update_threads: 1, update_helper_cpus: [0]}").update_threads, 1);
}

TEST(ServiceConfigTest, ThePaceIsOffByDefaultAndIsReadAndChecked) {
  EXPECT_EQ(read("{}").env_steps_per_policy, 0.0);
  EXPECT_DOUBLE_EQ(read("{}").pace_stall, 0.05);
  const ServiceConfig paced = read("service: {env_steps_per_policy: 5.5, pace_stall: 0.2}");
  EXPECT_DOUBLE_EQ(paced.env_steps_per_policy, 5.5);
  EXPECT_DOUBLE_EQ(paced.pace_stall, 0.2);
  EXPECT_NE(error_of("service: {env_steps_per_policy: -1}").find("service.env_steps_per_policy = -1"),
            std::string::npos);
  EXPECT_NE(error_of("service: {env_steps_per_policy: .nan}").find("env_steps_per_policy"), std::string::npos);
  EXPECT_NE(error_of("service: {pace_stall: 0}").find("service.pace_stall = 0"), std::string::npos);
}

TEST(ServiceConfigTest, TheUpdateCountSamplesAreOffByDefaultAndAreReadAndChecked) {
  EXPECT_EQ(read("{}").update_count_period, 0.0);
  EXPECT_DOUBLE_EQ(read("service: {update_count_period: 0.01}").update_count_period, 0.01);
  EXPECT_NE(error_of("service: {update_count_period: -0.5}").find("service.update_count_period = -0.5"),
            std::string::npos);
  EXPECT_NE(error_of("service: {update_count_period: .nan}").find("update_count_period"), std::string::npos);
}

TEST(ServiceConfigTest, EvaluationsRunBesideTheUpdatesAtIdlePriorityByDefault) {
  EXPECT_EQ(read("{}").background_evaluation, BackgroundEvaluation::kIdle);
  EXPECT_EQ(read("service: {background_evaluation: normal}").background_evaluation, BackgroundEvaluation::kNormal);
  EXPECT_EQ(read("service: {background_evaluation: off}").background_evaluation, BackgroundEvaluation::kOff);
  EXPECT_EQ(read("service: {background_evaluation: idle}").background_evaluation, BackgroundEvaluation::kIdle);
  const std::string error = error_of("service: {background_evaluation: later}");
  EXPECT_NE(error.find("service.background_evaluation = 'later'"), std::string::npos) << error;
  EXPECT_NE(error.find("'idle', 'normal' or 'off'"), std::string::npos) << error;
}

}  // namespace
}  // namespace mact::common::dds
