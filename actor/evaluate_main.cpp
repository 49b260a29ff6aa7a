// mact_evaluate: runs policies (APF, ORCA, go-to-goal, learned SAC/MACT
// policy files) through the evaluation protocol on one or more scenarios and
// writes the comparison table (screen, CSV, JSON, Markdown), the same grouped
// by method over training seeds (methods.md: Table 1's rows, policies named
// <method>_s<seed>), optionally with trajectory plots of one evaluation seed
// (the paper's Fig. 4).

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "actor/evaluation_report.h"
#include "common/baselines/baselines_config.h"
#include "common/policy/policy_factory.h"
#include "common/rollout/evaluation.h"
#include "common/sim/arena.h"
#include "common/sim/scenario_config.h"
#include "common/util/config_error.h"
#include "common/util/sha256.h"

namespace {

using mact::common::ConfigError;
using mact::common::PolicySpec;

// Made only once there is something to write, so a bad --policy leaves no folder.
void make_output_dir(const std::string& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) throw ConfigError("--out " + out_dir + ": " + error.message());
}

std::string scenario_name(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

void write_trajectories(const std::string& out_dir, const std::string& name,
                        const mact::common::ScenarioConfig& scenario,
                        const std::vector<PolicySpec>& specs,
                        const mact::common::BaselinesConfig& baselines, int seed_index) {
  const std::uint64_t seed =
      mact::common::evaluation_seeds(seed_index + 1)[static_cast<std::size_t>(seed_index)];
  mact::actor::TrajectoryPlot plot;
  plot.title = name + ", evaluation seed #" + std::to_string(seed_index);
  plot.png_path = out_dir + "/trajectory_" + name + ".png";
  {
    mact::common::Arena arena(scenario);
    arena.reset(seed);
    plot.num_agents = arena.episode_agents();
    for (int i = 0; i < arena.episode_agents(); ++i) {
      plot.starts.push_back(arena.start(i));
      plot.goals.push_back(arena.goal(i));
    }
    plot.obstacles = arena.obstacles();
    plot.half_size = arena.arena_half_size();
  }
  for (const PolicySpec& spec : specs) {
    const std::unique_ptr<mact::common::Policy> policy =
        mact::common::make_policy(spec, scenario, baselines);
    mact::common::EpisodeMetrics metrics;
    const mact::common::Trajectory trajectory =
        mact::common::record_trajectory(scenario, *policy, seed, &metrics);
    const std::string csv = out_dir + "/trajectory_" + name + "_" + spec.name + ".csv";
    mact::actor::write_text_file(csv, mact::actor::format_trajectory_csv(trajectory));
    plot.policy_names.push_back(spec.name + (metrics.success ? " (success, " : " (failed, ") +
                                std::to_string(metrics.steps) + " steps, " +
                                std::to_string(metrics.collisions) + " coll.)");
    plot.csv_paths.push_back(csv);
    std::printf("trajectory %s %s: seed %llu, %s, %d steps -> %s\n", name.c_str(), spec.name.c_str(),
                static_cast<unsigned long long>(seed), metrics.success ? "success" : "failed",
                metrics.steps, csv.c_str());
  }
  const std::string script = out_dir + "/trajectory_" + name + ".gp";
  mact::actor::write_text_file(script, mact::actor::format_gnuplot_script(plot));
  const std::string command = "gnuplot '" + script + "'";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "mact_evaluate: gnuplot failed on %s (is gnuplot installed?)\n",
                 script.c_str());
  } else {
    std::printf("plot %s\n", plot.png_path.c_str());
  }
}

int run(const std::vector<std::string>& policy_texts, const std::vector<std::string>& scenario_paths,
        int episodes, const std::string& out_dir, const std::string& baselines_path,
        std::optional<int> trajectory_index, int parallel) {
  std::vector<PolicySpec> specs;
  for (const std::string& text : policy_texts) specs.push_back(mact::common::parse_policy_spec(text));
  for (std::size_t i = 0; i < specs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (specs[i].name == specs[j].name) throw ConfigError("--policy " + specs[i].name + " given twice");
    }
  }
  const mact::common::BaselinesConfig baselines =
      baselines_path.empty() ? mact::common::BaselinesConfig{}
                             : mact::common::load_baselines_config(baselines_path);

  // What each row was made by: the SHA-256 of every policy file, hashed once
  // it has loaded (so a bad file is reported by the loader).
  std::vector<std::string> sha256(specs.size());

  const std::vector<std::uint64_t> seeds = mact::common::evaluation_seeds(episodes);
  std::vector<mact::actor::ScenarioEvaluation> evaluations;
  const auto start = std::chrono::steady_clock::now();
  for (const std::string& path : scenario_paths) {
    const mact::common::ScenarioConfig scenario = mact::common::load_scenario_config(path);
    mact::actor::ScenarioEvaluation evaluation;
    evaluation.scenario = scenario_name(path);
    std::printf("scenario %s = %s: %s\n", evaluation.scenario.c_str(), path.c_str(),
                mact::common::describe_arena(scenario).c_str());
    evaluation.num_agents = scenario.agents.num_agents;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const PolicySpec& spec = specs[i];
      const std::unique_ptr<mact::common::Policy> policy =
          mact::common::make_policy(spec, scenario, baselines);
      if (!spec.file.empty() && sha256[i].empty()) sha256[i] = mact::common::sha256_file_hex(spec.file);
      const auto t0 = std::chrono::steady_clock::now();
      mact::actor::PolicyEvaluation result;
      result.policy = spec.name;
      result.policy_file = spec.file;
      result.policy_sha256 = sha256[i];
      result.result = mact::common::evaluate(scenario, *policy, seeds, parallel);
      result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%s / %s: %d episodes, success %.3f, %.1f s\n", evaluation.scenario.c_str(),
                  spec.name.c_str(), episodes, result.result.summary.success_rate, result.wall_seconds);
      std::fflush(stdout);
      evaluation.policies.push_back(std::move(result));
    }
    if (trajectory_index) {
      make_output_dir(out_dir);
      write_trajectories(out_dir, evaluation.scenario, scenario, specs, baselines, *trajectory_index);
    }
    evaluations.push_back(std::move(evaluation));
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<mact::actor::ReportRow> rows = mact::actor::build_report(evaluations);
  std::printf("\n%s", mact::actor::format_table(rows).c_str());
  std::printf("evaluation seeds: the first %d of common::evaluation_seeds (base 0x%llx); total %.1f s\n",
              episodes, static_cast<unsigned long long>(mact::common::kEvaluationSeedBase), total);
  make_output_dir(out_dir);
  mact::actor::write_text_file(out_dir + "/results.csv", mact::actor::format_csv(rows));
  mact::actor::write_text_file(out_dir + "/results.json", mact::actor::format_json(rows));
  mact::actor::write_text_file(out_dir + "/results.md", mact::actor::format_markdown(rows));
  mact::actor::write_text_file(out_dir + "/episodes.csv", mact::actor::format_episodes_csv(evaluations));
  const std::vector<mact::actor::MethodRow> methods = mact::actor::build_method_table(rows);
  mact::actor::write_text_file(out_dir + "/methods.md", mact::actor::format_method_markdown(methods));
  std::printf("wrote %s/results.{csv,json,md}, episodes.csv and methods.md\n", out_dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Evaluates policies with the MACT evaluation protocol (fixed evaluation seeds, stop mode) "
      "and writes a comparison table. Time and distance are compared only over the episodes that "
      "every given policy solved."};
  std::vector<std::string> policies;
  std::vector<std::string> scenarios;
  int episodes = 50;
  std::string out_dir = "runs/evaluate";
  std::string baselines_path = "deploy/configs/baselines.yaml";
  int trajectory = -1;
  int parallel = 16;
  app.add_option("--policy", policies,
                 "NAME[=FILE], repeatable: apf, orca, go_to_goal, or NAME=FILE for a GaussianPolicy "
                 "file saved by mact_train (policy.bin), e.g. sac=runs/sac/policy.bin")
      ->required();
  app.add_option("--scenario", scenarios, "scenario YAML, repeatable")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--episodes", episodes, "episodes (evaluation seeds) per policy and scenario")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--out", out_dir, "output folder")->capture_default_str();
  app.add_option("--baselines", baselines_path, "APF/ORCA parameter YAML ('' for the defaults)")
      ->capture_default_str();
  app.add_option("--trajectory", trajectory,
                 "also record this evaluation seed (an index into the evaluation seeds, 0 = first) "
                 "for every policy: trajectory CSVs and a gnuplot PNG per scenario")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--parallel", parallel, "arenas stepped as one batch")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    return run(policies, scenarios, episodes, out_dir, baselines_path,
               trajectory >= 0 ? std::optional<int>(trajectory) : std::nullopt, parallel);
  } catch (const ConfigError& e) {
    std::cerr << "mact_evaluate: " << e.what() << std::endl;
    return 2;
  }
}
