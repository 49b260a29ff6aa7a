#pragma once
/// One place that turns a policy named on a command line or in a config into a
/// Policy: the classical controllers (apf, orca, go_to_goal) and learned
/// GaussianPolicy files saved by mact_train (policy.bin). Used by mact_evaluate
/// and the gateway, so both accept the same "NAME[=FILE]" text.
///
///   const PolicySpec spec = parse_policy_spec("mact=runs/mact/policy.bin");
///   std::unique_ptr<Policy> policy = make_policy(spec, scenario, baselines);
///   policy->act(obs, actions);

#include <memory>
#include <string>

#include "common/baselines/baselines_config.h"
#include "common/nn/gaussian_policy.h"
#include "common/sim/observation.h"
#include "common/policy/policy.h"
#include "common/sim/scenario_config.h"

namespace mact::common {

/// What to build: a controller name, and for a learned policy its file.
struct PolicySpec {
  /// "apf", "orca", "go_to_goal", or any other name for a learned policy
  /// (the name its rows carry in tables, e.g. "mact", "sac").
  std::string name;
  /// Path of a GaussianPolicy file; empty for apf, orca and go_to_goal.
  std::string file;
};

/// True for the controllers built without a file: apf, orca, go_to_goal.
bool is_classical_policy(const std::string& name);

/// Parses "NAME[=FILE]": a classical controller without a file, or a learned
/// policy NAME=FILE. Throws ConfigError quoting `text` on an empty name, a file
/// given to a classical controller, or a learned name without a file.
PolicySpec parse_policy_spec(const std::string& text);

/// Why `network` cannot act on observations of `spec` ("" when it can): it
/// must map spec.dim() inputs to the 2 wheel commands. The hash says which
/// layout a network was trained for; this says it can never index outside a row.
std::string learned_policy_mismatch(const GaussianPolicy& network, const ObservationSpec& spec);

/// A learned policy that owns `network` and acts with its mean action (e.g.
/// a network received on mact/policy).
std::unique_ptr<Policy> make_learned_policy(GaussianPolicy network, std::string name);

/// The policy behind `spec` for `scenario` (baselines read their section of
/// `baselines`); a learned one owns its network and acts with its mean action.
/// Throws ConfigError naming the file on a missing, corrupt, truncated or
/// observation-spec-mismatched file (its obs-spec hash must equal that of
/// make_observation_spec(scenario), and it must output the 2 wheel commands).
std::unique_ptr<Policy> make_policy(const PolicySpec& spec, const ScenarioConfig& scenario,
                                    const BaselinesConfig& baselines);

}  // namespace mact::common
