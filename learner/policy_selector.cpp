#include "learner/policy_selector.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/rollout/evaluation.h"
#include "common/util/config_error.h"

namespace mact::learner {

namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader = "env_steps,updates,episodes,success_rate,danger_rate,score,best";

std::string csv_path(const std::string& dir) { return dir + "/selection.csv"; }
std::string best_path(const std::string& dir) { return dir + "/" + kBestPolicyFile; }
std::string best_checkpoint_path(const std::string& dir) { return dir + "/" + kBestCheckpointFile; }
std::string last_path(const std::string& dir) { return dir + "/" + kLastPolicyFile; }

// The rows of an existing selection.csv (success and danger read; score,
// eligibility and best are the selector's to derive). Throws ConfigError on a
// malformed file.
std::vector<SelectionCandidate> read_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<SelectionCandidate> rows;
  std::string line;
  if (!std::getline(in, line)) return rows;
  if (line != kHeader) throw common::ConfigError(path + ": not a selection.csv (header '" + line + "')");
  for (int row = 1; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    SelectionCandidate c;
    char comma = 0;
    int best_flag = 0;  // re-derived
    fields >> c.env_steps >> comma >> c.updates >> comma >> c.episodes >> comma >> c.success_rate >> comma >>
        c.danger_rate >> comma >> c.score >> comma >> best_flag;
    if (!fields || c.episodes <= 0) throw common::ConfigError(fmt::format("{}: row {} is malformed", path, row));
    rows.push_back(c);
  }
  return rows;
}

}  // namespace

void PolicySelectionConfig::validate() const {
  const std::string c = "select_policy";
  common::require(validation_episodes >= 0 && validation_episodes <= 10000, c, "validation_episodes",
                  validation_episodes, "in [0, 10000] (0 = off)");
  common::require_non_negative(c, "danger_weight", danger_weight);
  common::require_in_range(c, "min_success", min_success, 0.0, 1.0);
  common::require_non_negative(c, "score_tolerance", score_tolerance);
}

void read_policy_selection(common::FieldReader& root, PolicySelectionConfig& config) {
  common::FieldReader s = root.child("select_policy");
  s.read("validation_episodes", config.validation_episodes);
  s.read("danger_weight", config.danger_weight);
  s.read("min_success", config.min_success);
  s.read("score_tolerance", config.score_tolerance);
  s.finish();
}

PolicySelector::PolicySelector(const PolicySelectionConfig& config, const std::string& output_dir, bool resume)
    : config_(config), dir_(output_dir) {
  config_.validate();
  if (!enabled()) return;
  seeds_ = common::validation_seeds(config_.validation_episodes);
  const std::string csv = csv_path(dir_);
  if (resume && fs::exists(csv)) {
    for (const SelectionCandidate& row : read_rows(csv)) {
      SelectionCandidate c = scored(row);
      c.best = chooses(c);
      if (c.best) best_ = c;
    }
    if (best_.episodes > 0 && !fs::exists(best_path(dir_))) {
      spdlog::warn("{}: {} is missing; the selection starts over", csv, best_path(dir_));
      best_ = top_ = SelectionCandidate{};
      std::ofstream(csv, std::ios::trunc) << kHeader << '\n';
    }
    return;
  }
  std::error_code ignored;
  for (const std::string& stale : {best_path(dir_), best_checkpoint_path(dir_), last_path(dir_)}) {
    fs::remove(stale, ignored);
  }
  std::ofstream out(csv, std::ios::trunc);
  if (!(out << kHeader << '\n')) throw common::ConfigError(csv + ": cannot be written");
}

SelectionCandidate PolicySelector::consider(const common::ScenarioConfig& scenario, common::Policy& eval_policy,
                                            const Sac& sac, std::int64_t env_steps, std::int64_t updates) {
  if (!enabled()) return SelectionCandidate{};
  return offer(evaluated(scenario, eval_policy, env_steps, updates), sac.policy(), &sac);
}

SelectionCandidate PolicySelector::evaluated(const common::ScenarioConfig& scenario, common::Policy& eval_policy,
                                             std::int64_t env_steps, std::int64_t updates) const {
  const common::EvaluationResult eval = common::evaluate(scenario, eval_policy, seeds_);
  SelectionCandidate c;
  c.env_steps = env_steps;
  c.updates = updates;
  c.episodes = eval.summary.episodes;
  c.success_rate = eval.summary.success_rate;
  c.danger_rate = eval.summary.danger_rate;
  return c;
}

SelectionCandidate PolicySelector::consider_snapshot(const common::ScenarioConfig& scenario,
                                                     common::Policy& eval_policy,
                                                     const common::GaussianPolicy& policy,
                                                     const std::string& sac_state, std::int64_t env_steps,
                                                     std::int64_t updates) {
  SelectionCandidate c;
  if (enabled()) {
    c = offer_to(evaluated(scenario, eval_policy, env_steps, updates), policy,
                 [&](const std::string& path) { fs::rename(sac_state, path); });
  }
  std::error_code ignored;
  fs::remove(sac_state, ignored);  // not chosen (a chosen one was renamed away)
  return c;
}

bool PolicySelector::ranks_above(const SelectionCandidate& a, const SelectionCandidate& b) {
  if (a.eligible != b.eligible) return a.eligible;
  return a.eligible ? a.score > b.score : a.success_rate > b.success_rate;
}

SelectionCandidate PolicySelector::scored(SelectionCandidate c) const {
  c.score = c.success_rate - config_.danger_weight * c.danger_rate;
  c.eligible = c.success_rate >= config_.min_success;
  return c;
}

bool PolicySelector::chooses(const SelectionCandidate& c) {
  if (top_.episodes == 0 || ranks_above(c, top_)) {
    top_ = c;
    return true;
  }
  if (c.eligible != top_.eligible) return false;
  const double tolerance = config_.score_tolerance;
  return c.eligible ? c.score >= top_.score - tolerance : c.success_rate >= top_.success_rate - tolerance;
}

SelectionCandidate PolicySelector::offer(SelectionCandidate c, const common::GaussianPolicy& policy,
                                         const Sac* sac) {
  if (sac == nullptr) return offer_to(c, policy, {});
  return offer_to(c, policy, [sac](const std::string& path) { sac->save_checkpoint(path); });
}

SelectionCandidate PolicySelector::offer_to(SelectionCandidate c, const common::GaussianPolicy& policy,
                                            const std::function<void(const std::string&)>& save_state) {
  c = scored(c);
  c.best = chooses(c);
  if (c.best) {
    policy.save(best_path(dir_));
    if (save_state) save_state(best_checkpoint_path(dir_));
    best_ = c;
  }
  std::ofstream out(csv_path(dir_), std::ios::app);
  out << fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{}\n", c.env_steps, c.updates, c.episodes, c.success_rate,
                     c.danger_rate, c.score, c.best ? 1 : 0);
  if (!out) throw common::ConfigError(csv_path(dir_) + ": cannot be written");
  return c;
}

void PolicySelector::write_final(const common::GaussianPolicy& last) const {
  const std::string policy = dir_ + "/policy.bin";
  if (!enabled() || best_.episodes == 0) {
    last.save(policy);
    return;
  }
  last.save(last_path(dir_));
  // Through a temporary name, as every policy file is written.
  fs::copy_file(best_path(dir_), policy + ".tmp", fs::copy_options::overwrite_existing);
  fs::rename(policy + ".tmp", policy);
  spdlog::info("policy.bin: the policy of {} env steps ({} updates), validation {:.0f}% success / {:.2f}% danger "
               "on {} episodes (score {:.3f}); the last one is policy_last.bin",
               best_.env_steps, best_.updates, 100.0 * best_.success_rate, 100.0 * best_.danger_rate,
               best_.episodes, best_.score);
}

std::string PolicySelector::describe(const SelectionCandidate& c) {
  if (c.episodes == 0) return "";
  return fmt::format("  validation {:.0f}% / {:.2f}%{}", 100.0 * c.success_rate, 100.0 * c.danger_rate,
                     c.best ? " (best)" : "");
}

}  // namespace mact::learner
