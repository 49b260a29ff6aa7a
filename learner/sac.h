#pragma once
/// Soft Actor-Critic (Haarnoja et al. 2018, with automatic entropy tuning), as
/// Stable-Baselines3 and the MACT reference code do it (DESIGN.md "Learning"):
///
///   actor:   tanh-squashed Gaussian, common::GaussianPolicy
///   critics: twin Q_k(s, a) = Mlp([s a]) -> 1, k = 1, 2, Polyak targets
///   target:  y = r + gamma (1 - d) (min_k Qtarg_k(s', a') - alpha log pi(a'|s')),
///            a' ~ pi(.|s') from the CURRENT actor
///   critic loss: 0.5 sum_k mean (Q_k(s, a) - y)^2
///   actor loss:  mean (alpha log pi(a~|s) - min_k Q_k(s, a~)), a~ ~ pi(.|s)
///                reparameterised, with the critics after their step
///   alpha loss:  -mean log_alpha (log pi(a~|s) + target_entropy)
/// One update = one step of each. alpha in the targets and the actor loss is the
/// value before this step's alpha update (as SB3). d may be fractional (mixed
/// samples); truncations carry d = 0 and bootstrap.
///
/// Parameter sharing is implicit: there is one actor and one critic pair, and
/// every agent's transitions go into the batches.
///
/// All buffers are allocated at construction for config.batch_size; update()
/// with that batch size allocates nothing. Not thread-safe: one caller. With
/// set_update_threads(2) an update runs on a helper thread
/// (learner/update_helper.h) the second critic's half (its target, its step,
/// its pass for the actor loss), the actor's forward on s (while the caller
/// does the one on s') and the weight gradient of the actor's last hidden
/// layer (while the caller propagates below it), and the caller does the
/// rest; the two share no data they write, so the result is bit-identical to
/// one thread.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/nn/gaussian_policy.h"
#include "common/nn/mlp.h"
#include "common/nn/optimizer.h"
#include "common/util/rng.h"
#include "common/replay/transition_batch.h"

namespace mact::learner {

class UpdateHelper;

/// SAC hyper-parameters. Defaults are the paper's / SB3's.
struct SacConfig {
  /// Hidden layer widths of the actor and of each critic; each in [1, 4096].
  /// The reference's 256 x 256; the shipped trainer configs (deploy/configs/
  /// train_*.yaml) set 128 x 128, measured ~3x faster per update.
  std::vector<int> hidden_sizes{256, 256};
  float actor_learning_rate = 3e-4f;   ///< Adam step size, > 0
  float critic_learning_rate = 3e-4f;  ///< Adam step size, > 0
  float alpha_learning_rate = 3e-4f;   ///< Adam step size on log(alpha), > 0
  float gamma = 0.99f;                 ///< discount per step, in [0, 1]
  float tau = 0.005f;                  ///< Polyak coefficient of the targets, in (0, 1]
  int batch_size = 256;                ///< transitions per update (buffers are sized for it), >= 1
  /// Entropy target in nats; unset = -act_dim (SB3 "auto"). Finite if set.
  std::optional<float> target_entropy;
  float initial_alpha = 1.0f;          ///< initial entropy coefficient (SB3 "auto" = 1), > 0
  /// Identifies the observation layout; written into policy files and checkpoints.
  std::uint64_t obs_spec_hash = 0;

  /// Throws common::ConfigError naming "sac.<field>" and its value.
  void validate() const;
};

/// Figures of one update (means over the batch).
struct SacStats {
  float critic_loss = 0;  ///< 0.5 sum_k mean (Q_k(s,a) - y)^2
  float actor_loss = 0;   ///< mean (alpha log pi - min_k Q_k(s, a~))
  float alpha = 0;        ///< entropy coefficient used in this update (before its step)
  float entropy = 0;      ///< -mean log pi(a~|s), nats
  float mean_q = 0;       ///< mean of (Q_1 + Q_2)/2 at the batch's (s, a), before the step
};

class Sac {
 public:
  /// obs_dim, act_dim >= 1; config is validated (ConfigError). All randomness
  /// (initialisation, policy noise) comes from an Rng seeded with `seed`.
  Sac(int obs_dim, int act_dim, const SacConfig& config, std::uint64_t seed);
  ~Sac();
  Sac(Sac&&) noexcept;
  Sac& operator=(Sac&&) noexcept;

  /// 1: update() on the calling thread (the default); 2: with a helper thread
  /// on `helper_cpus` (empty: the caller's CPU set), same results. Returns
  /// why the CPU set was not applied (the helper then runs unpinned), or "".
  std::string set_update_threads(int threads, const std::vector<int>& helper_cpus = {});
  int update_threads() const { return helper_ ? 2 : 1; }
  /// With a helper: its jobs run there / taken back by the caller because the
  /// helper had not started them (a busy machine). {0, 0} without one.
  std::pair<std::uint64_t, std::uint64_t> helper_jobs() const;

  /// One gradient step of critics, actor and alpha, then the Polyak update.
  /// batch: obs/next_obs batch x obs_dim, action batch x act_dim in [-1, 1],
  /// reward and terminal of size batch (batch >= 1; batch_size avoids
  /// allocation).
  SacStats update(const common::TransitionBatch& batch);

  /// The current actor (copy it, or publish its network().parameters()).
  const common::GaussianPolicy& policy() const { return actor_; }
  /// Critic k (0 or 1) and its Polyak target.
  const common::Mlp& critic(int k) const { return k == 0 ? q1_ : q2_; }
  const common::Mlp& target_critic(int k) const { return k == 0 ? q1_target_ : q2_target_; }
  float alpha() const;
  float log_alpha() const { return log_alpha_; }
  float target_entropy() const { return target_entropy_; }
  std::int64_t update_count() const { return update_count_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  const SacConfig& config() const { return config_; }

  /// Writes actor, critics, targets, all Adam states, log_alpha, the update
  /// count and the RNG state to `path` atomically. Format: a checksummed
  /// header (magic "MACTSAC", version, dims, hidden sizes, obs-spec hash,
  /// update count, log_alpha, RNG) followed by five Mlp records
  /// (common/nn/serialization.h) and the checksummed Adam states.
  void save_checkpoint(const std::string& path) const;
  /// Restores everything save_checkpoint wrote. The file must match this
  /// Sac's obs_dim, act_dim, hidden sizes and obs_spec_hash; otherwise, or if it
  /// is corrupt, throws ConfigError naming the file, and *this is unchanged.
  void load_checkpoint(const std::string& path);
  /// The same record inside a larger file (the learner service's checkpoint).
  void write_checkpoint(common::BinaryWriter& writer) const;
  /// Reads a record written by write_checkpoint (same checks; no end-of-file check).
  void read_checkpoint(common::BinaryReader& reader);

  /// Floating-point operations of the matrix products in one update() at
  /// `batch` (2 per multiply-add). With F(net) = sum_l n_l n_{l+1} (multiply-
  /// adds per sample of one forward) and n_0 n_1 the first-layer term:
  ///   actor:   forward on s and s' (2 F_a), backward with parameter
  ///            gradients (F_a for dW, F_a - n_0 n_1 for dX of layers >= 1)
  ///   critics, each of 2: forward on (s', a') target, (s, a), (s, a~) (3 F_c);
  ///            backward on (s, a) with parameter gradients (2 F_c - n_0 n_1);
  ///            backward on (s, a~) for the action gradient only
  ///            (F_c - n_0 n_1 + act_dim n_1)
  ///   flops = 2 * batch * (4 F_a - n0n1_a + 2 (6 F_c - 2 n0n1_c + act_dim n1_c))
  /// Element-wise work (ReLU, tanh, Adam) is not counted.
  static double gemm_flops_per_update(int obs_dim, int act_dim,
                                      const std::vector<int>& hidden_sizes, int batch);

 private:
  void sample_actions(const common::RowMatrix& head, common::RowMatrix& action,
                      Eigen::VectorXf& log_prob, bool keep_for_backward);
  // The halves of update(): critic k's share of each phase. Job k = 1 is what
  // the helper runs when there is one (run_job); the caller runs k = 0 first
  // and k = 1 after it when there is none.
  enum Phase : int { kTargetQ = 0, kCriticStep = 1, kActorLossForward = 2, kActorLossBackward = 3 };
  // Jobs that are not a critic's half: the actor's forward on s, and the
  // weight gradient of its layer deferred_actor_layer() during its backward.
  enum Job : int { kActorForwardObs = 4, kActorWeightGradient = 5 };
  void critic_half(int phase, int k);
  // A phase's job (or a Job) is the helper's part: begin_job hands it to the
  // helper (if any), finish_job waits for it or, without a helper, runs it.
  // The caller may do other work in between; for a phase that is critic 0's
  // half (finish_phase).
  static void run_job(void* self, int job);
  void begin_job(int job);
  void finish_job(int job);
  void finish_phase(int phase) {
    critic_half(phase, 0);
    finish_job(phase);
  }
  void run_phase(int phase) {
    begin_job(phase);
    finish_phase(phase);
  }
  // The last hidden layer (its dz is ready right after the small output layer).
  int deferred_actor_layer() const { return actor_.network().num_layers() - 2; }
  // The actor's backward into grad_actor_, with the helper's share.
  void actor_backward();
  static void actor_gradient_ready(void* self);

  int obs_dim_;
  int act_dim_;
  SacConfig config_;
  float target_entropy_;
  common::Rng rng_;

  // Parameters (hot, updated every step).
  common::GaussianPolicy actor_;
  common::Mlp q1_, q2_, q1_target_, q2_target_;
  float log_alpha_;
  std::int64_t update_count_ = 0;

  // Optimisers.
  common::AdamConfig actor_adam_config_, critic_adam_config_, alpha_adam_config_;
  common::AdamState actor_adam_, q1_adam_, q2_adam_, alpha_adam_;

  // Preallocated scratch, batch x width each.
  common::MlpWorkspace actor_ws_, actor_next_ws_, q1_ws_, q2_ws_, q1_target_ws_, q2_target_ws_;
  common::RowMatrix noise_, std_, pre_tanh_, clamp_mask_, action_pi_, next_action_;
  common::RowMatrix grad_q_out_, grad_action_1_, grad_action_2_, grad_head_;
  Eigen::VectorXf log_prob_, next_log_prob_, target_q_;
  Eigen::VectorXf grad_actor_, grad_q1_, grad_q2_, grad_alpha_, log_alpha_vector_;
  // Per update: its batch, 1 / batch, and each critic's mean Q and squared error.
  const common::TransitionBatch* batch_ = nullptr;
  float inv_b_ = 0.0f;
  common::RowMatrix grad_q_out_2_;
  float q_mean_[2] = {0.0f, 0.0f};
  float q_sq_err_[2] = {0.0f, 0.0f};
  Eigen::VectorXf q1_is_min_;

  std::unique_ptr<UpdateHelper> helper_;
};

}  // namespace mact::learner
