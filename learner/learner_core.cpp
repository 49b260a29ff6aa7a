#include "learner/learner_core.h"

#include <cmath>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::learner {

const char* to_string(Algorithm algorithm) {
  return algorithm == Algorithm::kSac ? "sac" : "mact";
}

Algorithm parse_algorithm(const std::string& text, const std::string& field) {
  if (text == "sac") return Algorithm::kSac;
  if (text == "mact") return Algorithm::kMact;
  throw common::ConfigError(field + " = '" + text + "': must be sac or mact");
}

namespace {
SacConfig with_hash(SacConfig sac, std::uint64_t hash) {
  sac.obs_spec_hash = hash;
  return sac;
}
common::ContinuousBufferConfig with_dims(common::ContinuousBufferConfig buffer, int obs_dim, int act_dim) {
  buffer.obs_dim = obs_dim;
  buffer.act_dim = act_dim;
  return buffer;
}
}  // namespace

common::MixGuard LearnerCore::make_mix_guard(const common::MixupConfig& mixup,
                                             const common::ObservationSpec& spec) {
  common::MixGuard guard;
  guard.max_reward_gap = mixup.reward_gap_limit();
  if (mixup.max_slot_jump) {
    const std::vector<float> limits = common::slot_jump_limits(spec, *mixup.max_slot_jump);
    guard.max_obs_jump =
        Eigen::Map<const Eigen::VectorXf>(limits.data(), static_cast<Eigen::Index>(limits.size()));
  }
  return guard;
}

LearnerCore::LearnerCore(const LearnerCoreConfig& config, const common::ObservationSpec& spec,
                         int obs_dim, int act_dim, std::uint64_t seed)
    : config_(config),
      sac_(obs_dim, act_dim, with_hash(config.sac, spec.hash()), seed),
      buffer_(with_dims(config.buffer, obs_dim, act_dim)),
      mix_guard_(make_mix_guard(config.mixup, spec)),
      beta_(config.algorithm == Algorithm::kMact ? config.mixup.mix_beta(config.mixup.initial_beta) : 0.0f) {
  config_.mixup.validate();
}

IngestStatus LearnerCore::ingest(const common::TransitionChunk& chunk, common::ChunkStatus* buffer_status) {
  ++counters_.chunks_received;
  const auto steps = static_cast<std::uint64_t>(chunk.rewards.size());
  counters_.transitions_received += steps;
  if (buffer_status != nullptr) *buffer_status = common::ChunkStatus::kAccepted;
  if (chunk.policy_version > policy_version_) {
    ++counters_.dropped_bad_version;
    return IngestStatus::kBadVersion;
  }
  const std::uint64_t lag = policy_version_ - chunk.policy_version;
  if (config_.max_policy_lag && lag > *config_.max_policy_lag) {
    ++counters_.dropped_stale;
    return IngestStatus::kStale;
  }
  const common::ChunkStatus status = buffer_.add_chunk(chunk);
  if (buffer_status != nullptr) *buffer_status = status;
  if (status != common::ChunkStatus::kAccepted) return IngestStatus::kBuffer;
  counters_.lag_sum += static_cast<double>(lag) * static_cast<double>(steps);
  counters_.lag_steps += steps;
  return IngestStatus::kAccepted;
}

const SacStats& LearnerCore::update(common::Rng& rng) {
  MACT_CHECK(can_update()) << "update with " << buffer_.size() << " transitions stored";
  const int batch = config_.sac.batch_size;
  if (uses_mixup() && beta_ > 0.0f) {
    buffer_.sample_with_successor(batch, rng, batch_t_, batch_t1_);
    int unmixed = 0;
    common::mix(batch_t_, batch_t1_, beta_, rng, mixed_, nullptr, mix_guard_, &unmixed);
    counters_.unmixed_rows += unmixed;
    counters_.mixed_rows += batch;
    last_stats_ = sac_.update(mixed_);
  } else {
    buffer_.sample(batch, rng, batch_t_);
    last_stats_ = sac_.update(batch_t_);
  }
  return last_stats_;
}

void LearnerCore::set_beta(float beta) {
  MACT_CHECK(std::isfinite(beta) && beta > 0.0f && beta <= 1.0f) << "beta = " << beta;
  if (config_.algorithm == Algorithm::kMact) beta_ = config_.mixup.mix_beta(beta);
}

double LearnerCore::mean_policy_lag() const {
  return counters_.lag_steps == 0 ? 0.0 : counters_.lag_sum / static_cast<double>(counters_.lag_steps);
}

}  // namespace mact::learner
