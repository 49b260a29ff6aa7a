#pragma once
/// The `service:` block of a training config (deploy/configs/train_*.yaml):
/// what the actor, learner and discriminator processes need beyond the
/// in-process trainer's keys. Every process of a cluster reads the same file.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/util/yaml_fields.h"

namespace mact::common::dds {

/// Where the learner process evaluates (service.background_evaluation).
enum class BackgroundEvaluation {
  kOff,     ///< in its loop: updates and actors wait for the evaluation
  kNormal,  ///< on a thread of its own at normal priority, beside the updates
  kIdle,    ///< on a thread of its own under SCHED_IDLE (Linux), beside the updates
};

const char* to_string(BackgroundEvaluation mode);
/// "idle", "normal" or "off"; else ConfigError naming `field`.
BackgroundEvaluation parse_background_evaluation(const std::string& text, const std::string& field);

struct ServiceConfig {
  std::uint32_t domain = 0;            ///< DDS domain id, 0..232
  std::string topic_prefix = "mact/";  ///< topic names are <prefix><name>
  /// Also publish stats and episodes under ROS 2 names (rt/<prefix><name>,
  /// type mact::msg::dds_::<Type>_) for ROS 2 tools.
  bool ros2_names = false;
  int chunk_length = 50;               ///< actor: steps per transitions chunk, in [1, 10000]
  int policy_every = 50;               ///< learner: updates between policy publications, >= 1
  int checkpoint_every = 20000;        ///< learner: updates between checkpoints, >= 1
  bool checkpoint_buffer = true;       ///< learner: checkpoints hold the replay buffer
  /// learner: evaluations (curve and validation episodes) on a copy of the
  /// policy on a thread of their own while the updates go on (`idle`, the
  /// default: under SCHED_IDLE; `normal`), or in the learner's loop (`off`).
  BackgroundEvaluation background_evaluation = BackgroundEvaluation::kIdle;
  /// learner: chunks more versions behind the newest are dropped (absent: no limit).
  std::optional<std::uint64_t> max_policy_lag;
  /// learner: drift of updates from the target ratio tolerated, in updates, >= 1.
  double rate_error_buffer = 500.0;
  /// learner: chunks taken from DDS but not yet in the buffer (held back by
  /// the rate limiter) above which it asks the actors to pause, >= 1; they go
  /// on below half of it. With the rest in flight it bounds the policy lag
  /// (a chunk of 50 steps of 10-agent arenas is 5 env steps) where a chunk
  /// is many steps; at one step the actors overshoot it by ~200 chunks
  /// between two of the learner's looks (env_steps_per_policy below).
  int staging_high_water = 256;
  /// actor: env steps (steps of one arena) it may take per policy version it
  /// applies, once past its warm-up (actor/step_pacer.h); 0: no limit. With
  /// policy_every K, A actors and one update per env step, K / A keeps pace
  /// with the learner. >= 0.
  double env_steps_per_policy = 0.0;
  /// actor: seconds without a new policy version after which a paced actor
  /// steps on, unpaced until the next one (the learner publishes none while
  /// it waits for data), > 0.
  double pace_stall = 0.05;
  double stats_period = 1.0;           ///< seconds between stats samples, > 0
  /// learner: seconds between extra mact/learner_stats samples between the
  /// periodic ones (the current counts, the last window's rates), which clock
  /// the discriminator's steps (learner/stats_clock.h); 0: none. >= 0.
  double update_count_period = 0.0;
  double beta_period = 1.0;            ///< discriminator: seconds between mact/beta samples, > 0
  /// discriminator: energy-model steps per second of wall time at most (> 0);
  /// the in-process trainer does one per discriminator_every updates.
  double discriminator_steps_per_second = 400.0;
  /// learner: threads per SAC update (learner/sac.h): 1, 2 (a helper thread
  /// runs the second critic's half; the same results), or 0 = 2 when the
  /// learner may run on more than one CPU (its affinity, or helper CPUs
  /// given), else 1.
  int update_threads = 0;
  /// learner: the CPUs of that helper thread (each in [0, 1024), each once;
  /// empty: the learner's own set; unused with update_threads 1). mact_launch
  /// with `pin_learner` gives it the CPUs beside the learner's (--helper-cpus).
  std::vector<int> update_helper_cpus;

  void validate() const;
};

/// Every top-level key of a training config. A process reads its own keys,
/// then marks these as read (mark_trainer_keys) so that finish() still
/// refuses unknown keys; the learner reads and checks all of them.
void mark_trainer_keys(FieldReader& root);

/// Reads the `service` mapping of `parent` (absent: defaults) strictly.
ServiceConfig read_service_config(FieldReader& parent);

}  // namespace mact::common::dds
