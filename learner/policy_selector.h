#pragma once
/// Which policy a run ships. A training run's policy keeps moving: on the
/// local cluster the curve's success swings by 20-40 points between
/// evaluations late in training (docs/RESULTS.md section 22), so the last
/// policy is a lottery ticket. With selection on, every evaluation also runs
/// the deterministic policy on the validation seeds (common::validation_seeds:
/// disjoint from the evaluation seeds that the curve, mact_evaluate and the
/// tables use, and from the training arenas' seeds), scores it as
/// success - danger_weight * danger (below min_success, success alone ranks:
/// see PolicySelectionConfig) and keeps, in policy_best.bin, the LATEST
/// candidate whose score is within score_tolerance of the highest so far: 50
/// episodes cannot tell 100% / 0.2% from 100% / 0.4%, and the maximum of many
/// noisy scores picks noise (measured: docs/RESULTS.md section 23), so among
/// candidates that are equally good within the noise the most trained one is
/// shipped. At the end the run's policy.bin is that policy and
/// policy_last.bin the last one. selection.csv holds one row per candidate.
/// The checkpoint (what a next stage or a resumed learner starts from) is
/// the last state; the best candidate's SAC state is also kept, as
/// checkpoint_best.bin, for a next stage that starts from it (a stage's
/// `start_from: best`, learner/training_stages.h).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/nn/gaussian_policy.h"
#include "common/policy/policy.h"
#include "common/sim/scenario_config.h"
#include "common/util/yaml_fields.h"
#include "learner/sac.h"

namespace mact::learner {

/// The files a selector writes into its run's folder besides policy.bin and selection.csv.
inline constexpr const char* kBestPolicyFile = "policy_best.bin";          ///< the chosen policy so far
inline constexpr const char* kBestCheckpointFile = "checkpoint_best.bin";  ///< its SAC state
inline constexpr const char* kLastPolicyFile = "policy_last.bin";          ///< the last policy, at the end

struct PolicySelectionConfig {
  /// Episodes on the validation seeds at each evaluation; 0 = off (policy.bin
  /// is the last policy, as before selection existed), else in [1, 10000].
  int validation_episodes = 0;
  /// score = success_rate - danger_weight * danger_rate (both shares of 1);
  /// >= 0. At 10 one point of danger-state rate costs ten points of success.
  double danger_weight = 10.0;
  /// Candidates that solve fewer than this share of the validation episodes
  /// rank below every candidate that solves more, among themselves by
  /// success alone: a policy that stands still (0% success, 0% danger) never
  /// beats one that reaches its goals with some contact. In [0, 1].
  double min_success = 0.5;
  /// A candidate within this much of the highest score so far (of success,
  /// among candidates below min_success) is chosen over earlier ones; >= 0.
  /// 0: only a candidate that scores at least the highest is chosen.
  double score_tolerance = 0.05;

  bool enabled() const { return validation_episodes > 0; }
  /// Throws ConfigError naming the first bad field.
  void validate() const;
};

/// Reads the `select_policy` section of a trainer YAML (strict).
void read_policy_selection(common::FieldReader& root, PolicySelectionConfig& config);

/// One evaluation on the validation seeds.
struct SelectionCandidate {
  std::int64_t env_steps = 0;
  std::int64_t updates = 0;
  int episodes = 0;
  double success_rate = 0.0;
  double danger_rate = 0.0;
  double score = 0.0;  ///< success_rate - danger_weight * danger_rate
  bool eligible = false;  ///< success_rate >= min_success
  bool best = false;  ///< chosen: the latest within score_tolerance of the top (then saved)
};

class PolicySelector {
 public:
  /// Files go into `output_dir` (which exists). `resume`: a restarted learner
  /// continues an existing selection.csv and its best (if policy_best.bin is
  /// still there; else it starts over, with a warning). Otherwise
  /// selection.csv, policy_best.bin and policy_last.bin are started afresh.
  PolicySelector(const PolicySelectionConfig& config, const std::string& output_dir, bool resume = false);

  bool enabled() const { return config_.enabled(); }

  /// Runs `eval_policy` (the deterministic view of `sac`'s policy) on the
  /// validation seeds in `scenario` (stop mode, per-arena batching: the
  /// metrics depend only on the policy) and offer()s the result with `sac`.
  /// Off: does nothing and returns a candidate with episodes = 0.
  SelectionCandidate consider(const common::ScenarioConfig& scenario, common::Policy& eval_policy, const Sac& sac,
                              std::int64_t env_steps, std::int64_t updates);
  /// As consider(), for a snapshot evaluated off the training thread (the
  /// learner process's background evaluation): `eval_policy` is the
  /// deterministic view of `policy`, and `sac_state` a file the caller wrote
  /// with the SAC state of that moment (Sac::save_checkpoint). When the
  /// candidate is chosen the file becomes checkpoint_best.bin (renamed:
  /// atomic); otherwise it is removed. Off: removes it and returns a
  /// candidate with episodes = 0.
  SelectionCandidate consider_snapshot(const common::ScenarioConfig& scenario, common::Policy& eval_policy,
                                       const common::GaussianPolicy& policy, const std::string& sac_state,
                                       std::int64_t env_steps, std::int64_t updates);
  /// Scores `candidate` (success and danger set), appends it to
  /// selection.csv and, when it is chosen (it ranks above the top so far:
  /// eligible before not, then the higher score, or among the not eligible
  /// the higher success; or it is within score_tolerance of the top, in the
  /// same class), saves `policy` as policy_best.bin and, if given, `sac`'s
  /// checkpoint as checkpoint_best.bin (both atomically). Returns it with
  /// score, eligible and best set.
  SelectionCandidate offer(SelectionCandidate candidate, const common::GaussianPolicy& policy,
                           const Sac* sac = nullptr);

  /// Writes the run's policy.bin: off, `last`; on, `last` as policy_last.bin
  /// and the best candidate as policy.bin (`last` if none was offered).
  void write_final(const common::GaussianPolicy& last) const;

  /// The chosen candidate so far (episodes = 0 if none).
  const SelectionCandidate& best() const { return best_; }
  /// The highest-ranked candidate so far (episodes = 0 if none).
  const SelectionCandidate& top() const { return top_; }
  /// "  validation 96% / 0.12% (best)", appended to an evaluation's log line;
  /// "" for a candidate of a selector that is off.
  static std::string describe(const SelectionCandidate& candidate);

  /// True when `a` ranks above `b` (both scored): see offer().
  static bool ranks_above(const SelectionCandidate& a, const SelectionCandidate& b);

 private:
  /// The candidate of `eval_policy` on the validation seeds (not yet scored).
  SelectionCandidate evaluated(const common::ScenarioConfig& scenario, common::Policy& eval_policy,
                               std::int64_t env_steps, std::int64_t updates) const;
  SelectionCandidate scored(SelectionCandidate c) const;
  /// offer(), with the chosen candidate's SAC state written by `save_state(path)` (or none).
  SelectionCandidate offer_to(SelectionCandidate candidate, const common::GaussianPolicy& policy,
                              const std::function<void(const std::string&)>& save_state);
  /// Updates top_ with `c` (scored) and says whether `c` is chosen.
  bool chooses(const SelectionCandidate& c);

  PolicySelectionConfig config_;
  std::string dir_;
  std::vector<std::uint64_t> seeds_;  ///< the validation seeds (empty when off)
  SelectionCandidate best_;
  SelectionCandidate top_;
};

}  // namespace mact::learner
