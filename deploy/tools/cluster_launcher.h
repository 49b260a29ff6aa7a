#pragma once
/// Runs a local cluster: starts the children of a ClusterConfig, reports and
/// restarts those that die, and stops them all in order (actors, then the
/// discriminator, the learner last) when asked. See docs/CLUSTER.md, "Launcher".

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "common/process/supervisor.h"
#include "deploy/tools/cluster_config.h"

namespace mact::launch {

/// What the progress hook is given, about once a second.
struct ClusterStatus {
  /// The stage running ("stage 2/2 stage2"; docs/CLUSTER.md, "Training
  /// stages"), "" when the training config has no stages.
  std::string stage;
  std::chrono::seconds elapsed{0};
  int children = 0;
  int running = 0;
  int restarts = 0;
  std::vector<process::ChildInfo> details;
};

/// "cluster: 4/4 running, 0 restarts, up 12 s" (the default progress line),
/// after "stage 2/2 stage2 | " in a staged run.
std::string default_progress_line(const ClusterStatus& status);

/// How ClusterLauncher::run() ended.
struct ClusterRunResult {
  /// A stop was requested (Ctrl-C) before the learner ended by itself.
  bool stop_requested = false;
  /// The learner exited 0 by itself (its env-step budget).
  bool learner_finished = false;
  /// Children other than the learner that failed for good while it ran
  /// (gave up after their restarts, or failed with restart.policy never), in
  /// start order.
  std::vector<std::string> failed;

  /// main's exit code: 1 if the learner failed (ended by itself, not with
  /// exit code 0), else 0.
  int exit_code() const { return stop_requested || learner_finished ? 0 : 1; }
};

class ClusterLauncher {
 public:
  /// Called about once a second from run()'s loop (the main thread).
  using ProgressHook = std::function<void(const ClusterStatus&)>;

  /// `config` must be validated (load_cluster_config does). Starts nothing.
  explicit ClusterLauncher(ClusterConfig config);

  /// Replaces the default progress line (spdlog info of default_progress_line).
  void set_progress_hook(ProgressHook hook) { progress_hook_ = std::move(hook); }
  /// ClusterStatus::stage of every status from now on ("stage 2/2 stage2").
  void set_stage_label(std::string label) { stage_label_ = std::move(label); }

  /// Starts every child (creates <output_dir>/logs). If one cannot be started,
  /// stops those already started and throws std::runtime_error naming it.
  void start();

  /// Polls the children (10 times a second) until `stop_requested` becomes
  /// true or the learner has ended for good (exited 0, or failed with no
  /// restarts left); then stops every child in order. `hurry` (a second
  /// Ctrl-C) cuts the stop graces short. Returns how it ended
  /// (ClusterRunResult::exit_code() is main's exit code).
  ClusterRunResult run(const std::atomic<bool>& stop_requested, const std::atomic<bool>& hurry);

  ClusterStatus status() const;

 private:
  void stop_children(const std::atomic<bool>* hurry);

  ClusterConfig config_;
  std::vector<ChildPlan> plans_;
  process::Supervisor supervisor_;
  ProgressHook progress_hook_;
  std::string stage_label_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace mact::launch
