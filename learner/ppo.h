#pragma once
/// Proximal Policy Optimisation (Schulman et al. 2017) with parameter sharing,
/// a baseline of the paper's Table 1 (DESIGN.md "Learning", "Baselines").
///
///   policy:  tanh-squashed diagonal Gaussian, common::GaussianPolicy, so that
///            policy.bin is the same file SAC writes and runs deterministically
///            as tanh(mean) in actor/evaluation, mact_evaluate and the gateway.
///            log_std is STATE-INDEPENDENT: the last layer's log_std columns
///            have zero weights that are never trained, so log_std = the bias
///            of those columns (one learned number per action dimension).
///   value:   separate Mlp V(s) -> 1.
///   sample:  u = mean + std n, n ~ N(0, I); action = tanh(u). The rollout
///            keeps u, so the ratio needs no atanh: the tanh correction
///            -sum log(1 - tanh(u)^2) depends on u only and cancels in
///            pi_new(a|s) / pi_old(a|s) = exp(logN_new(u) - logN_old(u)).
///   GAE:     delta_t = r_t + gamma V'_t - V(s_t), A_t = delta_t + gamma lambda A_{t+1},
///            V'_t = 0 at a terminal, V(next_obs_t) at a truncation or at the
///            end of the rollout segment, V(s_{t+1}) otherwise; the recursion
///            is cut at every episode end (terminal or truncation).
///   loss:    L = -mean min(rho A, clip(rho, 1-eps, 1+eps) A)            (policy)
///              - entropy_coef mean H                                     (entropy)
///              + value_coef mean 0.5 (V - R)^2                           (value)
///            rho = exp(logN_new(u) - logN_old(u)), A normalised over the
///            whole rollout (zero mean, unit std), R = A_raw + V_old;
///            H = sum_j (log_std_j + 0.5 log(2 pi e)), the pre-squash Gaussian
///            entropy (the squashed one has no closed form). With
///            value_clip_range > 0 the value term is
///            0.5 max((V - R)^2, (V_old + clip(V - V_old, +-c) - R)^2).
///   step:    per minibatch, the policy's and the value net's gradients are
///            each clipped to max_grad_norm (L2 over that network) and each
///            net takes one Adam step. Clipping per network (not jointly, as
///            SB3 does with one optimiser) keeps the value loss, whose scale
///            follows the returns, from shrinking the policy's step.
///   update:  `epochs` passes over the rollout in shuffled minibatches of
///            minibatch_size samples; the remainder (< minibatch_size) of each
///            shuffle is skipped.
///
/// Parameter sharing: one policy and one value net for all agents; each agent
/// of each arena is its own GAE sequence (a column of the rollout).
///
/// Minibatch buffers are allocated at construction for config.minibatch_size,
/// rollout buffers by PpoRollout; update() allocates nothing after its first
/// call on a rollout of a given shape. Single-threaded; not thread-safe.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/nn/gaussian_policy.h"
#include "common/nn/matrix.h"
#include "common/nn/mlp.h"
#include "common/nn/optimizer.h"
#include "common/util/rng.h"

namespace mact::learner {

/// PPO hyper-parameters. Defaults are the paper's baseline settings / SB3's.
struct PpoConfig {
  /// Hidden widths of the policy network; each in [1, 4096].
  std::vector<int> hidden_sizes{128, 128};
  /// Hidden widths of the value network; each in [1, 4096].
  std::vector<int> value_hidden_sizes{128, 128};
  float learning_rate = 3e-4f;    ///< Adam step size of both networks, > 0
  float gamma = 0.99f;            ///< discount per step, in [0, 1]
  float gae_lambda = 0.95f;       ///< GAE lambda, in [0, 1]
  float clip_range = 0.2f;        ///< surrogate clip eps, in (0, 1)
  /// Value clip range around V_old (in return units); 0 = no value clipping. >= 0.
  float value_clip_range = 0.0f;
  float entropy_coef = 0.0f;      ///< entropy bonus weight, >= 0
  float value_coef = 0.5f;        ///< value loss weight, > 0
  float max_grad_norm = 0.5f;     ///< L2 clip of each network's gradient, > 0
  int epochs = 10;                ///< passes over a rollout per update, >= 1
  int minibatch_size = 512;       ///< samples per gradient step, >= 2
  float log_std_init = 0.0f;      ///< initial log_std (pre-squash), in [-5, 1]
  bool normalize_advantages = true;  ///< zero-mean unit-std advantages per rollout
  /// Identifies the observation layout; written into policy files and checkpoints.
  std::uint64_t obs_spec_hash = 0;

  /// Throws common::ConfigError naming "ppo.<field>" and its value.
  void validate() const;
};

/// Generalised advantage estimation over `num_steps` x `num_sequences`
/// samples stored step-major (index t * num_sequences + s: sequence s = one
/// agent). For each sequence, independently:
///   next_t  = 0 if terminal_t; else bootstrap_value_t if truncated_t or
///             t == num_steps - 1; else value_{t+1}
///   delta_t = reward_t + gamma next_t - value_t
///   A_t     = delta_t + gamma lambda A_{t+1}, the A_{t+1} term dropped when
///             terminal_t, truncated_t or t == num_steps - 1
///   R_t     = A_t + value_t
/// bootstrap_value_t is read only where it is used (= V(next_obs_t)). All spans
/// hold num_steps * num_sequences entries; gamma, lambda in [0, 1].
void compute_gae(int num_steps, int num_sequences, std::span<const float> reward,
                 std::span<const float> value, std::span<const std::uint8_t> terminal,
                 std::span<const std::uint8_t> truncated, std::span<const float> bootstrap_value,
                 float gamma, float lambda, std::span<float> advantage, std::span<float> ret);

/// Per-sample clipped surrogate: value = min(rho A, clip(rho, 1-eps, 1+eps) A)
/// with rho = exp(log_prob_new - log_prob_old); gradient = d value / d
/// log_prob_new, which is rho A where the unclipped term is the minimum and 0
/// where the clipped one is (rho > 1+eps for A > 0, rho < 1-eps for A < 0).
struct SurrogateTerm {
  float value = 0;
  float gradient = 0;
  bool clipped = false;
};
SurrogateTerm clipped_surrogate(float log_prob_new, float log_prob_old, float advantage,
                                float clip_range);

/// Scales `gradient` so that its L2 norm is at most max_norm (> 0); returns
/// the norm before scaling. A non-finite norm leaves the gradient unchanged.
float clip_gradient_norm(Eigen::Ref<Eigen::VectorXf> gradient, float max_norm);

/// One rollout of `num_steps` x `num_sequences` samples (step-major, as
/// compute_gae). Filled by the trainer, read by Ppo::update. Hot data per
/// sample: obs_dim + act_dim + 6 floats and 3 bytes.
struct PpoRollout {
  int num_steps = 0;       ///< capacity in steps
  int num_sequences = 0;   ///< agents (all arenas)
  int steps_filled = 0;    ///< steps recorded so far, <= num_steps
  common::RowMatrix obs;   ///< (num_steps * num_sequences) x obs_dim
  common::RowMatrix pre_tanh;  ///< u, same rows x act_dim; the action is tanh(u)
  Eigen::VectorXf log_prob;    ///< logN_old(u) (pre-squash Gaussian part)
  Eigen::VectorXf value;       ///< V_old(s)
  Eigen::VectorXf reward;
  Eigen::VectorXf bootstrap_value;  ///< V(next_obs) where truncated (or the last step)
  std::vector<std::uint8_t> terminal;
  std::vector<std::uint8_t> truncated;
  /// 0 for an agent that did not act in the step (stop mode, after arrival):
  /// the sample is excluded from the update. Such a sample must follow an
  /// episode end of its sequence (its reward is ignored).
  std::vector<std::uint8_t> valid;
  Eigen::VectorXf advantage;   ///< filled by Ppo::update
  Eigen::VectorXf ret;         ///< filled by Ppo::update

  PpoRollout() = default;
  PpoRollout(int steps, int sequences, int obs_dim, int act_dim);
  /// Row of (step t, sequence s).
  Eigen::Index row(int t, int s) const { return static_cast<Eigen::Index>(t) * num_sequences + s; }
  void clear() { steps_filled = 0; }
};

/// Figures of one update (means over its minibatches).
struct PpoStats {
  float policy_loss = 0;    ///< -mean clipped surrogate (normalised advantages)
  float value_loss = 0;     ///< mean 0.5 (V - R)^2 (clipped form if enabled)
  float entropy = 0;        ///< pre-squash Gaussian entropy, nats per sample
  float approx_kl = 0;      ///< mean (rho - 1) - log rho (Schulman's k3 estimator)
  float clip_fraction = 0;  ///< share of samples whose ratio was clipped
  float explained_variance = 0;  ///< 1 - Var(R - V_old) / Var(R) over the rollout
  float policy_grad_norm = 0;    ///< mean L2 norm before clipping
  float value_grad_norm = 0;     ///< mean L2 norm before clipping
  float std = 0;            ///< mean exp(log_std) after the update
  int minibatches = 0;      ///< gradient steps taken
  int samples = 0;          ///< valid samples in the rollout
};

/// Losses of one minibatch at the current parameters (sums over samples
/// divided by the minibatch size).
struct PpoLoss {
  double surrogate = 0;  ///< -mean min(rho A, clip(rho) A)
  double entropy = 0;    ///< mean pre-squash Gaussian entropy H, nats
  double value = 0;      ///< mean 0.5 (V - R)^2 (clipped form if enabled)
  double approx_kl = 0;  ///< mean (rho - 1) - log rho
  int clipped = 0;       ///< samples whose ratio lies outside [1-eps, 1+eps]
};

class Ppo {
 public:
  /// obs_dim, act_dim >= 1; config is validated (ConfigError). Initialisation
  /// and action noise come from an Rng seeded with `seed`.
  Ppo(int obs_dim, int act_dim, const PpoConfig& config, std::uint64_t seed);

  /// Samples actions for a batch: writes pre_tanh (u), actions tanh(u),
  /// log_prob (Gaussian part) and value rows. obs: batch x obs_dim. The
  /// outputs are resized (no allocation at a repeated batch size).
  void act(common::ConstRowMatrixRef obs, common::RowMatrix& pre_tanh,
           common::RowMatrix& actions, Eigen::Ref<Eigen::VectorXf> log_prob,
           Eigen::Ref<Eigen::VectorXf> value);
  /// V(obs) into value (size batch).
  void values(common::ConstRowMatrixRef obs, Eigen::Ref<Eigen::VectorXf> value);

  /// GAE on the filled steps of `rollout`, then epochs x minibatches of
  /// gradient steps. Needs at least minibatch_size valid samples (otherwise
  /// only the advantages are computed and stats.minibatches is 0).
  PpoStats update(PpoRollout& rollout);

  /// Losses and gradients of one minibatch: the rollout rows `rows`
  /// (exactly minibatch_size of them, advantages and returns filled by a
  /// previous update() or by hand). Afterwards policy_gradient() =
  /// d(surrogate - entropy_coef entropy)/d policy parameters, with the
  /// log_std weight columns zeroed (they stay 0: log_std is
  /// state-independent), and value_gradient() = d(value_coef value)/d value
  /// parameters. Nothing is stepped or clipped.
  PpoLoss compute_gradients(const PpoRollout& rollout, std::span<const std::int32_t> rows);
  const Eigen::VectorXf& policy_gradient() const { return grad_policy_; }
  const Eigen::VectorXf& value_gradient() const { return grad_value_; }
  /// Mutable parameters (tests; installing parameters).
  Eigen::VectorXf& policy_parameters() { return policy_.network().parameters(); }
  Eigen::VectorXf& value_parameters() { return value_.parameters(); }

  /// The current policy (deterministic action tanh(mean)).
  const common::GaussianPolicy& policy() const { return policy_; }
  const common::Mlp& value_network() const { return value_; }
  /// Current log_std per action dimension (the state-independent bias).
  Eigen::VectorXf log_std() const;
  std::int64_t gradient_steps() const { return gradient_steps_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  const PpoConfig& config() const { return config_; }
  common::Rng& rng() { return rng_; }

  /// Writes policy, value net, both Adam states, the gradient-step count and
  /// the RNG state to `path` atomically: a checksummed header (magic
  /// "MACTPPO", version, dims, hidden sizes, obs-spec hash, count, RNG), two
  /// Mlp records and the checksummed Adam states.
  void save_checkpoint(const std::string& path) const;
  /// Restores what save_checkpoint wrote; the file must match this Ppo's
  /// dims, hidden sizes and obs_spec_hash, otherwise (or if corrupt) throws
  /// ConfigError naming the file, and *this is unchanged.
  void load_checkpoint(const std::string& path);

 private:
  void gradient_step(const PpoRollout& rollout, std::span<const std::int32_t> rows,
                     PpoStats& sums);

  int obs_dim_;
  int act_dim_;
  PpoConfig config_;
  common::Rng rng_;

  common::GaussianPolicy policy_;
  common::Mlp value_;
  std::int64_t gradient_steps_ = 0;
  common::AdamConfig adam_config_;
  common::AdamState policy_adam_, value_adam_;

  // Preallocated scratch.
  common::MlpWorkspace policy_ws_, value_ws_, act_policy_ws_, act_value_ws_;
  common::RowMatrix mb_obs_, mb_pre_tanh_, grad_head_, grad_value_out_;
  Eigen::VectorXf mb_log_prob_, mb_value_old_, mb_advantage_, mb_return_;
  Eigen::VectorXf grad_policy_, grad_value_;
  std::vector<std::int32_t> indices_;
};

}  // namespace mact::learner
