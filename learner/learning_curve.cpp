#include "learner/learning_curve.h"

#include <filesystem>

#include <spdlog/spdlog.h>

#include "common/util/config_error.h"

namespace mact::learner {

CurvePoint curve_point(const actor::EvaluationSummary& summary, std::int64_t env_steps,
                       double wall_seconds, std::int64_t updates) {
  CurvePoint p;
  p.env_steps = env_steps;
  p.wall_seconds = wall_seconds;
  p.updates = updates;
  p.eval_return = summary.mean_return;
  p.success_rate = summary.success_rate;
  p.danger_rate = summary.danger_rate;
  p.collisions = summary.collisions;
  p.extra_distance = summary.extra_distance;
  p.extra_steps = summary.extra_steps;
  p.arrived_share = summary.arrived_share;
  return p;
}

void TrainingEpisodeCounter::flush_into(CurvePoint& point) {
  point.train_episodes = episodes;
  point.train_success_rate = episodes > 0 ? static_cast<double>(successes) / episodes : 0.0;
  episodes = 0;
  successes = 0;
}

CurveWriter::CurveWriter(const std::string& path, bool append) {
  const bool had_rows = append && std::filesystem::exists(path) && std::filesystem::file_size(path) > 0;
  file_.open(path, append ? std::ios::app : std::ios::trunc);
  if (!file_) throw common::ConfigError(path + ": cannot open for writing");
  if (had_rows) return;
  file_ << "env_steps,wall_seconds,updates,eval_return,success_rate,danger_rate,collisions,"
           "extra_distance,extra_steps,arrived_share,beta,energy,alpha,train_success_rate,"
           "train_episodes\n";
  file_.flush();
}

void CurveWriter::write(const CurvePoint& p) {
  file_ << p.env_steps << ',' << p.wall_seconds << ',' << p.updates << ',' << p.eval_return << ','
        << p.success_rate << ',' << p.danger_rate << ',' << p.collisions << ',' << p.extra_distance
        << ',' << p.extra_steps << ',' << p.arrived_share << ',' << p.beta << ',' << p.energy << ','
        << p.alpha << ',' << p.train_success_rate << ',' << p.train_episodes << '\n';
  file_.flush();
}

void log_evaluation(const CurvePoint& p, double eval_seconds, const std::string& extra) {
  spdlog::info("eval @ {} env steps ({:.0f} s, eval {:.1f} s): success {:.0f}%  arrived {:.0f}%  "
               "danger {:.2f}%  return {:.2f}  {}",
               p.env_steps, p.wall_seconds, eval_seconds, 100 * p.success_rate,
               100 * p.arrived_share, 100 * p.danger_rate, p.eval_return, extra);
}

}  // namespace mact::learner
