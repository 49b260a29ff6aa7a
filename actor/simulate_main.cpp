// mact_simulate: runs the go-to-goal controller in the arena simulator for N
// episodes and prints per-episode metrics and a summary. A smoke test of the
// simulator and a reference point for the learned policies.

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <vector>

#include "common/sim/arena.h"
#include "common/sim/go_to_goal.h"
#include "common/sim/scenario_config.h"
#include "common/util/config_error.h"
#include "common/util/rng.h"

namespace {

std::atomic<bool> g_stop{false};

void on_signal(int) { g_stop.store(true); }

struct Totals {
  int episodes = 0;
  int successes = 0;
  long long env_steps = 0;
  long long collisions = 0;
  double danger_rate_sum = 0.0;
  double extra_distance_sum = 0.0;
  double extra_steps_sum = 0.0;
  int arrived_agents = 0;
  double return_sum = 0.0;
};

int run(const std::string& config_path, int episodes, std::uint64_t seed,
        const std::string& csv_path) {
  using mact::common::Arena;
  const mact::common::ScenarioConfig config = mact::common::load_scenario_config(config_path);
  Arena arena(config);
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) throw mact::common::ConfigError("--csv " + csv_path + ": cannot open for writing");
    csv << "episode,seed,success,steps,arrived,collisions,danger_rate,mean_path_length,"
           "mean_extra_distance,mean_extra_steps,mean_return,last_arrival_time\n";
  }
  std::printf("scenario %s: %d agents, %zu obstacles, obs dim %d (spec hash %016llx)\n",
              config_path.c_str(), arena.num_agents(), arena.obstacles().size(), arena.obs_dim(),
              static_cast<unsigned long long>(arena.obs_spec().hash()));
  std::printf("%7s %20s %7s %6s %7s %5s %7s %9s %9s %8s %8s\n", "episode", "seed", "success",
              "steps", "arrived", "coll", "danger", "path_m", "extra_m", "extra_st", "return");

  std::vector<float> actions(static_cast<std::size_t>(arena.num_agents()) * Arena::kActionDim);
  Totals totals;
  double sim_seconds = 0.0;
  for (int e = 0; e < episodes && !g_stop.load(); ++e) {
    const std::uint64_t episode_seed = mact::common::derive_seed(seed, static_cast<std::uint64_t>(e));
    arena.reset(episode_seed);
    const auto t0 = std::chrono::steady_clock::now();
    while (!arena.done() && !g_stop.load()) {
      for (int i = 0; i < arena.num_agents(); ++i) {
        const auto a = mact::common::go_to_goal(arena.agent_kinematics(i), arena.goal(i));
        actions[2 * static_cast<std::size_t>(i)] = a[0];
        actions[2 * static_cast<std::size_t>(i) + 1] = a[1];
      }
      arena.step(actions.data());
    }
    sim_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!arena.done()) break;  // interrupted mid-episode: not counted
    const mact::common::EpisodeMetrics m = arena.metrics();
    std::printf("%7d %20llu %7s %6d %4d/%-2d %5d %7.4f %9.3f %9.3f %8.1f %8.2f\n", e,
                static_cast<unsigned long long>(episode_seed), m.success ? "yes" : "no", m.steps,
                m.num_arrived, arena.num_agents(), m.collisions, m.danger_rate, m.mean_path_length,
                m.mean_extra_distance, m.mean_extra_steps, m.mean_return);
    if (csv.is_open()) {
      csv << e << ',' << episode_seed << ',' << (m.success ? 1 : 0) << ',' << m.steps << ','
          << m.num_arrived << ',' << m.collisions << ',' << m.danger_rate << ','
          << m.mean_path_length << ',' << m.mean_extra_distance << ',' << m.mean_extra_steps
          << ',' << m.mean_return << ',' << m.last_arrival_time << '\n';
    }
    ++totals.episodes;
    totals.successes += m.success ? 1 : 0;
    totals.env_steps += m.steps;
    totals.collisions += m.collisions;
    totals.danger_rate_sum += m.danger_rate;
    totals.return_sum += m.mean_return;
    for (const auto& agent : m.agents) {
      if (!agent.arrived) continue;
      ++totals.arrived_agents;
      totals.extra_distance_sum += agent.extra_distance;
      totals.extra_steps_sum += agent.extra_steps;
    }
  }
  if (totals.episodes == 0) {
    std::printf("no episode completed\n");
    return g_stop.load() ? 130 : 0;
  }
  const double n = totals.episodes;
  const double arrived = totals.arrived_agents > 0 ? totals.arrived_agents : 1.0;
  std::printf("\nsummary over %d episodes (go-to-goal controller, ignores others and obstacles)\n",
              totals.episodes);
  std::printf("  success rate            %.3f (%d/%d)\n", totals.successes / n, totals.successes,
              totals.episodes);
  std::printf("  danger-state rate       %.4f (mean over episodes)\n", totals.danger_rate_sum / n);
  std::printf("  collisions per episode  %.2f\n", static_cast<double>(totals.collisions) / n);
  std::printf("  extra distance          %.3f m (mean over %d arrived agents)\n",
              totals.extra_distance_sum / arrived, totals.arrived_agents);
  std::printf("  extra steps             %.1f (mean over arrived agents)\n",
              totals.extra_steps_sum / arrived);
  std::printf("  return per agent        %.2f\n", totals.return_sum / n);
  std::printf("  env steps/s             %.0f (%lld steps in %.3f s, controller included)\n",
              static_cast<double>(totals.env_steps) / sim_seconds, totals.env_steps, sim_seconds);
  return g_stop.load() ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs the go-to-goal controller in the MACT arena simulator and prints metrics."};
  std::string config_path = "deploy/configs/scenario_10.yaml";
  int episodes = 10;
  std::uint64_t seed = 1;
  std::string csv_path;
  app.add_option("--config", config_path, "scenario YAML")->capture_default_str();
  app.add_option("--episodes", episodes, "number of episodes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "base seed; episode k uses derive_seed(seed, k)")
      ->capture_default_str();
  app.add_option("--csv", csv_path, "write per-episode metrics to this CSV file");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return run(config_path, episodes, seed, csv_path);
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_simulate: " << e.what() << std::endl;
    return 2;
  }
}
