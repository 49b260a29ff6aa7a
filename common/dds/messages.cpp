#include "common/dds/messages.h"

#include <chrono>
#include <cmath>

namespace mact::common::dds {

void to_msg(const TransitionChunk& chunk, mact::msg::TransitionChunk& out) {
  out.actor_id(chunk.actor_id);
  out.incarnation(chunk.incarnation);
  out.agent_id(chunk.agent_id);
  out.episode_id(chunk.episode_id);
  out.first_step(chunk.first_step);
  out.obs_dim(static_cast<std::uint32_t>(chunk.obs_dim));
  out.act_dim(static_cast<std::uint32_t>(chunk.act_dim));
  out.policy_version(chunk.policy_version);
  out.observations() = chunk.obs;
  out.actions() = chunk.actions;
  out.rewards() = chunk.rewards;
  out.terminals() = chunk.terminals;
  out.truncated(chunk.truncated);
  out.last_next_observation() = chunk.next_obs_last;
}

DecodeStatus from_msg(const mact::msg::TransitionChunk& msg, TransitionChunk& out) {
  const std::uint32_t obs_dim = msg.obs_dim();
  const std::uint32_t act_dim = msg.act_dim();
  if (obs_dim == 0 || obs_dim > kMaxWireObsDim || act_dim == 0 || act_dim > kMaxWireActDim) {
    return DecodeStatus::kBadDims;
  }
  const std::size_t steps = msg.rewards().size();
  if (steps == 0 || steps > kMaxWireChunkSteps || msg.observations().size() != steps * obs_dim ||
      msg.actions().size() != steps * act_dim || msg.terminals().size() != steps ||
      msg.last_next_observation().size() != obs_dim) {
    return DecodeStatus::kBadSize;
  }
  out.actor_id = msg.actor_id();
  out.incarnation = msg.incarnation();
  out.agent_id = msg.agent_id();
  out.episode_id = msg.episode_id();
  out.first_step = msg.first_step();
  out.obs_dim = static_cast<int>(obs_dim);
  out.act_dim = static_cast<int>(act_dim);
  out.policy_version = msg.policy_version();
  out.obs = msg.observations();
  out.actions = msg.actions();
  out.rewards = msg.rewards();
  out.terminals = msg.terminals();
  out.truncated = msg.truncated();
  out.next_obs_last = msg.last_next_observation();
  return DecodeStatus::kOk;
}

void to_msg(const GaussianPolicy& policy, std::uint64_t version, std::uint64_t training_step,
            mact::msg::Policy& out) {
  out.version(version);
  out.obs_spec_hash(policy.obs_spec_hash());
  const std::vector<int>& sizes = policy.network().layer_sizes();
  out.layer_sizes().assign(sizes.begin(), sizes.end());
  const Eigen::VectorXf& parameters = policy.network().parameters();
  out.parameters().assign(parameters.data(), parameters.data() + parameters.size());
  out.training_step(training_step);
  out.stamp_ns(now_ns());
}

std::optional<GaussianPolicy> from_msg(const mact::msg::Policy& msg, std::uint64_t expected_obs_spec_hash,
                                       std::string& why) {
  if (msg.obs_spec_hash() != expected_obs_spec_hash) {
    why = "observation-spec hash " + std::to_string(msg.obs_spec_hash()) + " != ours " +
          std::to_string(expected_obs_spec_hash);
    return std::nullopt;
  }
  const std::vector<std::int32_t>& sizes = msg.layer_sizes();
  if (sizes.size() < 2 || sizes.size() > 16) {
    why = std::to_string(sizes.size()) + " layer sizes (2..16 expected)";
    return std::nullopt;
  }
  std::int64_t expected = 0;
  for (std::size_t l = 0; l < sizes.size(); ++l) {
    if (sizes[l] < 1 || sizes[l] > 4096) {
      why = "layer size " + std::to_string(sizes[l]) + " out of [1, 4096]";
      return std::nullopt;
    }
    if (l > 0) expected += static_cast<std::int64_t>(sizes[l - 1]) * sizes[l] + sizes[l];
  }
  if (sizes.back() % 2 != 0) {
    why = "odd output size " + std::to_string(sizes.back());
    return std::nullopt;
  }
  if (static_cast<std::int64_t>(msg.parameters().size()) != expected) {
    why = std::to_string(msg.parameters().size()) + " parameters, layer sizes imply " + std::to_string(expected);
    return std::nullopt;
  }
  for (const float p : msg.parameters()) {
    if (!std::isfinite(p)) {
      why = "non-finite parameter";
      return std::nullopt;
    }
  }
  Mlp network(std::vector<int>(sizes.begin(), sizes.end()));
  network.parameters() = Eigen::Map<const Eigen::VectorXf>(msg.parameters().data(),
                                                           static_cast<Eigen::Index>(msg.parameters().size()));
  return GaussianPolicy(std::move(network), msg.obs_spec_hash());
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace mact::common::dds
