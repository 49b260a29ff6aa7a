// Which policy a run ships (learner/policy_selector.h): the best score on the
// validation seeds is kept as policy_best.bin and becomes policy.bin, the last
// policy policy_last.bin; a resumed selector keeps its best; off, policy.bin
// is the last policy; the validation seeds are never evaluation seeds.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/baselines/apf.h"
#include "common/rollout/evaluation.h"
#include "common/sim/scenario_config.h"
#include "common/util/config_error.h"
#include "common/policy/learned_policy.h"
#include "common/sim/observation.h"
#include "common/util/rng.h"
#include "learner/local_trainer.h"
#include "learner/policy_selector.h"
#include "tests/common/process/process_test_util.h"
#include "tests/learner/staged_run_util.h"

namespace mact::learner {
namespace {

using testing::file_text;
using testing::lines_of;

common::GaussianPolicy make_policy(std::uint64_t seed) {
  common::Rng rng(seed);
  return common::GaussianPolicy(4, 2, {8}, 0x5EC, rng);
}

SelectionCandidate candidate(std::int64_t env_steps, double success, double danger) {
  SelectionCandidate c;
  c.env_steps = env_steps;
  c.updates = env_steps / 2;
  c.episodes = 50;
  c.success_rate = success;
  c.danger_rate = danger;
  return c;
}

std::string saved(const common::GaussianPolicy& policy, const std::string& path) {
  policy.save(path);
  return file_text(path);
}

std::vector<double> csv_numbers(const std::string& line) {
  std::vector<double> numbers;
  std::istringstream fields(line);
  for (std::string f; std::getline(fields, f, ',');) numbers.push_back(std::stod(f));
  return numbers;
}

PolicySelectionConfig on() {
  PolicySelectionConfig config;
  config.validation_episodes = 50;
  config.danger_weight = 10.0;
  return config;
}

TEST(PolicySelector, KeepsTheBestScoreAndShipsItAsPolicyBin) {
  process::testing::ScratchDir dir("mact_policy_selector_test");
  const std::string out = dir.path().string();
  const common::GaussianPolicy a = make_policy(1), b = make_policy(2), c = make_policy(3), last = make_policy(4);
  PolicySelector selector(on(), out);

  const SelectionCandidate first = selector.offer(candidate(1000, 0.90, 0.010), a);  // 0.90 - 0.10
  EXPECT_NEAR(first.score, 0.80, 1e-12);
  EXPECT_TRUE(first.best);
  const SelectionCandidate second = selector.offer(candidate(2000, 1.00, 0.050), b);  // 1.00 - 0.50
  EXPECT_NEAR(second.score, 0.50, 1e-12);
  EXPECT_FALSE(second.best);
  const SelectionCandidate third = selector.offer(candidate(3000, 0.96, 0.001), c);  // 0.96 - 0.01
  EXPECT_NEAR(third.score, 0.95, 1e-12);
  EXPECT_TRUE(third.best);
  const SelectionCandidate fall = selector.offer(candidate(4000, 0.90, 0.002), b);  // 0.88 < 0.95 - 0.05
  EXPECT_FALSE(fall.best);
  EXPECT_EQ(selector.best().env_steps, 3000);

  selector.write_final(last);
  EXPECT_EQ(file_text(out + "/policy.bin"), saved(c, dir.file("c.bin")));
  EXPECT_EQ(file_text(out + "/policy_last.bin"), saved(last, dir.file("last.bin")));
  EXPECT_EQ(file_text(out + "/policy_best.bin"), file_text(out + "/policy.bin"));
  EXPECT_FALSE(std::filesystem::exists(out + "/policy.bin.tmp"));

  const std::vector<std::string> rows = lines_of(out + "/selection.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "env_steps,updates,episodes,success_rate,danger_rate,score,best");
  EXPECT_EQ(rows[1], "1000,500,50,0.9,0.01,0.8,1");
  EXPECT_EQ(rows[2], "2000,1000,50,1,0.05,0.5,0");
  EXPECT_EQ(rows[3], "3000,1500,50,0.96,0.001,0.95,1");
  EXPECT_EQ(rows[4], "4000,2000,50,0.9,0.002,0.88,0");
  EXPECT_EQ(PolicySelector::describe(third), "  validation 96% / 0.10% (best)");
  EXPECT_EQ(PolicySelector::describe(second), "  validation 100% / 5.00%");
}

// 50 episodes cannot tell these apart: the most trained one is shipped.
TEST(PolicySelector, AmongCandidatesWithinTheToleranceTheLatestIsShipped) {
  process::testing::ScratchDir dir("mact_policy_selector_test");
  PolicySelector selector(on(), dir.path().string());  // score_tolerance 0.05
  EXPECT_TRUE(selector.offer(candidate(50000, 1.00, 0.0019), make_policy(1)).best);   // 0.981, the top
  EXPECT_TRUE(selector.offer(candidate(90000, 1.00, 0.0022), make_policy(2)).best);   // 0.978
  EXPECT_TRUE(selector.offer(candidate(140000, 1.00, 0.0046), make_policy(3)).best);  // 0.954
  EXPECT_FALSE(selector.offer(candidate(150000, 0.92, 0.0030), make_policy(4)).best);  // 0.89 < 0.931
  EXPECT_EQ(selector.best().env_steps, 140000);
  EXPECT_EQ(selector.top().env_steps, 50000);

  process::testing::ScratchDir strict_dir("mact_policy_selector_test");
  PolicySelectionConfig strict = on();
  strict.score_tolerance = 0.0;  // only a candidate at or above the top
  PolicySelector exact(strict, strict_dir.path().string());
  EXPECT_TRUE(exact.offer(candidate(50000, 1.00, 0.0019), make_policy(1)).best);
  EXPECT_FALSE(exact.offer(candidate(90000, 1.00, 0.0022), make_policy(2)).best);
  EXPECT_TRUE(exact.offer(candidate(100000, 1.00, 0.0019), make_policy(3)).best);  // equal to the top
  EXPECT_EQ(exact.best().env_steps, 100000);
}

TEST(PolicySelector, TheDangerWeightDecides) {
  process::testing::ScratchDir dir("mact_policy_selector_test");
  PolicySelectionConfig config = on();
  config.danger_weight = 0.0;  // success alone
  PolicySelector selector(config, dir.path().string());
  EXPECT_TRUE(selector.offer(candidate(1000, 0.96, 0.001), make_policy(1)).best);
  EXPECT_TRUE(selector.offer(candidate(2000, 1.00, 0.050), make_policy(2)).best);
  EXPECT_EQ(selector.best().env_steps, 2000);
}

TEST(PolicySelector, APolicyThatStandsStillNeverBeatsOneThatArrives) {
  process::testing::ScratchDir dir("mact_policy_selector_test");
  PolicySelector selector(on(), dir.path().string());  // min_success 0.5
  EXPECT_TRUE(selector.offer(candidate(0, 0.0, 0.0), make_policy(1)).best);  // stands still: score 0
  const SelectionCandidate contact = selector.offer(candidate(1000, 0.90, 0.11), make_policy(2));
  EXPECT_NEAR(contact.score, -0.20, 1e-12);
  EXPECT_TRUE(contact.eligible);
  EXPECT_TRUE(contact.best);  // eligible beats any below min_success, whatever the score
  const SelectionCandidate few = selector.offer(candidate(2000, 0.30, 0.0), make_policy(3));
  EXPECT_FALSE(few.eligible);
  EXPECT_FALSE(few.best);  // score 0.3 > -0.2, but below min_success
  EXPECT_TRUE(selector.offer(candidate(3000, 0.96, 0.001), make_policy(4)).best);

  // Below min_success, success alone ranks (ties keep the earlier).
  process::testing::ScratchDir dir2("mact_policy_selector_test");
  PolicySelector low(on(), dir2.path().string());
  EXPECT_TRUE(low.offer(candidate(0, 0.10, 0.0), make_policy(1)).best);
  EXPECT_TRUE(low.offer(candidate(1000, 0.20, 0.30), make_policy(2)).best);
  EXPECT_TRUE(low.offer(candidate(2000, 0.20, 0.0), make_policy(3)).best);   // as successful: the later
  EXPECT_FALSE(low.offer(candidate(3000, 0.10, 0.0), make_policy(4)).best);  // 0.10 < 0.20 - 0.05
  EXPECT_EQ(low.best().env_steps, 2000);
}

TEST(PolicySelector, AResumedSelectorKeepsItsBestAndAFreshOneStartsOver) {
  process::testing::ScratchDir dir("mact_policy_selector_test");
  const std::string out = dir.path().string();
  const common::GaussianPolicy a = make_policy(1), b = make_policy(2), c = make_policy(3);
  {
    PolicySelector selector(on(), out);
    selector.offer(candidate(1000, 0.50, 0.0), b);
    selector.offer(candidate(2000, 0.96, 0.001), a);  // best: 0.95
    selector.offer(candidate(3000, 0.80, 0.0), b);
  }
  {
    PolicySelector resumed(on(), out, true);  // a restarted learner
    EXPECT_EQ(resumed.best().env_steps, 2000);
    EXPECT_NEAR(resumed.best().score, 0.95, 1e-6);
    EXPECT_FALSE(resumed.offer(candidate(4000, 0.85, 0.0), b).best);  // 0.85 < 0.95 - 0.05
    resumed.write_final(c);
    EXPECT_EQ(file_text(out + "/policy.bin"), saved(a, dir.file("a.bin")));
    EXPECT_EQ(lines_of(out + "/selection.csv").size(), 5u);  // the header and four rows
  }
  {
    PolicySelector fresh(on(), out);  // a new run in the same folder
    EXPECT_EQ(fresh.best().episodes, 0);
    EXPECT_FALSE(std::filesystem::exists(out + "/policy_best.bin"));
    EXPECT_FALSE(std::filesystem::exists(out + "/policy_last.bin"));
    EXPECT_EQ(lines_of(out + "/selection.csv").size(), 1u);
    fresh.write_final(c);  // nothing offered: the last policy
    EXPECT_EQ(file_text(out + "/policy.bin"), saved(c, dir.file("c.bin")));
  }
  {
    std::ofstream(out + "/selection.csv") << "env_steps,updates,episodes,success_rate,danger_rate,score,best\n"
                                             "1000,500,50,1,0,1,1\n";
    PolicySelector orphan(on(), out, true);  // policy_best.bin is gone: start over
    EXPECT_EQ(orphan.best().episodes, 0);
    std::ofstream(out + "/selection.csv") << "not,a,selection\n";
    EXPECT_THROW(PolicySelector(on(), out, true), common::ConfigError);
  }
}

TEST(PolicySelector, OffThePolicyBinIsTheLastPolicy) {
  process::testing::ScratchDir dir("mact_policy_selector_test");
  const std::string out = dir.path().string();
  PolicySelector selector(PolicySelectionConfig{}, out);
  EXPECT_FALSE(selector.enabled());
  common::ScenarioConfig scenario;
  common::ApfPolicy apf(scenario);
  const Sac sac(4, 2, SacConfig{}, 1);
  const SelectionCandidate c = selector.consider(scenario, apf, sac, 0, 0);
  EXPECT_EQ(c.episodes, 0);
  EXPECT_EQ(PolicySelector::describe(c), "");
  selector.write_final(make_policy(2));
  EXPECT_EQ(file_text(out + "/policy.bin"), saved(make_policy(2), dir.file("p.bin")));
  EXPECT_FALSE(std::filesystem::exists(out + "/policy_last.bin"));
  EXPECT_FALSE(std::filesystem::exists(out + "/selection.csv"));
}

// APF on 6 validation episodes of the 5-agent scenario, into a scratch folder.
struct ApfOnSixEpisodes {
  static PolicySelectionConfig six() {
    PolicySelectionConfig config = on();
    config.validation_episodes = 6;
    return config;
  }
  process::testing::ScratchDir dir{"mact_policy_selector_test"};
  const common::ScenarioConfig scenario = common::load_scenario_config("deploy/configs/scenario_5.yaml");
  common::ApfPolicy apf{scenario};
  PolicySelector selector{six(), dir.path().string()};
};

TEST(PolicySelector, ConsiderRunsThePolicyOnTheValidationSeeds) {
  ApfOnSixEpisodes f;
  auto& [dir, scenario, apf, selector] = f;
  const Sac sac(4, 2, SacConfig{}, 1);
  const SelectionCandidate c = selector.consider(scenario, apf, sac, 7000, 3500);
  const common::EvaluationSummary expected =
      common::evaluate(scenario, apf, common::validation_seeds(6)).summary;
  EXPECT_EQ(c.episodes, 6);
  EXPECT_EQ(c.env_steps, 7000);
  EXPECT_EQ(c.updates, 3500);
  EXPECT_EQ(c.success_rate, expected.success_rate);
  EXPECT_EQ(c.danger_rate, expected.danger_rate);
  EXPECT_GT(c.success_rate, 0.5);  // APF solves the 5-agent scenario
  EXPECT_TRUE(c.best);
  EXPECT_EQ(file_text(dir.file("policy_best.bin")), saved(sac.policy(), dir.file("p.bin")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("checkpoint_best.bin")));
}

// The learner process's background evaluation: a snapshot's SAC state file
// becomes checkpoint_best.bin when chosen and is removed when not.
TEST(PolicySelector, ASnapshotsStateFileIsKeptWhenChosenAndRemovedWhenNot) {
  ApfOnSixEpisodes f;
  auto& [dir, scenario, apf, selector] = f;
  const Sac sac(4, 2, SacConfig{}, 1);
  const std::string state = dir.file(".candidate_0.bin");
  sac.save_checkpoint(state);
  const std::string state_text = file_text(state);
  const common::GaussianPolicy snapshot = make_policy(3);
  const SelectionCandidate first = selector.consider_snapshot(scenario, apf, snapshot, state, 7000, 3500);
  const common::EvaluationSummary expected = common::evaluate(scenario, apf, common::validation_seeds(6)).summary;
  EXPECT_EQ(first.episodes, 6);
  EXPECT_EQ(first.env_steps, 7000);
  EXPECT_EQ(first.success_rate, expected.success_rate);
  EXPECT_TRUE(first.best);
  EXPECT_FALSE(std::filesystem::exists(state));
  EXPECT_EQ(file_text(dir.file("checkpoint_best.bin")), state_text);
  EXPECT_EQ(file_text(dir.file("policy_best.bin")), saved(snapshot, dir.file("p.bin")));

  // A candidate far below the first (a policy that never moves: 0% success) is not chosen.
  const Sac other(4, 2, SacConfig{}, 2);
  const std::string state_2 = dir.file(".candidate_1.bin");
  other.save_checkpoint(state_2);
  ASSERT_NE(file_text(state_2), state_text);
  common::ScenarioConfig blocked = scenario;
  blocked.episode.max_steps = 1;  // no robot arrives in one step
  const SelectionCandidate second = selector.consider_snapshot(blocked, apf, make_policy(4), state_2, 8000, 4000);
  EXPECT_EQ(second.success_rate, 0.0);
  EXPECT_FALSE(second.best);
  EXPECT_FALSE(std::filesystem::exists(state_2));
  EXPECT_EQ(file_text(dir.file("checkpoint_best.bin")), state_text);
  EXPECT_EQ(lines_of(dir.file("selection.csv")).size(), 3u);  // the header and two rows

  // Off: the state file is removed, nothing chosen.
  PolicySelector off(PolicySelectionConfig{}, dir.path().string() + "/off_dir_unused");
  const std::string state_3 = dir.file(".candidate_2.bin");
  other.save_checkpoint(state_3);
  EXPECT_EQ(off.consider_snapshot(scenario, apf, snapshot, state_3, 1, 1).episodes, 0);
  EXPECT_FALSE(std::filesystem::exists(state_3));
}

// Through the in-process trainer on a tiny run: one candidate per evaluation,
// policy.bin is the best row's policy (re-evaluated, the same numbers) and
// policy_last.bin the checkpoint's policy.
TEST(PolicySelector, TheTrainerShipsTheBestCandidate) {
  process::testing::ScratchDir dir("mact_policy_selector_test");
  // One robot 0.24 m from its goal: a few thousand steps of training already
  // reach it on some validation episodes, so the candidates differ (all below
  // min_success: ranked by success, ties to the earlier).
  const std::string scenario = dir.file("scenario_2_near.yaml");
  std::ofstream(scenario) << "base: deploy/configs/scenario_5.yaml\narena:\n  obstacles: []\n"
                             "agents:\n  num_agents: 1\nstarts:\n  circle_radius: 0.12\n"
                             "episode:\n  max_steps: 150\n  arrival_radius: 0.08\n";
  const std::string config_path = dir.file("train.yaml");
  const std::string out = dir.file("run");
  std::ofstream(config_path) << "base: deploy/configs/reference_5.yaml\n"
                                "scenario: " << scenario << "\n"
                                "output_dir: " << out << "\n"
                                "seed: 3\nnum_arenas: 2\nenv_steps: 4000\nwarmup_env_steps: 500\n"
                                "learning_starts: 500\nupdates_per_env_step: 1.0\neval_every: 1000\n"
                                "eval_episodes: 2\nbuffer_capacity: 20000\nprogress_seconds: 100\n"
                                "sac:\n  hidden_sizes: [32, 32]\n  batch_size: 64\n  actor_learning_rate: 3.0e-3\n"
                                "energy_model:\n  hidden_sizes: [32, 32]\n"
                                "select_policy:\n  validation_episodes: 8\n  danger_weight: 10\n";
  const TrainerConfig config = load_trainer_config(config_path);
  LocalTrainer trainer(config);
  trainer.run();

  const std::vector<std::string> lines = lines_of(out + "/selection.csv");
  ASSERT_EQ(lines.size(), 6u);  // the header; env steps 0, 1000, ..., 4000
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) rows.push_back(csv_numbers(lines[i]));
  std::size_t best = 0;
  double top = -1.0;
  std::set<double> successes;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double>& r = rows[i];  // env_steps,updates,episodes,success,danger,score,best
    ASSERT_EQ(r.size(), 7u) << lines[i + 1];
    EXPECT_EQ(r[0], 1000.0 * static_cast<double>(i)) << lines[i + 1];
    EXPECT_EQ(r[2], 8.0);
    EXPECT_EQ(r[4], 0.0) << lines[i + 1];  // one robot in an empty arena: no danger
    EXPECT_LT(r[3], 0.5) << lines[i + 1];  // all below min_success: success alone ranks
    EXPECT_NEAR(r[5], r[3] - 10.0 * r[4], 1e-6) << lines[i + 1];
    top = std::max(top, r[3]);
    EXPECT_EQ(r[6] == 1.0, r[3] >= top - 0.05) << lines[i + 1];  // the latest within the tolerance
    if (r[6] == 1.0) best = i;
    successes.insert(r[3]);
  }
  EXPECT_GE(successes.size(), 2u);  // the candidates differ, else the choice is not tested
  EXPECT_GT(rows[best][3], 0.0);

  const std::uint64_t hash = common::make_observation_spec(config.scenario).hash();
  const common::GaussianPolicy shipped = common::GaussianPolicy::load(out + "/policy.bin", hash);
  EXPECT_EQ(file_text(out + "/policy.bin"), file_text(out + "/policy_best.bin"));
  EXPECT_EQ(file_text(out + "/policy_last.bin"), saved(trainer.sac().policy(), dir.file("last.bin")));
  EXPECT_EQ(file_text(out + "/policy.bin") == file_text(out + "/policy_last.bin"), best == rows.size() - 1);
  // checkpoint_best.bin is the trainer's state at that candidate.
  {
    TrainerConfig from_best = config;
    from_best.init_checkpoint = out + "/checkpoint_best.bin";
    from_best.output_dir = dir.file("unused");
    LocalTrainer loaded(from_best);
    EXPECT_EQ(static_cast<double>(loaded.sac().update_count()), rows[best][1]);
    EXPECT_EQ(saved(loaded.sac().policy(), dir.file("loaded.bin")), file_text(out + "/policy.bin"));
  }
  // The file is the candidate's policy: evaluated again, the same numbers.
  common::GaussianMeanPolicy shipped_mean(shipped, "shipped");
  const common::EvaluationSummary again =
      common::evaluate(config.scenario, shipped_mean, common::validation_seeds(8)).summary;
  EXPECT_NEAR(again.success_rate, rows[best][3], 1e-6);
  EXPECT_NEAR(again.danger_rate, rows[best][4], 1e-6);
}

TEST(PolicySelector, ValidationSeedsAreNeverEvaluationSeeds) {
  const std::vector<std::uint64_t> validation = common::validation_seeds(10000);
  const std::vector<std::uint64_t> evaluation = common::evaluation_seeds(10000);
  const std::set<std::uint64_t> all_validation(validation.begin(), validation.end());
  EXPECT_EQ(all_validation.size(), 10000u);
  EXPECT_TRUE(std::none_of(evaluation.begin(), evaluation.end(),
                           [&](std::uint64_t s) { return all_validation.count(s) > 0; }));
}

TEST(PolicySelector, BadSettingsAreRefusedByName) {
  PolicySelectionConfig config;
  config.validation_episodes = -1;
  try {
    config.validate();
    FAIL() << "no error for validation_episodes -1";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("validation_episodes"), std::string::npos) << e.what();
  }
  config.validation_episodes = 10;
  config.danger_weight = -1.0;
  EXPECT_THROW(config.validate(), common::ConfigError);
  config.danger_weight = 10.0;
  config.min_success = 1.5;
  EXPECT_THROW(config.validate(), common::ConfigError);
  config.min_success = 0.5;
  config.score_tolerance = -0.1;
  EXPECT_THROW(config.validate(), common::ConfigError);

  process::testing::ScratchDir dir("mact_policy_selector_test");
  const std::string path = dir.file("bad.yaml");
  std::ofstream(path) << "base: deploy/configs/reference_5.yaml\nselect_policy:\n  validation_episode: 50\n";
  try {
    load_trainer_config(path);
    FAIL() << "no error for an unknown key";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("validation_episode"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mact::learner
