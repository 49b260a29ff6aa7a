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
  // The hash covers the observation layout; the sizes are checked as well so
  // that a file that passes it can never index outside an observation row.
  if (network.obs_dim() != observation.dim() || network.act_dim() != 2) {
    throw ConfigError(spec.file + ": policy maps " + std::to_string(network.obs_dim()) + " -> " +
                      std::to_string(network.act_dim()) + ", the scenario needs " +
                      std::to_string(observation.dim()) + " -> 2");
  }
  return std::make_unique<OwnedGaussianMeanPolicy>(std::move(network), spec.name);
}

}  // namespace mact::common
