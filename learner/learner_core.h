#pragma once
/// The learner step (Acme's Learner), without transport: chunks of
/// consecutive steps go into the per-agent continuous-transition buffer
/// (gaps and duplicates detected, never mixed across), one update() is one
/// SAC step on plain or mixed samples, and the policy leaves as a versioned
/// snapshot. The learner process runs it over DDS; the in-process trainer
/// feeds it the rollout's chunks directly.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "common/replay/continuous_buffer.h"
#include "common/replay/mixup.h"
#include "common/replay/transition_batch.h"
#include "common/replay/transition_chunk.h"
#include "common/sim/observation.h"
#include "common/util/rng.h"
#include "learner/sac.h"

namespace mact::learner {

enum class Algorithm { kSac, kMact };
const char* to_string(Algorithm algorithm);
/// "sac" / "mact"; throws ConfigError naming `field` otherwise.
Algorithm parse_algorithm(const std::string& text, const std::string& field);

struct LearnerCoreConfig {
  Algorithm algorithm = Algorithm::kMact;
  common::ContinuousBufferConfig buffer;  ///< obs_dim/act_dim are set by LearnerCore
  SacConfig sac;                          ///< obs_spec_hash is set by LearnerCore
  common::MixupConfig mixup;
  /// Chunks whose policy_version is more than this many versions behind the
  /// newest published are dropped as stale (Sample Factory's max_policy_lag).
  /// Absent: no limit (the in-process trainer has no lag).
  std::optional<std::uint64_t> max_policy_lag;
};

/// Why ingest() refused a chunk, beyond the buffer's own ChunkStatus.
enum class IngestStatus : std::uint8_t {
  kAccepted = 0,
  kBuffer,      ///< refused by the buffer: see the ChunkStatus
  kStale,       ///< policy lag above max_policy_lag
  kBadVersion,  ///< policy_version newer than any version this learner published
};

struct LearnerCounters {
  std::uint64_t chunks_received = 0;
  std::uint64_t transitions_received = 0;
  std::uint64_t dropped_stale = 0;
  std::uint64_t dropped_bad_version = 0;
  /// Sum over accepted chunks of (newest version - chunk version) * steps.
  double lag_sum = 0.0;
  std::uint64_t lag_steps = 0;
  std::int64_t mixed_rows = 0;    ///< samples drawn for mixup
  std::int64_t unmixed_rows = 0;  ///< of those, rejected by the mixup guard
};

class LearnerCore {
 public:
  /// Builds the buffer and SAC for `spec` (its hash goes into every policy).
  /// Validates the configs (ConfigError). `seed` initialises SAC.
  LearnerCore(const LearnerCoreConfig& config, const common::ObservationSpec& spec, int obs_dim,
              int act_dim, std::uint64_t seed);

  /// Untrusted input: checks the policy version (lag, unknown), then hands
  /// the chunk to the buffer. Never throws on bad data.
  IngestStatus ingest(const common::TransitionChunk& chunk, common::ChunkStatus* buffer_status = nullptr);

  /// The buffer holds at least one batch.
  bool can_update() const { return buffer_.size() >= config_.sac.batch_size; }
  /// One SAC update, on mixed samples for MACT with beta > 0. Precondition: can_update().
  const SacStats& update(common::Rng& rng);

  /// Mixup shape in use (0: no mixing).
  float beta() const { return beta_; }
  /// Sets beta (from the discriminator); ignored by plain SAC. Must be in (0, 1].
  void set_beta(float beta);
  bool uses_mixup() const { return config_.algorithm == Algorithm::kMact && config_.mixup.enabled; }
  bool adapts_beta() const { return uses_mixup() && config_.mixup.adapt_beta; }

  /// Newest published policy version (0: none yet).
  std::uint64_t policy_version() const { return policy_version_; }
  /// Marks the current actor as the next version and returns that version.
  std::uint64_t next_policy_version() { return ++policy_version_; }
  /// Restarts the version sequence after `version` (a resumed learner).
  void set_policy_version(std::uint64_t version) { policy_version_ = version; }

  std::int64_t updates() const { return sac_.update_count(); }
  const SacStats& last_stats() const { return last_stats_; }
  double mean_policy_lag() const;

  Sac& sac() { return sac_; }
  const Sac& sac() const { return sac_; }
  common::ContinuousTransitionBuffer& buffer() { return buffer_; }
  const common::ContinuousTransitionBuffer& buffer() const { return buffer_; }
  const LearnerCounters& counters() const { return counters_; }
  const LearnerCoreConfig& config() const { return config_; }

 private:
  static common::MixGuard make_mix_guard(const common::MixupConfig& mixup, const common::ObservationSpec& spec);

  LearnerCoreConfig config_;
  Sac sac_;
  common::ContinuousTransitionBuffer buffer_;
  common::MixGuard mix_guard_;
  float beta_;
  std::uint64_t policy_version_ = 0;
  SacStats last_stats_;
  LearnerCounters counters_;
  common::TransitionBatch batch_t_, batch_t1_, mixed_;
};

}  // namespace mact::learner
