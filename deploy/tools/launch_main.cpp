// mact_launch: starts a local MACT cluster (learner, discriminator, N actors)
// from a cluster YAML, supervises it and stops it in order on Ctrl-C; a staged
// training config runs as one cluster per stage (deploy/tools/cluster_stages.h).
// See docs/CLUSTER.md, "Launcher".
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>

#include "common/util/config_error.h"
#include "common/dds/profiles.h"
#include "deploy/tools/cluster_launcher.h"
#include "deploy/tools/cluster_stages.h"
#include "deploy/tools/monitor.h"

namespace {

std::atomic<bool> g_stop_requested{false};
std::atomic<bool> g_hurry{false};
static_assert(std::atomic<bool>::is_always_lock_free, "used from a signal handler");

// Only sets flags: the main loop polls them. A second signal cuts the stop
// graces short.
void on_signal(int) {
  if (g_stop_requested.exchange(true)) g_hurry.store(true);
}

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
}

struct Overrides {
  std::string bin_dir, output_dir;
  int domain = -1, actors = -1;
  std::int64_t seed = -1;
};

void apply(const Overrides& o, mact::launch::ClusterConfig& config) {
  if (!o.bin_dir.empty()) config.bin_dir = o.bin_dir;
  if (!o.output_dir.empty()) config.output_dir = o.output_dir;
  if (o.domain >= 0) config.domain = o.domain;
  if (o.actors >= 0) config.actor_count = o.actors;
  if (o.seed >= 0) config.seed = o.seed;
  config.validate();
}

void print_commands(const mact::launch::ClusterConfig& config) {
  for (const mact::launch::ChildPlan& plan : mact::launch::plan_children(config)) {
    std::cout << plan.spec.name << ":";
    for (const std::string& arg : plan.spec.argv) std::cout << " " << arg;
    std::cout << "  > " << plan.spec.log_path;
    if (!plan.spec.cpus.empty()) std::cout << "  (cpus " << mact::process::cpu_list(plan.spec.cpus) << ")";
    if (plan.spec.idle_priority) std::cout << "  (SCHED_IDLE)";
    std::cout << "\n";
  }
}

void print_stage_commands(const mact::launch::StagedClusterPlan& plan) {
  for (int k = 0; k < plan.num_stages(); ++k) {
    const std::string& init = plan.training.stages[static_cast<std::size_t>(k)].config.init_checkpoint;
    std::cout << plan.label(k) << ": " << plan.config_path(k) << " (written when the stage starts"
              << (init.empty() ? std::string() : "; init_checkpoint " + init) << ")\n";
    print_commands(plan.clusters[static_cast<std::size_t>(k)]);
  }
}

// PROGRESS HOOK: the live progress line, the cluster as its DDS domain shows
// it. One monitor per cluster run: a stage's learner and actors start their
// counts afresh.
void show_progress(mact::launch::ClusterLauncher& launcher, std::unique_ptr<mact::launch::Monitor>& monitor,
                   std::uint32_t domain) {
  monitor.reset();
  monitor = std::make_unique<mact::launch::Monitor>(domain, "mact/");
  launcher.set_progress_hook([&monitor](const mact::launch::ClusterStatus& status) {
    monitor->poll();
    spdlog::info("{} | {}", mact::launch::default_progress_line(status),
                 monitor->state().progress_line(std::chrono::steady_clock::now()));
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_launch: run a local MACT cluster (learner, discriminator, actors) as child\n"
               "processes. Logs go to <output_dir>/logs/<child>.log; a child that dies is\n"
               "reported and restarted as the config says. Ctrl-C (SIGINT/SIGTERM) stops the\n"
               "actors, then the discriminator, the learner last; a second Ctrl-C kills at once.\n"
               "When the learner's training config has stages, the cluster runs once per stage\n"
               "(<output_dir>/<k>_<name>/), each from the previous stage's checkpoint."};
  std::string config_path = "deploy/configs/cluster_10.yaml";
  Overrides o;
  std::string from_stage;
  bool print_only = false;
  app.add_option("-c,--config", config_path, "cluster YAML")->capture_default_str();
  app.add_option("--bin-dir", o.bin_dir, "override: bin_dir (the build folder)");
  app.add_option("-o,--output-dir", o.output_dir, "override: output_dir");
  app.add_option("--domain", o.domain, "override: DDS domain id (0..232)");
  app.add_option("--actors", o.actors, "override: actors.count");
  app.add_option("-s,--seed", o.seed, "override: seed, the run seed given to every child (>= 0)");
  app.add_option("--from-stage", from_stage,
                 "staged training config: start at this stage (the earlier ones' curve.csv and "
                 "checkpoint.bin must be in their folders; it resumes from its own "
                 "learner_checkpoint.bin if there is one)");
  app.add_flag("--print-commands", print_only, "print each child's command line (each stage's) and exit");
  CLI11_PARSE(app, argc, argv);

  try {
    mact::launch::ClusterConfig config = mact::launch::load_cluster_config(config_path);
    apply(o, config);
    const auto domain = static_cast<std::uint32_t>(config.domain);
    std::unique_ptr<mact::launch::Monitor> monitor;
    if (mact::launch::cluster_has_stages(config)) {
      mact::launch::StagedClusterRun staged(mact::launch::plan_cluster_stages(config));
      if (!from_stage.empty()) staged.plan().training.stage_index(from_stage);  // names the stages if unknown
      if (print_only) {
        print_stage_commands(staged.plan());
        return 0;
      }
      install_signal_handlers();
      mact::common::dds::load_profiles(mact::common::dds::default_profiles_path());
      staged.set_stage_setup([&monitor, domain](mact::launch::ClusterLauncher& launcher, int) {
        show_progress(launcher, monitor, domain);
      });
      return staged.run(from_stage, g_stop_requested, g_hurry);
    }
    if (!from_stage.empty()) {
      throw mact::common::ConfigError("--from-stage " + from_stage + ": " + config.learner.config +
                                      " (learner.config) has no stages");
    }
    if (print_only) {
      print_commands(config);
      return 0;
    }
    install_signal_handlers();
    mact::launch::ClusterLauncher launcher(config);
    mact::common::dds::load_profiles(mact::common::dds::default_profiles_path());
    show_progress(launcher, monitor, domain);
    launcher.start();
    return launcher.run(g_stop_requested, g_hurry).exit_code();
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_launch: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_launch: error: " << e.what() << std::endl;
    return 1;
  }
}
