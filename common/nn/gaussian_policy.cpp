#include "common/nn/gaussian_policy.h"

#include <algorithm>
#include <fstream>
#include <random>
#include <utility>

#include "common/check.h"

namespace mact::common {

GaussianPolicy::GaussianPolicy(int obs_dim, int act_dim, const std::vector<int>& hidden_sizes,
                               std::uint64_t obs_spec_hash, Rng& rng)
    : obs_spec_hash_(obs_spec_hash) {
  MACT_CHECK(obs_dim >= 1 && act_dim >= 1) << "obs_dim " << obs_dim << ", act_dim " << act_dim;
  std::vector<int> sizes;
  sizes.reserve(hidden_sizes.size() + 2);
  sizes.push_back(obs_dim);
  sizes.insert(sizes.end(), hidden_sizes.begin(), hidden_sizes.end());
  sizes.push_back(2 * act_dim);
  network_ = Mlp(std::move(sizes), rng);
}

GaussianPolicy::GaussianPolicy(Mlp network, std::uint64_t obs_spec_hash)
    : network_(std::move(network)), obs_spec_hash_(obs_spec_hash) {
  MACT_CHECK(!network_.empty() && network_.output_dim() % 2 == 0)
      << "a Gaussian policy head needs an even output size (mean | log_std)";
}

void GaussianPolicy::act_deterministic(ConstRowMatrixRef obs, RowMatrix& out_actions,
                                       PolicyWorkspace& ws) const {
  network_.forward(obs, ws.mlp);
  const int a = act_dim();
  out_actions.resize(obs.rows(), a);
  out_actions = ws.mlp.output().leftCols(a).array().tanh();
}

void GaussianPolicy::act_sample(ConstRowMatrixRef obs, Rng& rng, RowMatrix& out_actions,
                                PolicyWorkspace& ws) const {
  network_.forward(obs, ws.mlp);
  const int a = act_dim();
  const RowMatrix& head = ws.mlp.output();
  out_actions.resize(obs.rows(), a);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (Eigen::Index i = 0; i < head.rows(); ++i) {
    for (int j = 0; j < a; ++j) {
      const float log_std = std::clamp(head(i, a + j), kLogStdMin, kLogStdMax);
      out_actions(i, j) = std::tanh(head(i, j) + std::exp(log_std) * normal(rng));
    }
  }
}

void GaussianPolicy::act_deterministic(ConstRowMatrixRef obs, RowMatrix& out_actions) const {
  act_deterministic(obs, out_actions, scratch_);
}

void GaussianPolicy::act_sample(ConstRowMatrixRef obs, Rng& rng, RowMatrix& out_actions) const {
  act_sample(obs, rng, out_actions, scratch_);
}

void GaussianPolicy::write(BinaryWriter& writer) const {
  write_mlp(writer, network_, obs_spec_hash_, NetworkRole::kGaussianPolicy);
}

GaussianPolicy GaussianPolicy::read(BinaryReader& reader, std::uint64_t expected_obs_spec_hash,
                                    std::span<const int> expected_layer_sizes) {
  Mlp network =
      read_mlp(reader, expected_obs_spec_hash, NetworkRole::kGaussianPolicy, expected_layer_sizes);
  if (network.output_dim() % 2 != 0) reader.fail("layer_sizes", "policy output size is odd");
  return GaussianPolicy(std::move(network), expected_obs_spec_hash);
}

void GaussianPolicy::save(const std::string& path) const {
  write_file_atomically(path, [&](BinaryWriter& writer) { write(writer); });
}

GaussianPolicy GaussianPolicy::load(const std::string& path, std::uint64_t expected_obs_spec_hash) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open policy file");
  BinaryReader reader(in, path);
  GaussianPolicy policy = read(reader, expected_obs_spec_hash);
  reader.expect_end();
  return policy;
}

}  // namespace mact::common
