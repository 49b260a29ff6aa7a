#include "common/policy/policy_factory.h"

#include <utility>

#include "common/baselines/apf.h"
#include "common/baselines/observation_policy.h"
#include "common/baselines/orca.h"
#include "common/nn/gaussian_policy.h"
#include "common/policy/learned_policy.h"
#include "common/sim/observation.h"
#include "common/util/config_error.h"

namespace mact::common {
namespace {

// A GaussianMeanPolicy that owns its network (the adapter only references one).
class OwnedGaussianMeanPolicy final : public Policy {
 public:
  OwnedGaussianMeanPolicy(GaussianPolicy network, std::string name)
      : network_(std::move(network)), adapter_(network_, std::move(name)) {}
  // adapter_ references network_: neither copyable nor movable.
  OwnedGaussianMeanPolicy(const OwnedGaussianMeanPolicy&) = delete;
  OwnedGaussianMeanPolicy& operator=(const OwnedGaussianMeanPolicy&) = delete;

  std::string name() const override { return adapter_.name(); }
  std::uint64_t obs_spec_hash() const override { return adapter_.obs_spec_hash(); }
  void act(const RowMatrix& obs, RowMatrix& actions) override { adapter_.act(obs, actions); }

 private:
  GaussianPolicy network_;
  GaussianMeanPolicy adapter_;
};

}  // namespace

bool is_classical_policy(const std::string& name) {
  return name == "apf" || name == "orca" || name == "go_to_goal";
}

PolicySpec parse_policy_spec(const std::string& text) {
  const std::size_t eq = text.find('=');
  PolicySpec spec{text.substr(0, eq), eq == std::string::npos ? "" : text.substr(eq + 1)};
  if (spec.name.empty()) throw ConfigError("policy '" + text + "': empty name");
  const bool classical = is_classical_policy(spec.name);
  if (classical && !spec.file.empty()) {
    throw ConfigError("policy '" + text + "': " + spec.name + " takes no file");
  }
  if (!classical && spec.file.empty()) {
    throw ConfigError("policy '" + text +
                      "': unknown controller; use apf, orca, go_to_goal or NAME=FILE for a policy "
                      "file saved by mact_train (policy.bin)");
  }
  return spec;
}

std::unique_ptr<Policy> make_policy(const PolicySpec& spec, const ScenarioConfig& scenario,
                                    const BaselinesConfig& baselines) {
  if (spec.name == "apf") return std::make_unique<ApfPolicy>(scenario, baselines.apf);
  if (spec.name == "orca") return std::make_unique<OrcaPolicy>(scenario, baselines.orca);
  if (spec.name == "go_to_goal") return std::make_unique<GoToGoalPolicy>(scenario);
  if (spec.file.empty()) {
    throw ConfigError("policy '" + spec.name + "': a learned policy needs a file (NAME=FILE)");
  }
  const ObservationSpec observation = make_observation_spec(scenario);
  GaussianPolicy network = GaussianPolicy::load(spec.file, observation.hash());
  const std::string mismatch = learned_policy_mismatch(network, observation);
  if (!mismatch.empty()) throw ConfigError(spec.file + ": " + mismatch);
  return make_learned_policy(std::move(network), spec.name);
}

std::string learned_policy_mismatch(const GaussianPolicy& network, const ObservationSpec& spec) {
  if (network.obs_dim() == spec.dim() && network.act_dim() == 2) return "";
  return "policy maps " + std::to_string(network.obs_dim()) + " -> " + std::to_string(network.act_dim()) +
         ", the scenario needs " + std::to_string(spec.dim()) + " -> 2";
}

std::unique_ptr<Policy> make_learned_policy(GaussianPolicy network, std::string name) {
  return std::make_unique<OwnedGaussianMeanPolicy>(std::move(network), std::move(name));
}

}  // namespace mact::common
