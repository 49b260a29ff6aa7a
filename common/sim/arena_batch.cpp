#include "common/sim/arena_batch.h"

#include <algorithm>

#include "common/check.h"
#include "common/util/rng.h"

namespace mact::common {

ArenaBatch::ArenaBatch(const ScenarioConfig& config, int num_arenas, std::uint64_t base_seed) {
  MACT_CHECK(num_arenas > 0) << "num_arenas = " << num_arenas;
  arenas_.reserve(static_cast<std::size_t>(num_arenas));
  for (int k = 0; k < num_arenas; ++k) {
    arenas_.emplace_back(config);
    offsets_.push_back(total_agents_);
    total_agents_ += arenas_.back().num_agents();
  }
  obs_dim_ = arenas_.front().obs_dim();
  observations_.assign(static_cast<std::size_t>(total_agents_) * obs_dim_, 0.0F);
  for (int k = 0; k < num_arenas; ++k) reset(k, derive_seed(base_seed, static_cast<std::uint64_t>(k)));
}

int ArenaBatch::agent_offset(int k) const {
  MACT_CHECK(k >= 0 && k < num_arenas()) << "arena " << k;
  return offsets_[static_cast<std::size_t>(k)];
}

void ArenaBatch::step(const float* actions_all) {
  for (std::size_t k = 0; k < arenas_.size(); ++k) {
    arenas_[k].set_actions(actions_all + static_cast<std::size_t>(offsets_[k]) * Arena::kActionDim);
  }
  for (std::size_t k = 0; k < arenas_.size(); ++k) {
    arenas_[k].advance();
    gather(static_cast<int>(k));
  }
}

void ArenaBatch::reset(int k, std::uint64_t seed) {
  arena(k).reset(seed);
  gather(k);
}

Arena& ArenaBatch::arena(int k) {
  MACT_CHECK(k >= 0 && k < num_arenas()) << "arena " << k;
  return arenas_[static_cast<std::size_t>(k)];
}

const Arena& ArenaBatch::arena(int k) const {
  MACT_CHECK(k >= 0 && k < num_arenas()) << "arena " << k;
  return arenas_[static_cast<std::size_t>(k)];
}

void ArenaBatch::gather(int k) {
  const Arena& a = arenas_[static_cast<std::size_t>(k)];
  const std::size_t count = static_cast<std::size_t>(a.num_agents()) * obs_dim_;
  std::copy_n(a.observations(), count,
              observations_.begin() + static_cast<std::ptrdiff_t>(offsets_[static_cast<std::size_t>(k)]) * obs_dim_);
}

}  // namespace mact::common
