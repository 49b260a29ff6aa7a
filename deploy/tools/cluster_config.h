#pragma once
/// The cluster YAML read by mact_launch (deploy/configs/cluster_*.yaml; keys in
/// docs/CLUSTER.md, "Launcher") and the children it describes.
///
/// Relative paths (bin_dir, output_dir, each role's config and program) are
/// relative to the folder mact_launch runs in, not to the YAML file: the
/// children run there too and get the paths as written.

#include <cstdint>
#include <string>
#include <vector>

#include "common/process/child_process.h"
#include "common/process/supervisor.h"

namespace mact::launch {

/// One kind of child: learner, discriminator or actor.
struct RoleConfig {
  /// The role's own YAML, passed with flags.config; required.
  std::string config;
  /// The executable, relative to bin_dir (or absolute).
  std::string program;
  /// Appended to the child's argv after the launcher's own flags.
  std::vector<std::string> extra_args;
  /// stop_all() waits this long after SIGINT before SIGTERM; seconds, >= 0.
  double stop_grace_seconds = 5.0;
  /// Linux: the CPUs the role's processes may run on (each in [0, 1023],
  /// no repeats); empty (the default): the launcher's own set.
  std::vector<int> cpus;
  /// Linux: the role's processes run under SCHED_IDLE (process::ProcessSpec::
  /// idle_priority): only on CPU time nothing else wants. cluster_10.yaml
  /// sets it for the discriminator (docs/BENCHMARKS.md, "Learner updates/s";
  /// experiments/cluster_10_clocked.yaml does not: docs/RESULTS.md section 32).
  bool idle_priority = false;
};

/// The command-line flags the children are given. Empty: the flag (and its
/// value) is left out.
struct ChildFlags {
  std::string config = "-c";
  std::string domain = "--domain";
  std::string output_dir = "-o";  ///< learner only
  std::string actor_id = "--actor-id";
  std::string seed = "--seed";  ///< every child, when ClusterConfig::seed >= 0
  /// learner only, with pin_learner: the CPUs of its update's helper thread
  std::string helper_cpus = "--helper-cpus";
};

struct ClusterConfig {
  /// The YAML this came from ("" when built in code); names it in messages.
  std::string source;
  /// Where learner/, discriminator/ and actor/ (the build tree) are.
  std::string bin_dir = "build";
  /// Run folder: the learner's output (-o) and logs/<child>.log.
  std::string output_dir = "runs/cluster";
  /// DDS domain id, in [0, 232].
  int domain = 0;
  /// The run seed given to every child (flags.seed), >= 0; -1 (the default):
  /// none given, each child reads its config's own `seed`.
  std::int64_t seed = -1;

  RoleConfig learner{"", "learner/mact_learner", {}, 30.0, {}};
  RoleConfig discriminator{"", "discriminator/mact_discriminator", {}, 5.0, {}};
  bool discriminator_enabled = true;
  RoleConfig actor{"", "actor/mact_actor", {}, 5.0, {}};
  /// Actors started, with ids 1..actor_count; in [0, 256].
  int actor_count = 1;

  process::RestartPolicy restart_policy = process::RestartPolicy::kOnFailure;
  /// Per child, over the run; >= 0.
  int max_restarts = 3;
  /// Before the first restart of a child; doubled for each further one, up to
  /// max_backoff_seconds. Seconds, >= 0.
  double backoff_seconds = 1.0;
  double max_backoff_seconds = 30.0;
  /// After SIGTERM, before SIGKILL, for every child; seconds, >= 0.
  double terminate_grace_seconds = 5.0;
  /// The learner alone on one CPU (the highest the launcher may use), every
  /// other child on the rest; a role's own `cpus` wins. With one CPU: no
  /// pinning. On 2 cores it takes the hot swap's p99 from ~5 ms to 1.6-3.1 ms
  /// (docs/BENCHMARKS.md, "Hot swap"). The learner's update helper thread
  /// (service.update_threads) goes on the rest too (flags.helper_cpus), unless
  /// the learner's `cpus` are given.
  bool pin_learner = false;

  ChildFlags flags;

  /// Throws common::ConfigError naming the file, field and value.
  void validate() const;
};

/// Reads and validates a cluster YAML; unknown keys are errors. Throws
/// common::ConfigError naming the file and the field.
ClusterConfig load_cluster_config(const std::string& path);

/// A child to start: what to run and how to supervise it.
struct ChildPlan {
  process::ProcessSpec spec;
  process::SupervisedOptions options;
};

/// Every child of the cluster, in start order: learner, discriminator (if
/// enabled), actor_1..actor_N, each with its log in <output_dir>/logs/<name>.log.
/// Stop order: actors first, then the discriminator, the learner last.
/// The one place the children's argv is built:
///   <bin_dir>/<learner.program> -c <learner.config> --domain D [--seed S] -o <output_dir>
///       [--helper-cpus REST] <extra_args>
///   <bin_dir>/<discriminator.program> -c <config> --domain D [--seed S] <extra_args>
///   <bin_dir>/<actor.program> -c <config> --domain D [--seed S] --actor-id K <extra_args>
/// `cpus`: the CPUs the children may be given (pin_learner); the default is
/// the launcher's own set (sched_getaffinity).
std::vector<ChildPlan> plan_children(const ClusterConfig& config);
std::vector<ChildPlan> plan_children(const ClusterConfig& config, const std::vector<int>& cpus);

/// The CPUs this process may run on (process::allowed_cpus).
using process::allowed_cpus;

}  // namespace mact::launch
