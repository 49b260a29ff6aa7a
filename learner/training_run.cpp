#include "learner/training_run.h"

#include <exception>
#include <filesystem>
#include <vector>

#include <spdlog/spdlog.h>

#include "common/check.h"
#include "common/rollout/evaluation.h"
#include "common/util/rng.h"

namespace mact::learner {

namespace {
// Runs before curve_ is constructed, so that curve.csv can be opened.
const std::string& made(const std::string& output_dir) {
  std::filesystem::create_directories(output_dir);
  return output_dir;
}
}  // namespace

TrainingRun::TrainingRun(const std::string& output_dir, int eval_episodes, std::uint64_t seed,
                         int num_arenas, double progress_seconds, bool append_curve)
    : curve_(made(output_dir) + "/curve.csv", append_curve),
      start_(Clock::now()),
      eval_seeds_(common::evaluation_seeds(eval_episodes)),
      seed_(seed),
      episodes_started_(static_cast<std::size_t>(num_arenas), 1),
      progress_seconds_(progress_seconds) {
  MACT_CHECK(num_arenas > 0) << "TrainingRun: num_arenas = " << num_arenas;
  if (append_curve) {
    const std::string path = output_dir + "/curve.csv";
    try {
      const std::vector<CurvePoint> rows = read_curve(path);
      if (!rows.empty()) seconds_offset_ = last_progress_ = rows.back().wall_seconds;
    } catch (const std::exception& e) {
      spdlog::warn("{}: wall seconds start at 0 again ({})", path, e.what());
    }
  }
}

double TrainingRun::seconds() const {
  return seconds_offset_ + std::chrono::duration<double>(Clock::now() - start_).count();
}

CurvePoint TrainingRun::evaluate(const common::ScenarioConfig& scenario, common::Policy& policy,
                                 std::int64_t env_steps, std::int64_t updates, double wall_seconds) {
  const double t_eval = seconds();
  // Batched across arenas as the curves in docs/RESULTS.md were measured;
  // mact_evaluate batches per arena (parallel-independent metrics).
  const common::EvaluationResult eval = common::evaluate(scenario, policy, eval_seeds_, 16, {},
                                                       common::EvaluationBatching::kAcrossArenas);
  const double t_end = seconds();
  CurvePoint p = curve_point(eval.summary, env_steps, wall_seconds >= 0.0 ? wall_seconds : t_end, updates);
  last_eval_seconds_ = t_end - t_eval;
  episodes_.flush_into(p);
  return p;
}

void TrainingRun::record(const CurvePoint& point, const std::string& extra,
                         const std::function<void(const CurvePoint&)>& on_point) {
  curve_.write(point);
  log_evaluation(point, last_eval_seconds_, extra);
  if (on_point) on_point(point);
}

std::uint64_t TrainingRun::episode_id(int arena) const {
  return (static_cast<std::uint64_t>(arena) << 32) + episodes_started_[static_cast<std::size_t>(arena)];
}

void TrainingRun::reset_finished(common::ArenaBatch& arenas) {
  for (int k = 0; k < arenas.num_arenas(); ++k) {
    common::Arena& arena = arenas.arena(k);
    if (!arena.done()) continue;
    episodes_.add(arena.metrics().success);
    const auto ku = static_cast<std::size_t>(k);
    arenas.reset(k, common::derive_seed(common::derive_seed(seed_, 100 + ku), episodes_started_[ku]++));
  }
}

bool TrainingRun::progress_due(std::int64_t env_steps, std::int64_t updates, double& steps_per_second,
                               double& updates_per_second) {
  const double now = seconds();
  if (now - last_progress_ < progress_seconds_) return false;
  const double dt = now - last_progress_;
  steps_per_second = static_cast<double>(env_steps - last_progress_steps_) / dt;
  updates_per_second = static_cast<double>(updates - last_progress_updates_) / dt;
  last_progress_ = now;
  last_progress_steps_ = env_steps;
  last_progress_updates_ = updates;
  return true;
}

}  // namespace mact::learner
