// The "common solved episodes" rule of actor/evaluation_report.h (it lives with
// the baselines' tests because the evaluator is part of the baselines issue).
#include "actor/evaluation_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/baselines/baselines_config.h"
#include "common/util/config_error.h"

namespace mact::actor {
namespace {

// One agent per episode: solved episodes get the given path and time.
common::EpisodeMetrics episode(bool success, double path, double extra, int extra_steps, double time,
                               double danger = 0.0, int collisions = 0) {
  common::EpisodeMetrics m;
  m.success = success;
  m.danger_rate = danger;
  m.collisions = collisions;
  m.last_arrival_time = success ? time : -1.0;
  common::AgentMetrics a;
  a.arrived = success;
  a.path_length = path;
  a.extra_distance = extra;
  a.extra_steps = extra_steps;
  m.agents.push_back(a);
  return m;
}

EvaluationResult result(std::vector<common::EpisodeMetrics> episodes) {
  EvaluationResult r;
  r.seeds = evaluation_seeds(static_cast<int>(episodes.size()));
  r.episodes = std::move(episodes);
  r.summary = summarize(r.episodes);
  return r;
}

TEST(EvaluationReportTest, CommonSolvedEpisodesAreTheIntersection) {
  const EvaluationResult a = result({episode(true, 1, 0.1, 1, 10), episode(true, 2, 0.2, 2, 20),
                                     episode(false, 3, 0.3, 3, 30), episode(true, 4, 0.4, 4, 40)});
  const EvaluationResult b = result({episode(true, 1, 0.1, 1, 10), episode(false, 2, 0.2, 2, 20),
                                     episode(true, 3, 0.3, 3, 30), episode(true, 5, 0.5, 5, 50)});
  const std::vector<const EvaluationResult*> both = {&a, &b};
  EXPECT_EQ(common_solved_episodes(both), (std::vector<std::size_t>{0, 3}));
  const std::vector<const EvaluationResult*> only_a = {&a};
  EXPECT_EQ(common_solved_episodes(only_a), (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_TRUE(common_solved_episodes({}).empty());
}

TEST(EvaluationReportTest, TimeAndDistanceOnlyOverCommonEpisodesSuccessOverAll) {
  ScenarioEvaluation s;
  s.scenario = "toy";
  s.num_agents = 1;
  s.policies.push_back({"a", result({episode(true, 1, 0.1, 1, 10), episode(true, 2, 0.2, 2, 20, 0.5, 3),
                                     episode(false, 3, 0.3, 3, 30), episode(true, 4, 0.4, 4, 40)}), 0.0});
  s.policies.push_back({"b", result({episode(true, 1, 0.1, 1, 12), episode(false, 2, 0.2, 2, 20),
                                     episode(true, 3, 0.3, 3, 30), episode(true, 5, 0.5, 5, 50)}), 0.0});
  const std::vector<ScenarioEvaluation> all = {s};
  const std::vector<ReportRow> rows = build_report(all);
  ASSERT_EQ(rows.size(), 2U);
  // a: success 3/4 over all; time over episodes 0 and 3 only: (10 + 40) / 2.
  EXPECT_EQ(rows[0].common_episodes, 2);
  EXPECT_DOUBLE_EQ(rows[0].success_rate, 0.75);
  EXPECT_DOUBLE_EQ(rows[0].danger_rate, 0.125);
  EXPECT_DOUBLE_EQ(rows[0].collisions, 0.75);
  EXPECT_DOUBLE_EQ(rows[0].last_arrival_time, 25.0);
  EXPECT_DOUBLE_EQ(rows[0].path_length, 2.5);
  EXPECT_DOUBLE_EQ(rows[0].extra_distance, 0.25);
  EXPECT_DOUBLE_EQ(rows[0].extra_steps, 2.5);
  // b: (12 + 50) / 2, path (1 + 5) / 2.
  EXPECT_DOUBLE_EQ(rows[1].last_arrival_time, 31.0);
  EXPECT_DOUBLE_EQ(rows[1].path_length, 3.0);
  EXPECT_DOUBLE_EQ(rows[1].success_rate, 0.75);
  // The note names the common count; the CSV leaves NaN cells empty.
  EXPECT_NE(format_table(rows).find("toy 2/4"), std::string::npos);
  EXPECT_NE(format_markdown(rows).find("EVERY compared policy"), std::string::npos);
}

TEST(EvaluationReportTest, NoCommonEpisodeGivesEmptyCells) {
  ScenarioEvaluation s;
  s.scenario = "toy";
  s.policies.push_back({"a", result({episode(true, 1, 0.1, 1, 10), episode(false, 2, 0.2, 2, 20)}), 0.0});
  s.policies.push_back({"b", result({episode(false, 1, 0.1, 1, 10), episode(true, 2, 0.2, 2, 20)}), 0.0});
  const std::vector<ScenarioEvaluation> all = {s};
  const std::vector<ReportRow> rows = build_report(all);
  EXPECT_EQ(rows[0].common_episodes, 0);
  EXPECT_TRUE(std::isnan(rows[0].last_arrival_time));
  EXPECT_NE(format_json(rows).find("\"last_arrival_time\": null"), std::string::npos);
  EXPECT_NE(format_csv(rows).find("toy,a,0,2,0.5,0,0,0,,,,,"), std::string::npos) << format_csv(rows);
}

TEST(EvaluationReportTest, NearMissesCountAgentsParkedNextToTheirGoal) {
  common::EpisodeMetrics parked = episode(false, 1, 0.1, 1, 10);
  parked.agents[0].final_goal_distance = 0.035;  // 5 mm outside the 0.03 m radius
  common::EpisodeMetrics lost = episode(false, 1, 0.1, 1, 10);
  lost.agents[0].final_goal_distance = 0.2;
  common::EpisodeMetrics solved = episode(true, 1, 0.1, 1, 10);
  solved.agents[0].final_goal_distance = 0.01;
  ScenarioEvaluation s;
  s.scenario = "toy";
  s.num_agents = 1;
  s.policies.push_back({"p", result({parked, lost, solved}), 0.0});
  const std::vector<ScenarioEvaluation> all = {s};
  const std::vector<ReportRow> rows = build_report(all);
  EXPECT_DOUBLE_EQ(rows[0].not_arrived, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(rows[0].near_misses, 1.0 / 3.0);
  EXPECT_NE(format_markdown(rows).find("| 0.67 (0.33) |"), std::string::npos) << format_markdown(rows);
  // episodes.csv: the last column counts the near misses of each episode.
  const std::string episodes = format_episodes_csv(all);
  EXPECT_NE(episodes.find(",near_misses\n"), std::string::npos);
  EXPECT_NE(episodes.find(",0,0,0,1\n"), std::string::npos) << episodes;
}

TEST(BaselinesConfigTest, TheShippedFileLoadsAndUnknownKeysAreRefused) {
  const common::BaselinesConfig config = common::load_baselines_config("deploy/configs/baselines.yaml");
  EXPECT_DOUBLE_EQ(config.orca.time_horizon, 2.0);
  EXPECT_DOUBLE_EQ(config.apf.tangential_ratio, 0.5);
  EXPECT_THROW(common::load_baselines_config("deploy/configs/scenario_5.yaml"), common::ConfigError);
}

}  // namespace
}  // namespace mact::actor
