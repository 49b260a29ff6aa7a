#pragma once
/// What every in-process trainer's run() shares (SAC/MACT and PPO): the output
/// folder with its curve.csv, the wall clock, the evaluation protocol on the
/// fixed evaluation seeds, the training arenas' episode resets (each arena
/// its own seed sequence) with their success count, and the progress timer.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/policy/policy.h"
#include "common/sim/arena_batch.h"
#include "common/sim/scenario_config.h"
#include "learner/learning_curve.h"

namespace mact::learner {

class TrainingRun {
 public:
  /// Creates `output_dir` and its curve.csv (throws ConfigError when it cannot)
  /// and starts the clock. `seed` is the run seed; `num_arenas` > 0.
  /// `append_curve`: keep the rows of an existing curve.csv (a resumed
  /// learner); the wall clock then continues from its last row's
  /// wall_seconds (the time from that row to the restart is not counted; a
  /// curve that cannot be read starts the clock at 0, with a warning).
  TrainingRun(const std::string& output_dir, int eval_episodes, std::uint64_t seed, int num_arenas,
              double progress_seconds, bool append_curve = false);

  /// Wall seconds since construction, plus the resumed curve's last wall_seconds.
  double seconds() const;

  /// Runs the evaluation protocol (common::evaluate, stop mode, deterministic
  /// `policy`) and returns its curve point, with the training episodes counted
  /// since the previous point. The caller adds its own fields, then record()s it.
  /// `wall_seconds` >= 0: the point's wall_seconds (a snapshot's, evaluated
  /// later on another thread: the learner process's background evaluation;
  /// it then calls only evaluate() and record() there, and seconds() here);
  /// else seconds() when the evaluation ends.
  CurvePoint evaluate(const common::ScenarioConfig& scenario, common::Policy& policy,
                      std::int64_t env_steps, std::int64_t updates, double wall_seconds = -1.0);
  /// Appends `point` to curve.csv, logs it (with `extra` appended) and calls
  /// `on_point` if set.
  void record(const CurvePoint& point, const std::string& extra,
              const std::function<void(const CurvePoint&)>& on_point);

  /// Counts one finished training episode (for the curve's training success).
  void add_training_episode(bool success) { episodes_.add(success); }

  /// Episode id of arena `arena`'s current episode: (arena << 32) + k, k >= 1.
  std::uint64_t episode_id(int arena) const;
  /// Counts every finished arena's episode and resets it: episode k of arena a
  /// gets seed derive_seed(derive_seed(seed, 100 + a), k).
  void reset_finished(common::ArenaBatch& arenas);

  /// The env-step and update counts this run starts from (a resumed learner,
  /// or one whose checkpoint holds an earlier stage's updates), so that the
  /// first progress rates count only this run's work. Default 0 and 0.
  void start_counts(std::int64_t env_steps, std::int64_t updates) {
    last_progress_steps_ = env_steps;
    last_progress_updates_ = updates;
  }

  /// True at most once per progress interval; then `steps_per_second` and
  /// `updates_per_second` are the rates since the previous time it was true
  /// (the first time: since construction and start_counts()).
  bool progress_due(std::int64_t env_steps, std::int64_t updates, double& steps_per_second,
                    double& updates_per_second);

 private:
  using Clock = std::chrono::steady_clock;
  CurveWriter curve_;
  Clock::time_point start_;
  double seconds_offset_ = 0.0;
  std::vector<std::uint64_t> eval_seeds_;
  std::uint64_t seed_;
  std::vector<std::uint64_t> episodes_started_;
  TrainingEpisodeCounter episodes_;
  double progress_seconds_;
  double last_eval_seconds_ = 0.0;
  double last_progress_ = 0.0;
  std::int64_t last_progress_steps_ = 0;
  std::int64_t last_progress_updates_ = 0;
};

}  // namespace mact::learner
