#include "learner/ppo.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <utility>

#include "common/check.h"
#include "common/nn/serialization.h"
#include "common/util/config_error.h"

namespace mact::learner {

using common::ConfigError;
using common::GaussianPolicy;
using common::Mlp;
using common::RowMatrix;
using common::kHalfLog2Pi;

namespace {

constexpr char kPpoMagic[8] = {'M', 'A', 'C', 'T', 'P', 'P', 'O', '\0'};
constexpr std::uint32_t kPpoFormatVersion = 1;
// Entropy of N(0, 1) per dimension: 0.5 log(2 pi e).
constexpr float kGaussianEntropyOffset = 0.5f + kHalfLog2Pi;
// PPO implementations start the mean head near zero (orthogonal init, gain 0.01).
constexpr float kMeanHeadScale = 0.01f;

std::vector<int> with_ends(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> sizes;
  sizes.push_back(in);
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  return sizes;
}

void validate_widths(const std::string& context, const std::string& field,
                     const std::vector<int>& sizes) {
  common::require(!sizes.empty(), context, field + ".size", 0.0, "at least 1");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    common::require_in_range(context, field + "[" + std::to_string(i) + "]", sizes[i], 1, 4096);
  }
}

void write_sizes(common::BinaryWriter& writer, const std::vector<int>& sizes) {
  writer.u32(static_cast<std::uint32_t>(sizes.size()));
  for (const int h : sizes) writer.i32(h);
}

void read_sizes(common::BinaryReader& reader, const std::vector<int>& expected, const char* field) {
  const std::uint32_t count = reader.u32(field);
  if (count != expected.size()) {
    reader.fail(field, std::to_string(count) + " layers, expected " + std::to_string(expected.size()));
  }
  for (const int e : expected) {
    const std::int32_t h = reader.i32(field);
    if (h != e) reader.fail(field, std::to_string(h) + ", expected " + std::to_string(e));
  }
}

}  // namespace

void PpoConfig::validate() const {
  const std::string c = "ppo";
  validate_widths(c, "hidden_sizes", hidden_sizes);
  validate_widths(c, "value_hidden_sizes", value_hidden_sizes);
  common::require_positive(c, "learning_rate", learning_rate);
  common::require_in_range(c, "gamma", gamma, 0.0, 1.0);
  common::require_in_range(c, "gae_lambda", gae_lambda, 0.0, 1.0);
  common::require(std::isfinite(clip_range) && clip_range > 0.0f && clip_range < 1.0f, c,
                  "clip_range", clip_range, "in (0, 1)");
  common::require_non_negative(c, "value_clip_range", value_clip_range);
  common::require_non_negative(c, "entropy_coef", entropy_coef);
  common::require_positive(c, "value_coef", value_coef);
  common::require_positive(c, "max_grad_norm", max_grad_norm);
  common::require(epochs >= 1 && epochs <= 1000, c, "epochs", epochs, "in [1, 1000]");
  common::require(minibatch_size >= 2 && minibatch_size <= (1 << 20), c, "minibatch_size",
                  minibatch_size, "in [2, 1048576]");
  common::require_in_range(c, "log_std_init", log_std_init, -5.0, 1.0);
}

void compute_gae(int num_steps, int num_sequences, std::span<const float> reward,
                 std::span<const float> value, std::span<const std::uint8_t> terminal,
                 std::span<const std::uint8_t> truncated, std::span<const float> bootstrap_value,
                 float gamma, float lambda, std::span<float> advantage, std::span<float> ret) {
  MACT_CHECK(num_steps >= 0 && num_sequences >= 1) << num_steps << " x " << num_sequences;
  const auto n = static_cast<std::size_t>(num_steps) * static_cast<std::size_t>(num_sequences);
  MACT_CHECK(reward.size() >= n && value.size() >= n && terminal.size() >= n &&
             truncated.size() >= n && bootstrap_value.size() >= n && advantage.size() >= n &&
             ret.size() >= n)
      << "GAE spans shorter than " << n;
  const auto stride = static_cast<std::size_t>(num_sequences);
  for (int t = num_steps - 1; t >= 0; --t) {
    const bool last = t == num_steps - 1;
    for (std::size_t s = 0; s < stride; ++s) {
      const std::size_t i = static_cast<std::size_t>(t) * stride + s;
      const bool is_terminal = terminal[i] != 0;
      const bool cut = is_terminal || truncated[i] != 0 || last;
      const float next_value =
          is_terminal ? 0.0f : (cut ? bootstrap_value[i] : value[i + stride]);
      const float delta = reward[i] + gamma * next_value - value[i];
      const float a = delta + (cut ? 0.0f : gamma * lambda * advantage[i + stride]);
      advantage[i] = a;
      ret[i] = a + value[i];
    }
  }
}

SurrogateTerm clipped_surrogate(float log_prob_new, float log_prob_old, float advantage,
                                float clip_range) {
  const float rho = std::exp(log_prob_new - log_prob_old);
  const float rho_clipped = std::clamp(rho, 1.0f - clip_range, 1.0f + clip_range);
  SurrogateTerm term;
  const float unclipped = rho * advantage;
  const float clipped = rho_clipped * advantage;
  term.clipped = rho != rho_clipped;
  if (unclipped <= clipped) {
    term.value = unclipped;
    term.gradient = unclipped;  // d(rho A)/d log_prob_new = rho A
  } else {
    term.value = clipped;
    term.gradient = 0.0f;
  }
  return term;
}

float clip_gradient_norm(Eigen::Ref<Eigen::VectorXf> gradient, float max_norm) {
  MACT_CHECK(max_norm > 0.0f) << "max_norm " << max_norm;
  const float norm = gradient.norm();
  // torch.nn.utils.clip_grad_norm_: scale by max / (norm + 1e-6) when above.
  if (std::isfinite(norm) && norm > max_norm) gradient *= max_norm / (norm + 1e-6f);
  return norm;
}

PpoRollout::PpoRollout(int steps, int sequences, int obs_dim, int act_dim)
    : num_steps(steps), num_sequences(sequences) {
  MACT_CHECK(steps >= 1 && sequences >= 1 && obs_dim >= 1 && act_dim >= 1)
      << steps << " steps, " << sequences << " sequences, dims " << obs_dim << "/" << act_dim;
  const Eigen::Index n = static_cast<Eigen::Index>(steps) * sequences;
  obs = RowMatrix::Zero(n, obs_dim);
  pre_tanh = RowMatrix::Zero(n, act_dim);
  for (Eigen::VectorXf* v : {&log_prob, &value, &reward, &bootstrap_value, &advantage, &ret}) {
    *v = Eigen::VectorXf::Zero(n);
  }
  terminal.assign(static_cast<std::size_t>(n), 0);
  truncated.assign(static_cast<std::size_t>(n), 0);
  valid.assign(static_cast<std::size_t>(n), 0);
}

Ppo::Ppo(int obs_dim, int act_dim, const PpoConfig& config, std::uint64_t seed)
    : obs_dim_(obs_dim), act_dim_(act_dim), config_(config), rng_(seed) {
  config_.validate();
  MACT_CHECK(obs_dim >= 1 && act_dim >= 1) << "obs_dim " << obs_dim << ", act_dim " << act_dim;
  policy_ = GaussianPolicy(obs_dim, act_dim, config_.hidden_sizes, config_.obs_spec_hash, rng_);
  {
    Mlp& net = policy_.network();
    const int last = net.num_layers() - 1;
    auto weight = net.weight(last);
    auto bias = net.bias(last);
    weight.leftCols(act_dim) *= kMeanHeadScale;
    bias.head(act_dim).setZero();
    // State-independent log_std: zero weights (never trained), bias = log_std.
    weight.rightCols(act_dim).setZero();
    bias.tail(act_dim).setConstant(config_.log_std_init);
  }
  value_ = Mlp(with_ends(obs_dim, config_.value_hidden_sizes, 1), rng_);
  adam_config_.learning_rate = config_.learning_rate;
  policy_adam_ = common::AdamState(policy_.network().num_parameters());
  value_adam_ = common::AdamState(value_.num_parameters());

  // Warm the minibatch buffers so that update() allocates nothing.
  const int b = config_.minibatch_size;
  mb_obs_ = RowMatrix::Zero(b, obs_dim);
  mb_pre_tanh_ = RowMatrix::Zero(b, act_dim);
  grad_head_ = RowMatrix::Zero(b, 2 * act_dim);
  grad_value_out_ = RowMatrix::Zero(b, 1);
  for (Eigen::VectorXf* v : {&mb_log_prob_, &mb_value_old_, &mb_advantage_, &mb_return_}) {
    *v = Eigen::VectorXf::Zero(b);
  }
  policy_.network().forward(mb_obs_, policy_ws_);
  policy_.network().backward(mb_obs_, grad_head_, policy_ws_, &grad_policy_);
  value_.forward(mb_obs_, value_ws_);
  value_.backward(mb_obs_, grad_value_out_, value_ws_, &grad_value_);
}

Eigen::VectorXf Ppo::log_std() const {
  const Mlp& net = policy_.network();
  return net.bias(net.num_layers() - 1).tail(act_dim_);
}

void Ppo::act(common::ConstRowMatrixRef obs, RowMatrix& pre_tanh, RowMatrix& actions,
              Eigen::Ref<Eigen::VectorXf> log_prob, Eigen::Ref<Eigen::VectorXf> value) {
  const Eigen::Index batch = obs.rows();
  MACT_CHECK(obs.cols() == obs_dim_ && log_prob.size() == batch && value.size() == batch)
      << "act: obs " << obs.rows() << "x" << obs.cols() << ", log_prob " << log_prob.size()
      << ", value " << value.size();
  policy_.network().forward(obs, act_policy_ws_);
  const RowMatrix& head = act_policy_ws_.output();
  const int a = act_dim_;
  pre_tanh.resize(batch, a);
  actions.resize(batch, a);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (Eigen::Index i = 0; i < batch; ++i) {
    float lp = 0.0f;
    for (int j = 0; j < a; ++j) {
      const float log_std =
          std::clamp(head(i, a + j), GaussianPolicy::kLogStdMin, GaussianPolicy::kLogStdMax);
      const float n = normal(rng_);
      const float u = head(i, j) + std::exp(log_std) * n;
      pre_tanh(i, j) = u;
      actions(i, j) = std::tanh(u);
      lp += -0.5f * n * n - log_std - kHalfLog2Pi;
    }
    log_prob[i] = lp;
  }
  value_.forward(obs, act_value_ws_);
  value = act_value_ws_.output().col(0);
}

void Ppo::values(common::ConstRowMatrixRef obs, Eigen::Ref<Eigen::VectorXf> value) {
  MACT_CHECK(obs.cols() == obs_dim_ && value.size() == obs.rows())
      << "values: obs " << obs.rows() << "x" << obs.cols() << ", value " << value.size();
  value_.forward(obs, act_value_ws_);
  value = act_value_ws_.output().col(0);
}

PpoLoss Ppo::compute_gradients(const PpoRollout& rollout, std::span<const std::int32_t> rows) {
  const int b = static_cast<int>(rows.size());
  MACT_CHECK(b == config_.minibatch_size) << "minibatch of " << b << ", configured "
                                          << config_.minibatch_size;
  const int a = act_dim_;
  const float inv_b = 1.0f / static_cast<float>(b);
  const auto num_rows = rollout.obs.rows();
  for (int i = 0; i < b; ++i) {
    const std::int32_t r = rows[static_cast<std::size_t>(i)];
    MACT_CHECK(r >= 0 && r < num_rows) << "row " << r << " of " << num_rows;
    mb_obs_.row(i) = rollout.obs.row(r);
    mb_pre_tanh_.row(i) = rollout.pre_tanh.row(r);
    mb_log_prob_[i] = rollout.log_prob[r];
    mb_value_old_[i] = rollout.value[r];
    mb_advantage_[i] = rollout.advantage[r];
    mb_return_[i] = rollout.ret[r];
  }
  PpoLoss loss;

  // ---- policy: clipped surrogate + entropy bonus ----
  Mlp& net = policy_.network();
  net.forward(mb_obs_, policy_ws_);
  const RowMatrix& head = policy_ws_.output();
  for (int i = 0; i < b; ++i) {
    float lp = 0.0f;
    for (int j = 0; j < a; ++j) {
      const float log_std =
          std::clamp(head(i, a + j), GaussianPolicy::kLogStdMin, GaussianPolicy::kLogStdMax);
      const float z = (mb_pre_tanh_(i, j) - head(i, j)) * std::exp(-log_std);
      lp += -0.5f * z * z - log_std - kHalfLog2Pi;
      loss.entropy += log_std + kGaussianEntropyOffset;
    }
    const SurrogateTerm term =
        clipped_surrogate(lp, mb_log_prob_[i], mb_advantage_[i], config_.clip_range);
    loss.surrogate -= term.value;
    loss.clipped += term.clipped ? 1 : 0;
    const float log_ratio = lp - mb_log_prob_[i];
    loss.approx_kl += std::expm1(log_ratio) - log_ratio;
    const float grad_lp = -term.gradient * inv_b;  // dL/dlog_prob_new
    for (int j = 0; j < a; ++j) {
      const float raw = head(i, a + j);
      const float log_std = std::clamp(raw, GaussianPolicy::kLogStdMin, GaussianPolicy::kLogStdMax);
      const float inv_std = std::exp(-log_std);
      const float z = (mb_pre_tanh_(i, j) - head(i, j)) * inv_std;
      // d logN/d mean = z / std;  d logN/d log_std = z^2 - 1;  dH/d log_std = 1;
      // torch.clamp passes the gradient inside [min, max] only.
      grad_head_(i, j) = grad_lp * z * inv_std;
      const bool inside = raw >= GaussianPolicy::kLogStdMin && raw <= GaussianPolicy::kLogStdMax;
      grad_head_(i, a + j) =
          inside ? grad_lp * (z * z - 1.0f) - config_.entropy_coef * inv_b : 0.0f;
    }
  }
  net.backward(mb_obs_, grad_head_, policy_ws_, &grad_policy_);
  {
    // Keep log_std state-independent: its weight columns stay zero.
    const int last = net.num_layers() - 1;
    Eigen::Map<RowMatrix> grad_w(grad_policy_.data() + net.weight_offset(last),
                                 net.layer_sizes()[static_cast<std::size_t>(last)], 2 * a);
    grad_w.rightCols(a).setZero();
  }

  // ---- value: 0.5 (V - R)^2, optionally clipped around V_old ----
  value_.forward(mb_obs_, value_ws_);
  const float c = config_.value_clip_range;
  for (int i = 0; i < b; ++i) {
    const float v = value_ws_.output()(i, 0);
    const float err = v - mb_return_[i];
    float sample_loss = 0.5f * err * err;
    float grad = err;
    if (c > 0.0f) {
      const float dv = v - mb_value_old_[i];
      const float err_clipped = mb_value_old_[i] + std::clamp(dv, -c, c) - mb_return_[i];
      const float loss_clipped = 0.5f * err_clipped * err_clipped;
      if (loss_clipped > sample_loss) {
        sample_loss = loss_clipped;
        grad = std::fabs(dv) < c ? err_clipped : 0.0f;
      }
    }
    loss.value += sample_loss;
    grad_value_out_(i, 0) = config_.value_coef * inv_b * grad;
  }
  value_.backward(mb_obs_, grad_value_out_, value_ws_, &grad_value_);

  loss.surrogate *= inv_b;
  loss.entropy *= inv_b;
  loss.value *= inv_b;
  loss.approx_kl *= inv_b;
  return loss;
}

void Ppo::gradient_step(const PpoRollout& rollout, std::span<const std::int32_t> rows,
                        PpoStats& sums) {
  const PpoLoss loss = compute_gradients(rollout, rows);
  sums.policy_grad_norm += clip_gradient_norm(grad_policy_, config_.max_grad_norm);
  common::adam_step(adam_config_, policy_adam_, policy_.network().parameters(), grad_policy_);
  sums.value_grad_norm += clip_gradient_norm(grad_value_, config_.max_grad_norm);
  common::adam_step(adam_config_, value_adam_, value_.parameters(), grad_value_);
  sums.policy_loss += static_cast<float>(loss.surrogate);
  sums.value_loss += static_cast<float>(loss.value);
  sums.approx_kl += static_cast<float>(loss.approx_kl);
  sums.clip_fraction += static_cast<float>(loss.clipped) / static_cast<float>(rows.size());
  ++sums.minibatches;
  ++gradient_steps_;
}

PpoStats Ppo::update(PpoRollout& rollout) {
  const int steps = rollout.steps_filled;
  const int sequences = rollout.num_sequences;
  MACT_CHECK(steps >= 0 && steps <= rollout.num_steps) << "steps_filled " << steps;
  MACT_CHECK(rollout.obs.cols() == obs_dim_ && rollout.pre_tanh.cols() == act_dim_)
      << "rollout dims do not match obs_dim " << obs_dim_ << ", act_dim " << act_dim_;
  const auto n = static_cast<std::size_t>(steps) * static_cast<std::size_t>(sequences);
  PpoStats stats;
  if (n == 0) return stats;
  // An agent that did not act ends nothing and contributes nothing.
  for (std::size_t i = 0; i < n; ++i) {
    if (rollout.valid[i]) continue;
    const auto r = static_cast<Eigen::Index>(i);
    rollout.reward[r] = 0.0f;
    rollout.value[r] = 0.0f;
    rollout.terminal[i] = 1;
  }
  compute_gae(steps, sequences, {rollout.reward.data(), n}, {rollout.value.data(), n},
              rollout.terminal, rollout.truncated, {rollout.bootstrap_value.data(), n},
              config_.gamma, config_.gae_lambda, {rollout.advantage.data(), n},
              {rollout.ret.data(), n});

  indices_.resize(n);
  std::size_t count = 0;
  double sum_a = 0, sum_a2 = 0, sum_r = 0, sum_r2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!rollout.valid[i]) continue;
    const auto r = static_cast<Eigen::Index>(i);
    indices_[count++] = static_cast<std::int32_t>(i);
    const double adv = rollout.advantage[r];
    const double ret = rollout.ret[r];
    sum_a += adv;
    sum_a2 += adv * adv;
    sum_r += ret;
    sum_r2 += ret * ret;
  }
  stats.samples = static_cast<int>(count);
  if (count == 0) return stats;
  const double inv_n = 1.0 / static_cast<double>(count);
  const double var_r = sum_r2 * inv_n - (sum_r * inv_n) * (sum_r * inv_n);
  const double mean_a = sum_a * inv_n;
  const double var_a = std::max(0.0, sum_a2 * inv_n - mean_a * mean_a);
  // R - V_old = A, so Var(R - V_old) = Var(A).
  stats.explained_variance = var_r > 1e-12 ? static_cast<float>(1.0 - var_a / var_r) : 0.0f;
  if (config_.normalize_advantages) {
    const auto m = static_cast<float>(mean_a);
    const auto inv_std = static_cast<float>(1.0 / (std::sqrt(var_a) + 1e-8));
    for (std::size_t k = 0; k < count; ++k) {
      float& adv = rollout.advantage[indices_[k]];
      adv = (adv - m) * inv_std;
    }
  }

  const auto mb = static_cast<std::size_t>(config_.minibatch_size);
  PpoStats sums;
  if (count >= mb) {
    const std::span<std::int32_t> valid_rows(indices_.data(), count);
    for (int epoch = 0; epoch < config_.epochs; ++epoch) {
      std::shuffle(valid_rows.begin(), valid_rows.end(), rng_);
      for (std::size_t start = 0; start + mb <= count; start += mb) {
        gradient_step(rollout, valid_rows.subspan(start, mb), sums);
      }
    }
  }
  if (sums.minibatches > 0) {
    const float inv_m = 1.0f / static_cast<float>(sums.minibatches);
    stats.policy_loss = sums.policy_loss * inv_m;
    stats.value_loss = sums.value_loss * inv_m;
    stats.approx_kl = sums.approx_kl * inv_m;
    stats.clip_fraction = sums.clip_fraction * inv_m;
    stats.policy_grad_norm = sums.policy_grad_norm * inv_m;
    stats.value_grad_norm = sums.value_grad_norm * inv_m;
    stats.minibatches = sums.minibatches;
  }
  const Mlp& net = policy_.network();
  const auto bias = net.bias(net.num_layers() - 1);
  for (int j = 0; j < act_dim_; ++j) {
    const float ls = std::clamp(bias[act_dim_ + j], GaussianPolicy::kLogStdMin, GaussianPolicy::kLogStdMax);
    stats.entropy += ls + kGaussianEntropyOffset;
    stats.std += std::exp(ls) / static_cast<float>(act_dim_);
  }
  return stats;
}

void Ppo::save_checkpoint(const std::string& path) const {
  common::write_file_atomically(path, [&](common::BinaryWriter& writer) {
    common::write_checkpoint_header(writer, kPpoMagic, kPpoFormatVersion, obs_dim_, act_dim_);
    write_sizes(writer, config_.hidden_sizes);
    write_sizes(writer, config_.value_hidden_sizes);
    writer.u64(config_.obs_spec_hash);
    writer.i64(gradient_steps_);
    std::ostringstream rng_state;
    rng_state << rng_;
    writer.string(rng_state.str());
    writer.checksum();
    policy_.write(writer);
    common::write_mlp(writer, value_, config_.obs_spec_hash, common::NetworkRole::kGeneric);
    common::write_adam_state(writer, policy_adam_);
    common::write_adam_state(writer, value_adam_);
    writer.checksum();
  });
}

void Ppo::load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open PPO checkpoint");
  common::BinaryReader reader(in, path);
  common::read_checkpoint_header(reader, kPpoMagic, kPpoFormatVersion, obs_dim_, act_dim_, "PPO");
  read_sizes(reader, config_.hidden_sizes, "hidden_sizes");
  read_sizes(reader, config_.value_hidden_sizes, "value_hidden_sizes");
  const std::uint64_t hash = reader.u64("obs_spec_hash");
  if (hash != config_.obs_spec_hash) reader.fail("obs_spec_hash", "differs from this learner's");
  const std::int64_t steps = reader.i64("gradient_steps");
  if (steps < 0) reader.fail("gradient_steps", "negative");
  const std::string rng_text = reader.string("rng_state");
  common::Rng rng;
  {
    std::istringstream rng_in(rng_text);
    rng_in >> rng;
    if (!rng_in) reader.fail("rng_state", "unreadable");
  }
  reader.checksum("header_checksum");
  const std::vector<int> p_sizes = with_ends(obs_dim_, config_.hidden_sizes, 2 * act_dim_);
  const std::vector<int> v_sizes = with_ends(obs_dim_, config_.value_hidden_sizes, 1);
  GaussianPolicy policy = GaussianPolicy::read(reader, hash, p_sizes);
  Mlp value = common::read_mlp(reader, hash, common::NetworkRole::kGeneric, v_sizes);
  common::AdamState policy_adam = common::read_adam_state(reader, policy.network().num_parameters(), "adam_policy");
  common::AdamState value_adam = common::read_adam_state(reader, value.num_parameters(), "adam_value");
  reader.checksum("optimiser_checksum");
  reader.expect_end();

  policy_ = std::move(policy);
  value_ = std::move(value);
  policy_adam_ = std::move(policy_adam);
  value_adam_ = std::move(value_adam);
  gradient_steps_ = steps;
  rng_ = rng;
}

}  // namespace mact::learner
