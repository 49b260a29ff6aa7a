#include "deploy/tools/cluster_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/util/config_error.h"
#include "tests/common/process/process_test_util.h"

namespace mact::launch {
namespace {

using process::testing::ScratchDir;
using Args = std::vector<std::string>;

const std::string kFakeConfigs = std::string(MACT_SOURCE_DIR) + "/tests/deploy/fake_configs";

// The value after `flag` in a child's argv, "(none)" when the flag (or its value) is missing.
std::string flag_value(const ChildPlan& plan, const std::string& flag) {
  const std::vector<std::string>& argv = plan.spec.argv;
  const auto it = std::find(argv.begin(), argv.end(), flag);
  return it == argv.end() || it + 1 == argv.end() ? std::string("(none)") : *(it + 1);
}

// A shipped cluster config: its paths are relative to the repository root, where mact_launch runs.
ClusterConfig load_shipped(const std::string& path) {
  std::filesystem::current_path(MACT_SOURCE_DIR);
  return load_cluster_config(path);
}

// No child runs under SCHED_IDLE but the discriminator, and it only when `discriminator_idle`.
void expect_idle_roles(const std::vector<ChildPlan>& plans, bool discriminator_idle) {
  for (const ChildPlan& p : plans) {
    EXPECT_EQ(p.spec.idle_priority, discriminator_idle && p.spec.name == "discriminator") << p.spec.name;
  }
}

// Every role (learner, discriminator, actors) of `config` reads `training_config`.
void expect_every_role_reads(const ClusterConfig& config, const std::string& training_config) {
  for (const RoleConfig* role : {&config.learner, &config.discriminator, &config.actor}) {
    EXPECT_EQ(role->config, training_config);
  }
}

class ClusterConfigTest : public ::testing::Test {
 protected:
  std::string write(const std::string& yaml) {
    const std::string path = dir_.file("cluster.yaml");
    std::ofstream(path) << yaml;
    return path;
  }
  std::string roles() const {
    return "learner: {config: " + kFakeConfigs + "/learner.yaml}\n" +
           "discriminator: {config: " + kFakeConfigs + "/discriminator.yaml}\n" +
           "actors: {count: 2, config: " + kFakeConfigs + "/actor.yaml}\n";
  }
  // The ConfigError message of loading `yaml`, "" if it loads.
  std::string error_of(const std::string& yaml) {
    try {
      load_cluster_config(write(yaml));
    } catch (const common::ConfigError& e) {
      return e.what();
    }
    return "";
  }

  ScratchDir dir_{"mact_cluster_config_test"};
};

TEST_F(ClusterConfigTest, BuildsTheChildrensArgv) {
  const ClusterConfig config =
      load_cluster_config(write("bin_dir: build\noutput_dir: runs/c10\ndomain: 7\n" + roles()));
  const std::vector<ChildPlan> plans = plan_children(config);
  ASSERT_EQ(plans.size(), 4u);
  EXPECT_EQ(plans[0].spec.name, "learner");
  EXPECT_EQ(plans[0].spec.argv, (Args{"build/learner/mact_learner", "-c",
                                      kFakeConfigs + "/learner.yaml", "--domain", "7", "-o",
                                      "runs/c10"}));
  EXPECT_EQ(plans[0].spec.log_path, "runs/c10/logs/learner.log");
  EXPECT_EQ(plans[1].spec.name, "discriminator");
  EXPECT_EQ(plans[1].spec.argv, (Args{"build/discriminator/mact_discriminator", "-c",
                                      kFakeConfigs + "/discriminator.yaml", "--domain", "7"}));
  for (int k = 1; k <= 2; ++k) {
    const ChildPlan& actor = plans[static_cast<std::size_t>(k + 1)];
    EXPECT_EQ(actor.spec.name, "actor_" + std::to_string(k));
    EXPECT_EQ(actor.spec.argv, (Args{"build/actor/mact_actor", "-c", kFakeConfigs + "/actor.yaml",
                                     "--domain", "7", "--actor-id", std::to_string(k)}));
    EXPECT_EQ(actor.spec.log_path, "runs/c10/logs/actor_" + std::to_string(k) + ".log");
  }
  // Actors stop first, the learner last and with the longest grace.
  EXPECT_EQ(plans[2].options.stop_order, 0);
  EXPECT_EQ(plans[1].options.stop_order, 1);
  EXPECT_EQ(plans[0].options.stop_order, 2);
  EXPECT_EQ(plans[0].options.stop_grace.count(), 30000);
  EXPECT_EQ(plans[2].options.stop_grace.count(), 5000);
  // Defaults: restart on failure, 3 times, from 1 s.
  EXPECT_EQ(plans[2].options.restart.policy, process::RestartPolicy::kOnFailure);
  EXPECT_EQ(plans[2].options.restart.max_restarts, 3);
  EXPECT_EQ(plans[2].options.restart.backoff.count(), 1000);
}

TEST_F(ClusterConfigTest, FlagsProgramsAndExtraArgsAreOverridable) {
  const ClusterConfig config = load_cluster_config(write(
      "bin_dir: /opt/mact\ndomain: 3\n"
      "learner: {config: " + kFakeConfigs + "/learner.yaml, program: bin/learner, "
      "extra_args: [--seed, '5'], stop_grace_seconds: 60}\n"
      "discriminator: {enabled: false}\n"
      "actors: {count: 1, config: " + kFakeConfigs + "/actor.yaml, program: /usr/bin/actor}\n"
      "restart: {policy: never, max_restarts: 0, backoff_seconds: 0.5, max_backoff_seconds: 2}\n"
      "terminate_grace_seconds: 1\n"
      "flags: {config: --config, output_dir: '', actor_id: --id}\n"));
  const std::vector<ChildPlan> plans = plan_children(config);
  ASSERT_EQ(plans.size(), 2u) << "the discriminator is disabled";
  EXPECT_EQ(plans[0].spec.argv, (Args{"/opt/mact/bin/learner", "--config",
                                      kFakeConfigs + "/learner.yaml", "--domain", "3", "--seed",
                                      "5"}))
      << "an empty flag leaves the option out";
  EXPECT_EQ(plans[0].options.stop_grace.count(), 60000);
  EXPECT_EQ(plans[1].spec.argv, (Args{"/usr/bin/actor", "--config", kFakeConfigs + "/actor.yaml",
                                      "--domain", "3", "--id", "1"}));
  EXPECT_EQ(plans[1].options.restart.policy, process::RestartPolicy::kNever);
  EXPECT_EQ(plans[1].options.restart.backoff.count(), 500);
  EXPECT_EQ(plans[1].options.restart.max_backoff.count(), 2000);
  EXPECT_EQ(plans[1].options.terminate_grace.count(), 1000);
}

TEST_F(ClusterConfigTest, ASeedReachesEveryChild) {
  ClusterConfig config = load_cluster_config(write("bin_dir: b\noutput_dir: o\ndomain: 7\nseed: 3\n" + roles()));
  EXPECT_EQ(config.seed, 3);
  std::vector<ChildPlan> plans = plan_children(config);
  ASSERT_EQ(plans.size(), 4u);
  EXPECT_EQ(plans[0].spec.argv,
            (Args{"b/learner/mact_learner", "-c", kFakeConfigs + "/learner.yaml", "--domain", "7", "--seed", "3",
                  "-o", "o"}));
  EXPECT_EQ(plans[1].spec.argv, (Args{"b/discriminator/mact_discriminator", "-c",
                                      kFakeConfigs + "/discriminator.yaml", "--domain", "7", "--seed", "3"}));
  EXPECT_EQ(plans[3].spec.argv, (Args{"b/actor/mact_actor", "-c", kFakeConfigs + "/actor.yaml", "--domain", "7",
                                      "--seed", "3", "--actor-id", "2"}));
  // mact_launch --seed sets the field after loading; -1 (the default) gives none.
  config.seed = -1;
  plans = plan_children(config);
  for (const ChildPlan& plan : plans) {
    EXPECT_EQ(std::count(plan.spec.argv.begin(), plan.spec.argv.end(), "--seed"), 0) << plan.spec.name;
  }
  EXPECT_NE(error_of(roles() + "seed: -2\n").find("cluster.yaml.seed = -2"), std::string::npos);
}

TEST_F(ClusterConfigTest, UnknownKeyNamesFileAndKey) {
  const std::string message = error_of(roles() + "restart: {polcy: never}\n");
  EXPECT_NE(message.find(dir_.file("cluster.yaml") + ".restart"), std::string::npos) << message;
  EXPECT_NE(message.find("polcy"), std::string::npos) << message;
}

TEST_F(ClusterConfigTest, BadValuesNameTheField) {
  std::string message = error_of(roles() + "domain: 300\n");
  EXPECT_NE(message.find("cluster.yaml.domain = 300"), std::string::npos) << message;
  message = error_of(roles() + "restart: {policy: always}\n");
  EXPECT_NE(message.find("cluster.yaml.restart.policy = 'always'"), std::string::npos) << message;
  message = error_of(roles() + "restart: {max_restarts: -1}\n");
  EXPECT_NE(message.find("restart.max_restarts = -1"), std::string::npos) << message;
  message = error_of(roles() + "domain: zero\n");
  EXPECT_NE(message.find("cluster.yaml.domain = 'zero'"), std::string::npos) << message;
  message = error_of("learner: {config: no/such/learner.yaml}\nactors: {count: 0}\n"
                     "discriminator: {enabled: false}\n");
  EXPECT_NE(message.find("cluster.yaml.learner.config = 'no/such/learner.yaml': no such file"),
            std::string::npos)
      << message;
  message = error_of("actors: {count: 1}\ndiscriminator: {enabled: false}\n"
                     "learner: {config: " + kFakeConfigs + "/learner.yaml}\n");
  EXPECT_NE(message.find("cluster.yaml.actors.config: required"), std::string::npos) << message;
  EXPECT_EQ(error_of(roles()), "") << "the base config is valid";
}

// cpus: per role, handed to every process of the role; bad sets name the field.
TEST_F(ClusterConfigTest, CpusReachTheirRolesProcesses) {
  const ClusterConfig config = load_cluster_config(write(
      "learner: {config: " + kFakeConfigs + "/learner.yaml, cpus: [0]}\n" +
      "discriminator: {config: " + kFakeConfigs + "/discriminator.yaml, cpus: [1]}\n" +
      "actors: {count: 2, config: " + kFakeConfigs + "/actor.yaml, cpus: [1, 3]}\n"));
  const std::vector<ChildPlan> plans = plan_children(config);
  ASSERT_EQ(plans.size(), 4u);
  EXPECT_EQ(plans[0].spec.cpus, std::vector<int>{0});
  EXPECT_EQ(plans[1].spec.cpus, std::vector<int>{1});
  EXPECT_EQ(plans[2].spec.cpus, (std::vector<int>{1, 3}));
  EXPECT_EQ(plans[3].spec.cpus, (std::vector<int>{1, 3}));
  EXPECT_TRUE(plan_children(load_cluster_config(write(roles())))[0].spec.cpus.empty()) << "default: not pinned";
  std::string message = error_of("learner: {config: " + kFakeConfigs + "/learner.yaml, cpus: [-1]}\n" +
                                 "discriminator: {enabled: false}\nactors: {count: 0}\n");
  EXPECT_NE(message.find("cluster.yaml.learner.cpus = -1"), std::string::npos) << message;
  message = error_of("learner: {config: " + kFakeConfigs + "/learner.yaml}\ndiscriminator: {enabled: false}\n" +
                     "actors: {count: 1, config: " + kFakeConfigs + "/actor.yaml, cpus: [1, 1]}\n");
  EXPECT_NE(message.find("cluster.yaml.actors.cpus = 1"), std::string::npos) << message;
  EXPECT_NE(message.find("each CPU once"), std::string::npos) << message;
}

// pin_learner: the learner alone on the last CPU, the rest for the others
// and for the learner's update helper thread (--helper-cpus); a role's own
// cpus win; one CPU: nothing pinned.
TEST_F(ClusterConfigTest, PinLearnerGivesTheLearnerACpuOfItsOwn) {
  ClusterConfig config = load_cluster_config(write(roles() + "pin_learner: true\n"));
  auto helper_cpus = [](const ChildPlan& plan) { return flag_value(plan, "--helper-cpus"); };
  std::vector<ChildPlan> plans = plan_children(config, {0, 1, 2, 3});
  ASSERT_EQ(plans.size(), 4u);
  EXPECT_EQ(plans[0].spec.cpus, std::vector<int>{3});
  EXPECT_EQ(helper_cpus(plans[0]), "0,1,2");
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_EQ(plans[k].spec.cpus, (std::vector<int>{0, 1, 2})) << k;
    EXPECT_EQ(helper_cpus(plans[k]), "(none)") << k;
  }
  plans = plan_children(config, {5});
  for (const ChildPlan& p : plans) EXPECT_TRUE(p.spec.cpus.empty()) << p.spec.name;
  EXPECT_EQ(helper_cpus(plans[0]), "(none)");
  ClusterConfig own = config;
  own.learner.cpus = {2};
  EXPECT_EQ(helper_cpus(plan_children(own, {0, 1, 2, 3})[0]), "(none)") << "the learner's own cpus: no helper set";
  config.actor.cpus = {7};
  plans = plan_children(config, {0, 1});
  EXPECT_EQ(plans[0].spec.cpus, std::vector<int>{1});
  EXPECT_EQ(plans[1].spec.cpus, std::vector<int>{0});
  EXPECT_EQ(plans[2].spec.cpus, std::vector<int>{7});
  config.pin_learner = false;
  EXPECT_TRUE(plan_children(config, {0, 1})[0].spec.cpus.empty());
  EXPECT_EQ(helper_cpus(plan_children(config, {0, 1})[0]), "(none)");
  EXPECT_FALSE(allowed_cpus().empty()) << "this process runs somewhere";
}

TEST_F(ClusterConfigTest, IdlePriorityIsPerRole) {
  const ClusterConfig config = load_cluster_config(write(
      "learner: {config: " + kFakeConfigs + "/learner.yaml}\n"
      "discriminator: {config: " + kFakeConfigs + "/discriminator.yaml, idle_priority: true}\n"
      "actors: {count: 1, config: " + kFakeConfigs + "/actor.yaml}\n"));
  const std::vector<ChildPlan> plans = plan_children(config, {0, 1});
  ASSERT_EQ(plans.size(), 3u);
  EXPECT_FALSE(plans[0].spec.idle_priority);
  EXPECT_TRUE(plans[1].spec.idle_priority);
  EXPECT_FALSE(plans[2].spec.idle_priority);
  const std::string message = error_of("learner: {config: " + kFakeConfigs + "/learner.yaml, idle_priority: maybe}\n"
                                       "discriminator: {enabled: false}\nactors: {count: 0}\n");
  EXPECT_NE(message.find("idle_priority"), std::string::npos) << message;
}

TEST_F(ClusterConfigTest, NoActorsNeedNoActorConfig) {
  const ClusterConfig config = load_cluster_config(write(
      "learner: {config: " + kFakeConfigs + "/learner.yaml}\n"
      "discriminator: {enabled: false}\nactors: {count: 0}\n"));
  EXPECT_EQ(plan_children(config).size(), 1u);
}

TEST(ShippedClusterConfigTest, Cluster10Loads) {
  const ClusterConfig config = load_shipped("deploy/configs/cluster_10.yaml");
  const std::vector<ChildPlan> plans = plan_children(config);
  ASSERT_EQ(plans.size(), 4u);
  EXPECT_EQ(plans[0].spec.argv[0], "build/learner/mact_learner");
  EXPECT_EQ(plans[3].spec.log_path, "runs/cluster_10/logs/actor_2.log");
  // Every process reads the cluster's recipe (docs/RESULTS.md section 27).
  expect_every_role_reads(config, "deploy/configs/train_10_cluster.yaml");
  // The learner's update on the threads the machine gives it (service.update_threads 0: two on
  // two cores); the discriminator under SCHED_IDLE, so that it does not delay the update's helper
  // (docs/RESULTS.md sections 26 and 38).
  EXPECT_TRUE(config.pin_learner);
  EXPECT_EQ(flag_value(plans[0], "--update-threads"), "(none)");
  expect_idle_roles(plans, true);
}

// The cluster as shipped from section 32 to 38: actors clocked by the learner, the discriminator
// at normal priority (under SCHED_IDLE it fell ~2,000 steps behind the clocked learner).
TEST(ShippedClusterConfigTest, ClockedOverlayChangesTheHandOverAndTheDiscriminatorsPriority) {
  const ClusterConfig config = load_shipped("deploy/configs/experiments/cluster_10_clocked.yaml");
  const std::vector<ChildPlan> plans = plan_children(config);
  ASSERT_EQ(plans.size(), 4u);
  expect_every_role_reads(config, "deploy/configs/experiments/train_10_cluster_clocked.yaml");
  EXPECT_EQ(plans[3].spec.log_path, "runs/experiments/cluster_10_clocked/logs/actor_2.log");
  EXPECT_TRUE(config.pin_learner);
  expect_idle_roles(plans, false);
}

// One actor of 4 arenas on the clocked cluster (RESULTS 35, 36): its own recipe, the clocked
// cluster's priorities.
TEST(ShippedClusterConfigTest, OneActorOverlayIsTheClockedClusterWithOneActorOfFourArenas) {
  const ClusterConfig config = load_shipped("deploy/configs/experiments/cluster_10_one_actor.yaml");
  const std::vector<ChildPlan> plans = plan_children(config);
  ASSERT_EQ(plans.size(), 3u);
  expect_every_role_reads(config, "deploy/configs/experiments/train_10_cluster_one_actor.yaml");
  EXPECT_EQ(flag_value(plans[2], "--arenas"), "4");
  expect_idle_roles(plans, false);
}

TEST(ShippedClusterConfigTest, OneUpdateThreadOverlayChangesOnlyTheTiming) {
  const ClusterConfig config = load_shipped("deploy/configs/experiments/cluster_10_one_update_thread.yaml");
  const std::vector<ChildPlan> plans = plan_children(config);
  ASSERT_EQ(plans.size(), 4u);
  EXPECT_EQ(config.learner.config, "deploy/configs/train_10_cluster.yaml");
  EXPECT_EQ(flag_value(plans[0], "--update-threads"), "1");
  expect_idle_roles(plans, true);
}

// The cluster's recipe of RESULTS sections 22-26, kept as an experiment.
TEST(ShippedClusterConfigTest, EarlierRecipeOverlayPointsEveryProcessAtIt) {
  const ClusterConfig config = load_shipped("deploy/configs/experiments/cluster_10_actor_1e-4.yaml");
  ASSERT_EQ(plan_children(config).size(), 4u);
  expect_every_role_reads(config, "deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml");
  EXPECT_EQ(config.output_dir, "runs/experiments/cluster_10_actor_1e-4");
}

}  // namespace
}  // namespace mact::launch
