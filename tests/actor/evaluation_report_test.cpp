// The "common solved episodes" rule of actor/evaluation_report.h, its tables and
// the layout of its trajectory figures (it lives with the baselines' tests
// because the evaluator is part of the baselines issue).
#include "actor/evaluation_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "common/baselines/baselines_config.h"
#include "common/util/config_error.h"

namespace mact::actor {
namespace {

using common::EvaluationResult;
using common::evaluation_seeds;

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

PolicyEvaluation named(const std::string& name, EvaluationResult r, const std::string& file = "",
                       const std::string& sha256 = "") {
  PolicyEvaluation p;
  p.policy = name;
  p.result = std::move(r);
  p.policy_file = file;
  p.policy_sha256 = sha256;
  return p;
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
  s.policies.push_back(named("a", result({episode(true, 1, 0.1, 1, 10), episode(true, 2, 0.2, 2, 20, 0.5, 3),
                                     episode(false, 3, 0.3, 3, 30), episode(true, 4, 0.4, 4, 40)})));
  s.policies.push_back(named("b", result({episode(true, 1, 0.1, 1, 12), episode(false, 2, 0.2, 2, 20),
                                     episode(true, 3, 0.3, 3, 30), episode(true, 5, 0.5, 5, 50)})));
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
  s.policies.push_back(named("a", result({episode(true, 1, 0.1, 1, 10), episode(false, 2, 0.2, 2, 20)})));
  s.policies.push_back(named("b", result({episode(false, 1, 0.1, 1, 10), episode(true, 2, 0.2, 2, 20)})));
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
  s.policies.push_back(named("p", result({parked, lost, solved})));
  const std::vector<ScenarioEvaluation> all = {s};
  const std::vector<ReportRow> rows = build_report(all);
  EXPECT_DOUBLE_EQ(rows[0].not_arrived, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(rows[0].near_misses, 1.0 / 3.0);
  EXPECT_NE(format_markdown(rows).find("| 0.67 (0.33) |"), std::string::npos) << format_markdown(rows);
  // episodes.csv: near misses of each episode, then the safety filter's changes (off: 0).
  const std::string episodes = format_episodes_csv(all);
  EXPECT_NE(episodes.find(",near_misses,filtered_steps\n"), std::string::npos);
  EXPECT_NE(episodes.find(",0,0,0,1,0\n"), std::string::npos) << episodes;
}

// Every row names the file that made it and its SHA-256: CSV (quoted when the
// path holds a comma), JSON, Markdown (12-digit prefix) and the screen table.
TEST(EvaluationReportTest, RowsNameThePolicyFileAndItsHash) {
  const std::string sha(64, 'c');
  ScenarioEvaluation s;
  s.scenario = "toy";
  s.num_agents = 1;
  s.policies.push_back(named("apf", result({episode(true, 1, 0.1, 1, 10)})));
  s.policies.push_back(
      named("mact_s1", result({episode(true, 1, 0.1, 1, 10)}), "runs/a,b/policy.bin", sha));
  const std::vector<ScenarioEvaluation> all = {s};
  const std::vector<ReportRow> rows = build_report(all);
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[1].policy_file, "runs/a,b/policy.bin");
  EXPECT_EQ(rows[1].policy_sha256, sha);
  const std::string csv = format_csv(rows);
  EXPECT_NE(csv.find(",near_misses,filtered_rate,policy_file,policy_sha256\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0,0,,\n"), std::string::npos) << csv;  // apf: no file, no hash
  EXPECT_NE(csv.find(",\"runs/a,b/policy.bin\"," + sha + "\n"), std::string::npos) << csv;
  const std::string json = format_json(rows);
  EXPECT_NE(json.find("\"policy_file\": null, \"policy_sha256\": null}"), std::string::npos) << json;
  EXPECT_NE(json.find("\"policy_file\": \"runs/a,b/policy.bin\", \"policy_sha256\": \"" + sha + "\"}"),
            std::string::npos)
      << json;
  const std::string markdown = format_markdown(rows);
  EXPECT_NE(markdown.find("| runs/a,b/policy.bin (sha256 cccccccccccc) |\n"), std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("(0.00) | 0.0000 | - |\n"), std::string::npos) << markdown;
  EXPECT_NE(format_table(rows).find("policy mact_s1: runs/a,b/policy.bin sha256 " + sha + "\n"),
            std::string::npos)
      << format_table(rows);
}

// The safety filter's share: per episode, changed actions over the agent-steps
// before arrival; the row holds the mean over episodes, every format prints it.
TEST(EvaluationReportTest, FilteredRateIsTheMeanShareOfChangedActions) {
  common::EpisodeMetrics a = episode(true, 1, 0.1, 1, 10);
  a.agents[0].steps_before_arrival = 100;
  a.filtered_steps = 10;
  common::EpisodeMetrics b = episode(false, 1, 0.1, 1, 10);
  b.agents[0].steps_before_arrival = 200;
  b.filtered_steps = 100;
  ScenarioEvaluation s;
  s.scenario = "toy";
  s.num_agents = 1;
  s.policies.push_back(named("p", result({a, b})));
  const std::vector<ScenarioEvaluation> all = {s};
  const std::vector<ReportRow> rows = build_report(all);
  EXPECT_DOUBLE_EQ(rows[0].filtered_rate, (0.1 + 0.5) / 2);
  EXPECT_NE(format_markdown(rows).find("| 0.3000 | - |"), std::string::npos) << format_markdown(rows);
  EXPECT_NE(format_csv(rows).find(",0.3,,"), std::string::npos) << format_csv(rows);
  EXPECT_NE(format_json(rows).find("\"filtered_rate\": 0.3,"), std::string::npos) << format_json(rows);
  EXPECT_NE(format_episodes_csv(all).find(",10\n"), std::string::npos) << format_episodes_csv(all);
}

TEST(MethodTableTest, MethodIsThePolicyNameWithoutItsSeedSuffix) {
  EXPECT_EQ(method_of("mact_s1"), "mact");
  EXPECT_EQ(method_of("mact_s12"), "mact");
  EXPECT_EQ(method_of("x_s1_s2"), "x_s1");
  EXPECT_EQ(method_of("apf"), "apf");
  EXPECT_EQ(method_of("sac_s"), "sac_s");
  EXPECT_EQ(method_of("sac_sx"), "sac_sx");
  EXPECT_EQ(method_of("_s1"), "_s1");
}

ReportRow row(const std::string& scenario, const std::string& policy, int agents, double success,
              double danger, double danger_agents, double danger_obstacles, double collisions,
              double not_arrived, double near_misses, int common, double extra_distance,
              double extra_steps) {
  ReportRow r;
  r.scenario = scenario;
  r.policy = policy;
  r.num_agents = agents;
  r.episodes = 20;
  r.success_rate = success;
  r.danger_rate = danger;
  r.danger_rate_agents = danger_agents;
  r.danger_rate_obstacles = danger_obstacles;
  r.collisions = collisions;
  r.not_arrived = not_arrived;
  r.near_misses = near_misses;
  r.common_episodes = common;
  r.extra_distance = extra_distance;
  r.extra_steps = extra_steps;
  return r;
}

// Table 1 from a small fixture: three MACT seeds interleaved with other
// methods, a single-seed method named with its seed, and a scenario without a
// common solved episode (NaN time and distance).
TEST(MethodTableTest, TableOneGroupsSeedsWithMeanAndSpread) {
  const double nan = std::nan("");
  std::vector<ReportRow> rows = {
      row("scenario_5", "apf", 5, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 14, 0.212, 136.6),
      row("scenario_5", "mact_s1", 5, 0.9, 0.02, 0.015, 0.005, 3.0, 0.1, 0.05, 14, 0.100, 80.0),
      row("scenario_5", "sac_s2", 5, 1.0, 0.0125, 0.01, 0.0025, 2.0, 0.0, 0.0, 14, 0.140, 70.0),
      row("scenario_5", "mact_s2", 5, 1.0, 0.01, 0.005, 0.005, 1.0, 0.0, 0.0, 14, 0.130, 90.0),
      row("scenario_5", "mact_s3", 5, 0.8, 0.06, 0.04, 0.02, 5.0, 0.2, 0.1, 14, 0.160, 100.0),
      row("scenario_10", "orca", 10, 0.95, 0.0, 0.0, 0.0, 0.0, 0.05, 0.0, 0, nan, nan),
      row("scenario_10", "mact_s1", 10, 0.5, 0.1, 0.07, 0.03, 20.0, 1.5, 0.25, 0, nan, nan),
      row("scenario_10", "mact_s2", 10, 0.7, 0.05, 0.03, 0.02, 12.0, 0.5, 0.25, 0, nan, nan),
  };
  const std::pair<std::size_t, char> hashed[] = {{1, 'a'}, {2, 'b'}, {3, '1'}, {4, '2'}, {6, '3'}, {7, '4'}};
  for (const auto& [index, digit] : hashed) rows[index].policy_sha256 = std::string(64, digit);
  const std::vector<MethodRow> methods = build_method_table(rows);
  ASSERT_EQ(methods.size(), 5U);
  const MethodRow& mact = methods[1];
  EXPECT_EQ(mact.method, "mact");
  EXPECT_EQ(mact.scenario, "scenario_5");
  EXPECT_EQ(mact.seeds, 3);
  EXPECT_NEAR(mact.success_rate.mean, 0.9, 1e-12);
  EXPECT_EQ(mact.success_rate.min, 0.8);
  EXPECT_EQ(mact.success_rate.max, 1.0);
  EXPECT_NEAR(mact.collisions.mean, 3.0, 1e-12);
  EXPECT_NEAR(mact.extra_distance.mean, 0.13, 1e-12);
  EXPECT_EQ(methods[4].seeds, 2);  // scenario_10's mact: its own group

  const std::string table = format_method_markdown(methods);
  const std::string expected =
      "| agents | method | seeds | success | danger-state rate | danger with agents / obstacles | "
      "collisions / episode | not arrived / episode (within 5 cm) | extra distance (m) | extra steps "
      "| common episodes | policy files (sha256) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
      "| 5 | apf | 1 | 100% | 0.00% | 0.00% / 0.00% | 0.0 | 0.00 (0.00) | 0.212 | 136.6 | 14 | - |\n"
      "| 5 | mact | 3 | 90% (80%..100%) | 3.00% (1.00%..6.00%) | 2.00% / 1.00% | 3.0 (1.0..5.0) | "
      "0.10 (0.05) | 0.130 (0.100..0.160) | 90.0 | 14 | mact_s1 aaaaaaaaaaaa, mact_s2 111111111111, "
      "mact_s3 222222222222 |\n"
      "| 5 | sac | 1 | 100% | 1.25% | 1.00% / 0.25% | 2.0 | 0.00 (0.00) | 0.140 | 70.0 | 14 | "
      "sac_s2 bbbbbbbbbbbb |\n"
      "| 10 | orca | 1 | 95% | 0.00% | 0.00% / 0.00% | 0.0 | 0.05 (0.00) | n/a | n/a | 0 | - |\n"
      "| 10 | mact | 2 | 60% (50%..70%) | 7.50% (5.00%..10.00%) | 5.00% / 2.50% | 16.0 (12.0..20.0) | "
      "1.00 (0.25) | n/a | n/a | 0 | mact_s1 333333333333, mact_s2 444444444444 |\n";
  EXPECT_EQ(table, expected);
}

// A trajectory figure of `panels` policies on a 2-agent arena with one obstacle.
TrajectoryPlot trajectory_plot(int panels) {
  TrajectoryPlot plot;
  plot.title = "scenario_10, evaluation seed #0";
  plot.png_path = "out/trajectory.png";
  plot.num_agents = 2;
  plot.starts = {{-1.0, 0.0}, {1.0, 0.0}};
  plot.goals = {{1.0, 0.0}, {-1.0, 0.0}};
  plot.obstacles = {common::Obstacle{0.0, 0.5, 0.1}};
  plot.half_size = 1.5;
  for (int p = 0; p < panels; ++p) {
    plot.policy_names.push_back("policy_" + std::to_string(p) + " (success, 200 steps, 0 coll.)");
    plot.csv_paths.push_back("out/trajectory_" + std::to_string(p) + ".csv");
  }
  return plot;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(TrajectoryFigureTest, LayoutHasAtMostFourColumns) {
  const TrajectoryLayout one = trajectory_layout(1);
  EXPECT_EQ(one.columns, 1);
  EXPECT_EQ(one.rows, 1);
  const TrajectoryLayout four = trajectory_layout(4);
  EXPECT_EQ(four.columns, 4);
  EXPECT_EQ(four.rows, 1);
  const TrajectoryLayout five = trajectory_layout(5);
  EXPECT_EQ(five.columns, 4);
  EXPECT_EQ(five.rows, 2);
  const TrajectoryLayout eight = trajectory_layout(8);
  EXPECT_EQ(eight.columns, 4);
  EXPECT_EQ(eight.rows, 2);
  const TrajectoryLayout nine = trajectory_layout(9);
  EXPECT_EQ(nine.rows, 3);
  EXPECT_EQ(nine.width, 4 * 420);
  EXPECT_EQ(nine.height, 3 * 460);
}

TEST(TrajectoryFigureTest, ElevenPanelsMakeFourColumnsInThreeRows) {
  const TrajectoryLayout layout = trajectory_layout(11);
  EXPECT_EQ(layout.columns, 4);
  EXPECT_EQ(layout.rows, 3);
  EXPECT_EQ(layout.width, 1680);
  EXPECT_EQ(layout.height, 1380);
  const std::string script = format_gnuplot_script(trajectory_plot(11));
  EXPECT_EQ(count(script, "set terminal pngcairo size 1680,1380 "), 1U) << script;
  EXPECT_EQ(count(script, "set multiplot layout 3,4 rowsfirst title 'scenario_10, evaluation seed #0'"),
            1U);
  // One titled panel per policy, in order.
  EXPECT_EQ(count(script, "\nplot for [i=0:1] "), 11U);
  EXPECT_EQ(count(script, "\nset title 'policy_"), 11U);
  EXPECT_LT(script.find("set title 'policy_0 (success, 200 steps, 0 coll.)'"),
            script.find("set title 'policy_10 (success, 200 steps, 0 coll.)'"));
  EXPECT_EQ(count(script, "unset multiplot"), 1U);
}

TEST(TrajectoryFigureTest, ThreePanelsMakeOneRow) {
  const TrajectoryLayout layout = trajectory_layout(3);
  EXPECT_EQ(layout.columns, 3);
  EXPECT_EQ(layout.rows, 1);
  EXPECT_EQ(layout.width, 1260);
  EXPECT_EQ(layout.height, 460);
  const std::string script = format_gnuplot_script(trajectory_plot(3));
  EXPECT_EQ(count(script, "set terminal pngcairo size 1260,460 "), 1U) << script;
  EXPECT_EQ(count(script, "set multiplot layout 1,3 rowsfirst "), 1U);
  EXPECT_EQ(count(script, "\nplot for [i=0:1] "), 3U);
}

TEST(BaselinesConfigTest, TheShippedFileLoadsAndUnknownKeysAreRefused) {
  const common::BaselinesConfig config = common::load_baselines_config("deploy/configs/baselines.yaml");
  EXPECT_DOUBLE_EQ(config.orca.time_horizon, 2.0);
  EXPECT_DOUBLE_EQ(config.apf.tangential_ratio, 0.5);
  EXPECT_THROW(common::load_baselines_config("deploy/configs/scenario_5.yaml"), common::ConfigError);
}

}  // namespace
}  // namespace mact::actor
