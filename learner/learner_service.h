#pragma once
/// The learner process (DESIGN.md): LearnerCore fed from mact/transitions,
/// paced by a RateLimiter (updates per received transition, Reverb's
/// SampleToInsertRatio), beta from mact/beta, the policy published on
/// mact/policy every service.policy_every updates (versioned,
/// transient-local), stats on mact/learner_stats, the evaluation protocol on
/// the fixed evaluation seeds every eval_every env steps into curve.csv, and
/// atomic checkpoints every service.checkpoint_every updates.
///
/// Env steps are counted as accepted transitions / agents per arena (exact
/// in continue mode, where every agent acts every step of its episode).
///
/// Restart: when <output_dir>/learner_checkpoint.bin exists the learner
/// resumes from it (networks, optimisers, alpha, counters, beta, the rate
/// limiter, the buffer when it was saved), with a higher incarnation and
/// policy versions above any it can have published since that checkpoint.

#include <atomic>
#include <cstdint>
#include <string>

#include "common/dds/service_config.h"
#include "learner/local_trainer.h"

namespace mact::learner {

/// Counts of one run, for tests and the final log line.
struct LearnerServiceCounters {
  std::uint64_t chunks_received = 0;
  std::uint64_t chunks_accepted = 0;
  std::uint64_t chunks_undecodable = 0;  ///< refused by the wire decoder (dims, sizes)
  std::uint64_t policies_published = 0;
  std::uint64_t betas_applied = 0;
  std::uint64_t betas_refused = 0;
  std::uint64_t checkpoints_written = 0;
};

class LearnerService {
 public:
  /// `config` is a full training config (load_trainer_config) with its service block.
  explicit LearnerService(const TrainerConfig& config);
  ~LearnerService();
  /// Runs to the env-step budget or until stop(); then evaluates once more
  /// and writes policy.bin, checkpoint.bin (SAC format, for --init-checkpoint
  /// and mact_evaluate) and learner_checkpoint.bin. With select_policy on,
  /// policy.bin is the policy chosen on the validation seeds (a restarted
  /// learner keeps the selection) and policy_last.bin the last
  /// (learner/policy_selector.h).
  void run();
  void stop() { stop_.store(true); }
  const LearnerServiceCounters& counters() const { return counters_; }

  /// Path of the service checkpoint in `output_dir`.
  static std::string checkpoint_path(const std::string& output_dir);

 private:
  TrainerConfig config_;
  std::atomic<bool> stop_{false};
  LearnerServiceCounters counters_;
};

}  // namespace mact::learner
