#pragma once
/// The learning curve every in-process trainer (SAC/MACT, PPO) writes:
/// one row per evaluation, curve.csv in the run's output folder.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "common/rollout/evaluation.h"

namespace mact::learner {

/// One row of the learning curve (curve.csv).
struct CurvePoint {
  std::int64_t env_steps = 0;
  double wall_seconds = 0;
  std::int64_t updates = 0;  ///< gradient steps so far
  double eval_return = 0;    ///< mean episode return per agent on the evaluation seeds
  double success_rate = 0;   ///< share of evaluation episodes where every agent arrived
  double danger_rate = 0;
  double collisions = 0;
  double extra_distance = 0;
  double extra_steps = 0;
  double arrived_share = 0;
  double beta = 0;           ///< 0 for plain SAC and PPO
  double energy = 0;         ///< last measured E[energy] (MACT)
  double alpha = 0;          ///< SAC entropy coefficient (PPO: its entropy bonus weight)
  double train_success_rate = 0;  ///< over training episodes since the previous point
  double train_episodes = 0;
};

/// The evaluation fields of a curve point from an evaluation summary.
CurvePoint curve_point(const common::EvaluationSummary& summary, std::int64_t env_steps,
                       double wall_seconds, std::int64_t updates);

/// Counts training episodes between two curve points.
struct TrainingEpisodeCounter {
  int episodes = 0;
  int successes = 0;
  void add(bool success) {
    ++episodes;
    successes += success ? 1 : 0;
  }
  /// Writes the share since the last call into `point` and starts over.
  void flush_into(CurvePoint& point);
};

/// Writes curve.csv: the header at construction, one flushed row per write().
class CurveWriter {
 public:
  /// Throws ConfigError naming the file when it cannot be opened.
  /// append: keep the rows of an existing file (a resumed run).
  /// stage_column: a trailing `stage` column (the combined curve of a staged
  /// run, learner/training_stages.h); tools that read columns by name (e.g.
  /// deploy/plot_curves.sh) read both kinds.
  explicit CurveWriter(const std::string& path, bool append = false, bool stage_column = false);
  /// A row without the stage column (a writer made without stage_column).
  void write(const CurvePoint& point);
  /// A row with the stage column (a writer made with stage_column); `stage`
  /// is a stage name (letters, digits, '_': no CSV quoting needed).
  void write(const CurvePoint& point, const std::string& stage);

 private:
  void write_fields(const CurvePoint& point);

  std::ofstream file_;
  bool stage_column_;
};

/// The rows of a curve.csv written by CurveWriter, columns found by their
/// header names (a `stage` column is ignored). Throws ConfigError naming the
/// file when it cannot be read, lacks a column or holds a malformed row.
std::vector<CurvePoint> read_curve(const std::string& path);

/// The progress line of an evaluation; `extra` is appended (e.g. "beta 0.500").
void log_evaluation(const CurvePoint& point, double eval_seconds, const std::string& extra);

}  // namespace mact::learner
