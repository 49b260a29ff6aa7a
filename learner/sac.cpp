// GCC 12 with -march=native on an AVX-512 machine reports a false
// -Wuninitialized inside its own avx512fintrin.h (the _mm512_undefined_*
// operand of masked intrinsics) where Eigen's vectorised exp/log in
// sample_actions() is instantiated out of line. It must be off where that
// header is first included, i.e. before everything.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include "learner/sac.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <utility>

#include "common/check.h"
#include "common/nn/serialization.h"
#include "common/util/config_error.h"
#include "learner/update_helper.h"

namespace mact::learner {

using common::ConfigError;
using common::GaussianPolicy;
using common::Mlp;
using common::RowMatrix;
using common::kHalfLog2Pi;
using common::kLog2;

namespace {

constexpr char kSacMagic[8] = {'M', 'A', 'C', 'T', 'S', 'A', 'C', '\0'};
constexpr std::uint32_t kSacFormatVersion = 1;

std::vector<int> critic_sizes(int obs_dim, int act_dim, const std::vector<int>& hidden) {
  std::vector<int> sizes;
  sizes.push_back(obs_dim + act_dim);
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(1);
  return sizes;
}

std::vector<int> actor_sizes(int obs_dim, int act_dim, const std::vector<int>& hidden) {
  std::vector<int> sizes;
  sizes.push_back(obs_dim);
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(2 * act_dim);
  return sizes;
}

double forward_macs(const std::vector<int>& sizes) {
  double macs = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) macs += double(sizes[l]) * sizes[l + 1];
  return macs;
}

}  // namespace

void SacConfig::validate() const {
  const std::string context = "sac";
  common::require(!hidden_sizes.empty(), context, "hidden_sizes.size", 0.0, "at least 1");
  for (std::size_t i = 0; i < hidden_sizes.size(); ++i) {
    common::require_in_range(context, "hidden_sizes[" + std::to_string(i) + "]", hidden_sizes[i],
                             1, 4096);
  }
  common::require_positive(context, "actor_learning_rate", actor_learning_rate);
  common::require_positive(context, "critic_learning_rate", critic_learning_rate);
  common::require_positive(context, "alpha_learning_rate", alpha_learning_rate);
  common::require_in_range(context, "gamma", gamma, 0.0, 1.0);
  common::require(std::isfinite(tau) && tau > 0.0f && tau <= 1.0f, context, "tau", tau,
                  "in (0, 1]");
  common::require(batch_size >= 1, context, "batch_size", batch_size, ">= 1");
  if (target_entropy.has_value()) {
    common::require(std::isfinite(*target_entropy), context, "target_entropy", *target_entropy,
                    "finite");
  }
  common::require_positive(context, "initial_alpha", initial_alpha);
}

Sac::Sac(int obs_dim, int act_dim, const SacConfig& config, std::uint64_t seed)
    : obs_dim_(obs_dim), act_dim_(act_dim), config_(config), rng_(seed) {
  config_.validate();
  MACT_CHECK(obs_dim >= 1 && act_dim >= 1) << "obs_dim " << obs_dim << ", act_dim " << act_dim;
  target_entropy_ = config_.target_entropy.value_or(-static_cast<float>(act_dim));
  actor_ = GaussianPolicy(obs_dim, act_dim, config_.hidden_sizes, config_.obs_spec_hash, rng_);
  q1_ = Mlp(critic_sizes(obs_dim, act_dim, config_.hidden_sizes), rng_);
  q2_ = Mlp(critic_sizes(obs_dim, act_dim, config_.hidden_sizes), rng_);
  q1_target_ = q1_;
  q2_target_ = q2_;
  log_alpha_ = std::log(config_.initial_alpha);

  actor_adam_config_.learning_rate = config_.actor_learning_rate;
  critic_adam_config_.learning_rate = config_.critic_learning_rate;
  alpha_adam_config_.learning_rate = config_.alpha_learning_rate;
  actor_adam_ = common::AdamState(actor_.network().num_parameters());
  q1_adam_ = common::AdamState(q1_.num_parameters());
  q2_adam_ = common::AdamState(q2_.num_parameters());
  alpha_adam_ = common::AdamState(1);
  grad_alpha_.resize(1);
  log_alpha_vector_.resize(1);

  // Warm every buffer up with a zero batch so update() at batch_size allocates nothing.
  const int b = config_.batch_size;
  const RowMatrix obs = RowMatrix::Zero(b, obs_dim);
  const RowMatrix act = RowMatrix::Zero(b, act_dim);
  const RowMatrix dq = RowMatrix::Zero(b, 1);
  actor_.network().forward(obs, actor_ws_);
  actor_.network().forward(obs, actor_next_ws_);
  RowMatrix head_grad = RowMatrix::Zero(b, 2 * act_dim);
  actor_.network().backward(obs, head_grad, actor_ws_, &grad_actor_);
  // hidden_sizes is not empty, so the actor has a hidden layer to defer.
  actor_.network().backward_deferring(obs, head_grad, actor_ws_, &grad_actor_,
                                      deferred_actor_layer(), [](void*) {}, nullptr);
  actor_.network().deferred_weight_gradient(obs, actor_ws_, deferred_actor_layer(), &grad_actor_);
  for (auto* ws : {&q1_ws_, &q2_ws_, &q1_target_ws_, &q2_target_ws_}) {
    q1_.forward(obs, act, *ws);
    q1_.backward(obs, act, dq, *ws, &grad_q1_, nullptr, &grad_action_1_);
  }
  grad_q2_.resize(q2_.num_parameters());
  grad_action_2_.resize(b, act_dim);
  for (auto* m : {&noise_, &std_, &pre_tanh_, &clamp_mask_, &action_pi_, &next_action_}) {
    m->resize(b, act_dim);
  }
  grad_q_out_.resize(b, 1);
  grad_q_out_2_.resize(b, 1);
  q1_is_min_.resize(b);
  grad_head_.resize(b, 2 * act_dim);
  log_prob_.resize(b);
  next_log_prob_.resize(b);
  target_q_.resize(b);
}

Sac::~Sac() = default;
Sac::Sac(Sac&&) noexcept = default;
Sac& Sac::operator=(Sac&&) noexcept = default;

float Sac::alpha() const { return std::exp(log_alpha_); }

void Sac::sample_actions(const RowMatrix& head, RowMatrix& action, Eigen::VectorXf& log_prob,
                         bool keep_for_backward) {
  const Eigen::Index batch = head.rows();
  const int a = act_dim_;
  noise_.resize(batch, a);
  std_.resize(batch, a);
  pre_tanh_.resize(batch, a);
  action.resize(batch, a);
  log_prob.resize(batch);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (Eigen::Index i = 0; i < noise_.size(); ++i) noise_.data()[i] = normal(rng_);

  const auto raw_log_std = head.rightCols(a).array();
  if (keep_for_backward) {
    clamp_mask_.resize(batch, a);
    // torch.clamp passes the gradient inside [min, max] only.
    clamp_mask_ = (raw_log_std >= GaussianPolicy::kLogStdMin &&
                   raw_log_std <= GaussianPolicy::kLogStdMax)
                      .cast<float>();
  }
  // std_ holds log_std first, then std.
  std_ = raw_log_std.cwiseMax(GaussianPolicy::kLogStdMin).cwiseMin(GaussianPolicy::kLogStdMax);
  log_prob = -(0.5f * noise_.array().square() + std_.array()).rowwise().sum() -
             static_cast<float>(a) * kHalfLog2Pi;
  std_ = std_.array().exp();
  pre_tanh_ = head.leftCols(a).array() + std_.array() * noise_.array();
  action = pre_tanh_.array().tanh();
  // log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)), stable for large |u|;
  // softplus(x) = max(x, 0) + log(1 + e^-|x|) (vectorised log; 1 + e^-|x| is in
  // (1, 2], so log1p buys nothing at float precision).
  const auto u = pre_tanh_.array();
  const auto minus_2u = -2.0f * u;
  log_prob -= (2.0f * (kLog2 - u - (minus_2u.cwiseMax(0.0f) + (1.0f + (-minus_2u.abs()).exp()).log())))
                  .rowwise()
                  .sum()
                  .matrix();
}

SacStats Sac::update(const common::TransitionBatch& batch) {
  const int b = batch.size();
  MACT_CHECK(b >= 1) << "empty batch";
  MACT_CHECK(batch.obs.cols() == obs_dim_ && batch.next_obs.cols() == obs_dim_ &&
             batch.next_obs.rows() == b && batch.action.rows() == b &&
             batch.action.cols() == act_dim_ && batch.reward.size() == b &&
             batch.terminal.size() == b)
      << "batch shapes do not match obs_dim " << obs_dim_ << ", act_dim " << act_dim_;
  batch_ = &batch;
  inv_b_ = 1.0f / static_cast<float>(b);
  const float inv_b = inv_b_;
  const float alpha_now = alpha();
  const Mlp& actor_net = actor_.network();
  SacStats stats;
  stats.alpha = alpha_now;

  // ---- target y = r + gamma (1 - d) (min Qtarg(s', a') - alpha log pi(a'|s')) ----
  begin_job(kActorForwardObs);  // the policy at s, sampled in the critic step
  actor_net.forward(batch.next_obs, actor_next_ws_);
  sample_actions(actor_next_ws_.output(), next_action_, next_log_prob_, false);
  finish_job(kActorForwardObs);
  run_phase(kTargetQ);
  target_q_ = batch.reward.array() +
              config_.gamma * (1.0f - batch.terminal.array()) *
                  (q1_target_ws_.output().col(0).array().min(q2_target_ws_.output().col(0).array()) -
                   alpha_now * next_log_prob_.array());

  // ---- critics: 0.5 sum_k mean (Q_k - y)^2, each critic's step and Polyak
  // update (its target is not used again in this update) ----
  begin_job(kCriticStep);
  // Meanwhile: the policy sample at s (kept for the actor step) and the alpha step.
  sample_actions(actor_ws_.output(), action_pi_, log_prob_, true);
  stats.entropy = -log_prob_.mean();
  // d/dlog_alpha of -mean(log_alpha (log pi + target_entropy)).
  grad_alpha_[0] = -(log_prob_.mean() + target_entropy_);
  log_alpha_vector_[0] = log_alpha_;
  common::adam_step(alpha_adam_config_, alpha_adam_, log_alpha_vector_, grad_alpha_);
  log_alpha_ = log_alpha_vector_[0];
  finish_phase(kCriticStep);
  stats.mean_q = 0.5f * (q_mean_[0] + q_mean_[1]);
  stats.critic_loss = 0.5f * (q_sq_err_[0] + q_sq_err_[1]);

  // ---- actor: mean (alpha log pi - min_k Q_k(s, a~)), critics after their step ----
  run_phase(kActorLossForward);
  {
    const auto q1 = q1_ws_.output().col(0).array();
    const auto q2 = q2_ws_.output().col(0).array();
    // Only the minimising critic gets a gradient (torch.min semantics; ties go to Q1).
    q1_is_min_ = (q1 <= q2).cast<float>();
    stats.actor_loss = (alpha_now * log_prob_.array() - q1.min(q2)).mean();
  }
  run_phase(kActorLossBackward);
  {
    const int a = act_dim_;
    // dL/du = alpha/B * dlogpi/du + dL/da * (1 - tanh^2 u), dlogpi/du = 2 tanh(u)
    // (derivative of -log(1 - tanh^2 u)); the Gaussian term is constant under
    // the reparameterisation u = mean + std * n.
    const auto act = action_pi_.array();
    auto grad_u = grad_head_.leftCols(a).array();
    grad_u = (alpha_now * inv_b * 2.0f) * act +
             (grad_action_1_.array() + grad_action_2_.array()) * (1.0f - act.square());
    // dL/dlog_std = -alpha/B (from -log std) + dL/du * std * n, zero where clamped.
    grad_head_.rightCols(a).array() =
        (grad_u * std_.array() * noise_.array() - alpha_now * inv_b) * clamp_mask_.array();
  }
  actor_backward();
  common::adam_step(actor_adam_config_, actor_adam_, actor_.network().parameters(), grad_actor_);
  batch_ = nullptr;
  ++update_count_;
  return stats;
}

void Sac::critic_half(int phase, int k) {
  const common::TransitionBatch& batch = *batch_;
  Mlp& q = k == 0 ? q1_ : q2_;
  common::MlpWorkspace& ws = k == 0 ? q1_ws_ : q2_ws_;
  RowMatrix& grad_out = k == 0 ? grad_q_out_ : grad_q_out_2_;
  switch (phase) {
    case kTargetQ:
      (k == 0 ? q1_target_ : q2_target_).forward(batch.next_obs, next_action_, k == 0 ? q1_target_ws_ : q2_target_ws_);
      return;
    case kCriticStep: {
      q.forward(batch.obs, batch.action, ws);
      const auto qk = ws.output().col(0).array();
      q_mean_[k] = qk.mean();
      q_sq_err_[k] = (qk - target_q_.array()).square().mean();
      grad_out.col(0) = (qk - target_q_.array()) * inv_b_;
      Eigen::VectorXf& grad = k == 0 ? grad_q1_ : grad_q2_;
      q.backward(batch.obs, batch.action, grad_out, ws, &grad, nullptr, nullptr);
      common::adam_step(critic_adam_config_, k == 0 ? q1_adam_ : q2_adam_, q.parameters(), grad);
      common::polyak_update(q.parameters(), (k == 0 ? q1_target_ : q2_target_).parameters(), config_.tau);
      return;
    }
    case kActorLossForward:
      q.forward(batch.obs, action_pi_, ws);
      return;
    case kActorLossBackward:
      if (k == 0) {
        grad_out.col(0) = -inv_b_ * q1_is_min_.array();
      } else {
        grad_out.col(0) = -inv_b_ * (1.0f - q1_is_min_.array());
      }
      q.backward(batch.obs, action_pi_, grad_out, ws, nullptr, nullptr, k == 0 ? &grad_action_1_ : &grad_action_2_);
      return;
    default:
      MACT_CHECK(false) << "unknown update phase " << phase;
  }
}

std::pair<std::uint64_t, std::uint64_t> Sac::helper_jobs() const {
  if (!helper_) return {0, 0};
  return {helper_->jobs_by_helper(), helper_->jobs_by_caller()};
}

void Sac::run_job(void* self, int job) {
  Sac& sac = *static_cast<Sac*>(self);
  switch (job) {
    case kActorForwardObs:
      sac.actor_.network().forward(sac.batch_->obs, sac.actor_ws_);
      return;
    case kActorWeightGradient:
      sac.actor_.network().deferred_weight_gradient(sac.batch_->obs, sac.actor_ws_,
                                                    sac.deferred_actor_layer(), &sac.grad_actor_);
      return;
    default:
      sac.critic_half(job, 1);
  }
}

void Sac::begin_job(int job) {
  if (helper_) helper_->start(&Sac::run_job, this, job);
}

void Sac::finish_job(int job) {
  if (helper_) {
    helper_->wait();
  } else {
    run_job(this, job);
  }
}

void Sac::actor_gradient_ready(void* self) { static_cast<Sac*>(self)->begin_job(kActorWeightGradient); }

void Sac::actor_backward() {
  const Mlp& net = actor_.network();
  if (!helper_) {
    net.backward(batch_->obs, grad_head_, actor_ws_, &grad_actor_);
    return;
  }
  net.backward_deferring(batch_->obs, grad_head_, actor_ws_, &grad_actor_, deferred_actor_layer(),
                         &Sac::actor_gradient_ready, this);
  finish_job(kActorWeightGradient);
}

std::string Sac::set_update_threads(int threads, const std::vector<int>& helper_cpus) {
  MACT_CHECK(threads == 1 || threads == 2) << "update threads " << threads << ", expected 1 or 2";
  helper_.reset();
  if (threads == 1) return "";
  Eigen::initParallel();
  helper_ = std::make_unique<UpdateHelper>(helper_cpus);
  return helper_->affinity_error();
}

double Sac::gemm_flops_per_update(int obs_dim, int act_dim, const std::vector<int>& hidden_sizes,
                                  int batch) {
  const std::vector<int> actor = actor_sizes(obs_dim, act_dim, hidden_sizes);
  const std::vector<int> critic = critic_sizes(obs_dim, act_dim, hidden_sizes);
  const double f_a = forward_macs(actor);
  const double f_c = forward_macs(critic);
  const double first_a = double(actor[0]) * actor[1];
  const double first_c = double(critic[0]) * critic[1];
  const double macs =
      4.0 * f_a - first_a + 2.0 * (6.0 * f_c - 2.0 * first_c + double(act_dim) * critic[1]);
  return 2.0 * batch * macs;
}

void Sac::save_checkpoint(const std::string& path) const {
  common::write_file_atomically(path, [&](common::BinaryWriter& writer) { write_checkpoint(writer); });
}

void Sac::load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open SAC checkpoint");
  common::BinaryReader reader(in, path);
  read_checkpoint(reader);
  reader.expect_end();
}

void Sac::write_checkpoint(common::BinaryWriter& writer) const {
  {
    common::write_checkpoint_header(writer, kSacMagic, kSacFormatVersion, obs_dim_, act_dim_);
    writer.u32(static_cast<std::uint32_t>(config_.hidden_sizes.size()));
    for (const int h : config_.hidden_sizes) writer.i32(h);
    writer.u64(config_.obs_spec_hash);
    writer.i64(update_count_);
    writer.f32(log_alpha_);
    std::ostringstream rng_state;
    rng_state << rng_;
    writer.string(rng_state.str());
    writer.checksum();
    actor_.write(writer);
    for (const Mlp* q : {&q1_, &q2_, &q1_target_, &q2_target_}) {
      common::write_mlp(writer, *q, config_.obs_spec_hash, common::NetworkRole::kQCritic);
    }
    common::write_adam_state(writer, actor_adam_);
    common::write_adam_state(writer, q1_adam_);
    common::write_adam_state(writer, q2_adam_);
    common::write_adam_state(writer, alpha_adam_);
    writer.checksum();
  }
}

void Sac::read_checkpoint(common::BinaryReader& reader) {
  common::read_checkpoint_header(reader, kSacMagic, kSacFormatVersion, obs_dim_, act_dim_, "SAC");
  const std::uint32_t hidden_count = reader.u32("hidden_sizes");
  if (hidden_count != config_.hidden_sizes.size()) {
    reader.fail("hidden_sizes", std::to_string(hidden_count) + " layers, expected " +
                                    std::to_string(config_.hidden_sizes.size()));
  }
  for (const int expected : config_.hidden_sizes) {
    const std::int32_t h = reader.i32("hidden_sizes");
    if (h != expected) {
      reader.fail("hidden_sizes", std::to_string(h) + ", expected " + std::to_string(expected));
    }
  }
  const std::uint64_t hash = reader.u64("obs_spec_hash");
  if (hash != config_.obs_spec_hash) reader.fail("obs_spec_hash", "differs from this learner's");
  const std::int64_t update_count = reader.i64("update_count");
  if (update_count < 0) reader.fail("update_count", "negative");
  const float log_alpha = reader.f32("log_alpha");
  if (!std::isfinite(log_alpha)) reader.fail("log_alpha", "not finite");
  const std::string rng_text = reader.string("rng_state");
  common::Rng rng;
  {
    std::istringstream rng_in(rng_text);
    rng_in >> rng;
    if (!rng_in) reader.fail("rng_state", "unreadable");
  }
  reader.checksum("header_checksum");

  const std::vector<int> a_sizes = actor_sizes(obs_dim_, act_dim_, config_.hidden_sizes);
  const std::vector<int> c_sizes = critic_sizes(obs_dim_, act_dim_, config_.hidden_sizes);
  GaussianPolicy actor = GaussianPolicy::read(reader, hash, a_sizes);
  Mlp q[4];
  for (Mlp& net : q) net = common::read_mlp(reader, hash, common::NetworkRole::kQCritic, c_sizes);
  common::AdamState actor_adam = common::read_adam_state(reader, actor.network().num_parameters(), "adam_actor");
  common::AdamState q1_adam = common::read_adam_state(reader, q[0].num_parameters(), "adam_critic_1");
  common::AdamState q2_adam = common::read_adam_state(reader, q[1].num_parameters(), "adam_critic_2");
  common::AdamState alpha_adam = common::read_adam_state(reader, 1, "adam_alpha");
  reader.checksum("optimiser_checksum");

  // Everything validated: commit.
  actor_ = std::move(actor);
  q1_ = std::move(q[0]);
  q2_ = std::move(q[1]);
  q1_target_ = std::move(q[2]);
  q2_target_ = std::move(q[3]);
  actor_adam_ = std::move(actor_adam);
  q1_adam_ = std::move(q1_adam);
  q2_adam_ = std::move(q2_adam);
  alpha_adam_ = std::move(alpha_adam);
  log_alpha_ = log_alpha;
  update_count_ = update_count;
  rng_ = rng;
}

}  // namespace mact::learner
