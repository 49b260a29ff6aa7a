// mact_evaluate and mact_train as real processes, given policy and checkpoint
// files that are missing, corrupt, truncated or made for another observation
// layout or network: each must exit non-zero with a message naming the file.
// And mact_evaluate's metrics must not depend on --parallel. No DDS.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/nn/gaussian_policy.h"
#include "common/process/child_process.h"
#include "common/sim/observation.h"
#include "common/sim/scenario_config.h"
#include "common/util/rng.h"
#include "common/util/sha256.h"
#include "learner/local_trainer.h"
#include "learner/sac.h"
#include "tests/common/process/process_test_util.h"

namespace mact {
namespace {

using process::ChildProcess;
using process::ProcessSpec;
using process::testing::read_file;
using process::testing::ScratchDir;

const std::string kScenario = "deploy/configs/scenario_10.yaml";
const std::string kTrainConfig = "deploy/configs/reference_10.yaml";
const std::string kPpoConfig = "deploy/configs/train_ppo_10.yaml";

struct Outcome {
  int exit_code = -1;  ///< -1: killed, or still running at the bound
  std::string output;  ///< stdout and stderr
};

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

class PolicyFilesTest : public ::testing::Test {
 protected:
  // Runs `argv` to its end, at most 120 s (then it is stopped and the test fails).
  Outcome run(const std::vector<std::string>& argv) {
    const std::string log = dir_.file("run_" + std::to_string(runs_++) + ".log");
    ProcessSpec spec;
    spec.name = argv.front();
    spec.argv = argv;
    spec.log_path = log;
    ChildProcess child = ChildProcess::start(spec);
    Outcome outcome;
    const std::optional<int> status = child.wait_for_exit(std::chrono::seconds(120));
    if (!status) {
      child.stop(std::chrono::seconds(1));
      ADD_FAILURE() << argv.front() << " still running after 120 s";
    } else if (const std::optional<int> code = process::exit_code(*status)) {
      outcome.exit_code = *code;
    }
    outcome.output = read_file(log);
    return outcome;
  }

  Outcome evaluate(const std::string& policy_file, int parallel, const std::string& out) {
    return run({MACT_EVALUATE, "--policy", "mact=" + policy_file, "--scenario", kScenario,
                "--episodes", "6", "--parallel", std::to_string(parallel), "--baselines", "",
                "--out", out});
  }

  Outcome train(const std::string& config, const std::string& checkpoint) {
    return run({MACT_TRAIN, "-c", config, "-n", "50", "--eval-every", "50", "-o",
                dir_.file("train_out"), "--init-checkpoint", checkpoint});
  }

  // Writes a corrupt (one byte flipped in the middle) and a truncated (first
  // half) copy of `path`; returns their paths.
  std::pair<std::string, std::string> damaged_copies(const std::string& path) {
    const std::vector<char> bytes = read_bytes(path);
    EXPECT_GT(bytes.size(), 1000U) << path;
    std::vector<char> corrupt = bytes;
    corrupt[bytes.size() / 2] = static_cast<char>(corrupt[bytes.size() / 2] ^ 0x40);
    const std::string corrupt_path = path + ".corrupt";
    write_bytes(corrupt_path, corrupt);
    const std::string truncated_path = path + ".truncated";
    write_bytes(truncated_path, std::vector<char>(bytes.begin(), bytes.begin() + bytes.size() / 2));
    return {corrupt_path, truncated_path};
  }

  const common::ScenarioConfig scenario_ = common::load_scenario_config(kScenario);
  const common::ObservationSpec spec_ = common::make_observation_spec(scenario_);
  ScratchDir dir_{"mact_policy_files_test"};
  int runs_ = 0;
};

// A failed run: non-zero exit, the file named in what it printed.
#define EXPECT_REFUSED(outcome, file)                                                  \
  do {                                                                                 \
    const Outcome refused = (outcome);                                                 \
    EXPECT_NE(refused.exit_code, 0) << refused.output;                                 \
    EXPECT_NE(refused.output.find(file), std::string::npos) << refused.output;         \
  } while (false)

TEST_F(PolicyFilesTest, EvaluateRefusesBadPolicyFilesNamingThem) {
  common::Rng rng(3);
  const std::string good = dir_.file("policy.bin");
  common::GaussianPolicy(spec_.dim(), 2, {32, 32}, spec_.hash(), rng).save(good);
  const Outcome ok = evaluate(good, 4, dir_.file("eval_ok"));
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  // The row names the file and its SHA-256.
  const std::string results = read_file(dir_.file("eval_ok/results.csv"));
  EXPECT_NE(results.find("," + good + "," + common::sha256_file_hex(good) + "\n"), std::string::npos)
      << results;

  const std::string missing = dir_.file("missing.bin");
  EXPECT_REFUSED(evaluate(missing, 4, dir_.file("eval_missing")), missing);
  const auto [corrupt, truncated] = damaged_copies(good);
  EXPECT_REFUSED(evaluate(corrupt, 4, dir_.file("eval_corrupt")), corrupt);
  EXPECT_REFUSED(evaluate(truncated, 4, dir_.file("eval_truncated")), truncated);
  // Trained on another observation layout: its obs-spec hash differs.
  const std::string other_spec = dir_.file("other_spec.bin");
  common::GaussianPolicy(spec_.dim(), 2, {32, 32}, spec_.hash() ^ 1U, rng).save(other_spec);
  EXPECT_REFUSED(evaluate(other_spec, 4, dir_.file("eval_other_spec")), other_spec);
  // Not a policy at all: a SAC checkpoint.
  learner::SacConfig sac;
  sac.hidden_sizes = {16};
  sac.obs_spec_hash = spec_.hash();
  const std::string checkpoint = dir_.file("not_a_policy.bin");
  learner::Sac(spec_.dim(), 2, sac, 1).save_checkpoint(checkpoint);
  EXPECT_REFUSED(evaluate(checkpoint, 4, dir_.file("eval_checkpoint")), checkpoint);
}

TEST_F(PolicyFilesTest, TrainRefusesBadCheckpointsNamingThem) {
  // A checkpoint as mact_train would write it for reference_10.yaml.
  learner::SacConfig sac = learner::load_trainer_config(kTrainConfig).sac;
  sac.obs_spec_hash = spec_.hash();
  const std::string good = dir_.file("checkpoint.bin");
  learner::Sac(spec_.dim(), 2, sac, 1).save_checkpoint(good);
  const Outcome ok = train(kTrainConfig, good);
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("starting from " + good), std::string::npos) << ok.output;

  const std::string missing = dir_.file("missing.bin");
  EXPECT_REFUSED(train(kTrainConfig, missing), missing);
  const auto [corrupt, truncated] = damaged_copies(good);
  EXPECT_REFUSED(train(kTrainConfig, corrupt), corrupt);
  EXPECT_REFUSED(train(kTrainConfig, truncated), truncated);
  // The same learner for another observation layout.
  learner::SacConfig other = sac;
  other.obs_spec_hash = spec_.hash() ^ 1U;
  const std::string other_spec = dir_.file("other_spec.bin");
  learner::Sac(spec_.dim(), 2, other, 1).save_checkpoint(other_spec);
  EXPECT_REFUSED(train(kTrainConfig, other_spec), other_spec);
  // Another network width.
  learner::SacConfig narrow = sac;
  narrow.hidden_sizes = {16};
  const std::string other_width = dir_.file("other_width.bin");
  learner::Sac(spec_.dim(), 2, narrow, 1).save_checkpoint(other_width);
  EXPECT_REFUSED(train(kTrainConfig, other_width), other_width);
  // PPO: a missing file, and a SAC checkpoint where a PPO one belongs.
  EXPECT_REFUSED(train(kPpoConfig, missing), missing);
  EXPECT_REFUSED(train(kPpoConfig, good), good);
}

TEST_F(PolicyFilesTest, EvaluateMetricsDoNotDependOnParallel) {
  common::Rng rng(4);
  const std::string policy = dir_.file("policy.bin");
  common::GaussianPolicy(spec_.dim(), 2, {32, 32}, spec_.hash(), rng).save(policy);
  std::string first;
  for (const int parallel : {1, 3, 16}) {
    const std::string out = dir_.file("parallel_" + std::to_string(parallel));
    const Outcome outcome = evaluate(policy, parallel, out);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
    const std::string episodes = read_file(out + "/episodes.csv");
    ASSERT_GT(std::count(episodes.begin(), episodes.end(), '\n'), 6) << episodes;
    if (first.empty()) {
      first = episodes;
    } else {
      EXPECT_EQ(episodes, first) << "--parallel " << parallel;
    }
  }
}

}  // namespace
}  // namespace mact
