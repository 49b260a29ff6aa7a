#pragma once
/// One job at a time on a thread of its own: the learner process evaluates a
/// snapshot of its policy here while its updates go on (service.
/// background_evaluation; docs/CLUSTER.md, "The `service:` block"). An
/// evaluation in the learner's loop stopped every update, and so every
/// clocked actor, for its 70 episodes (~0.5 s every 10,000 env steps) while
/// a core stood idle (docs/RESULTS.md section 33).
///
/// run() hands a job over and returns; a job handed over while the previous
/// one still runs waits for it first, so jobs run one after another in the
/// order given (the curve's rows stay in order) and at most one is queued.
/// An exception a job throws is rethrown by the next run() or wait(), so a
/// failed evaluation (a curve that cannot be written) stops the learner as
/// it did in the loop. Idle priority: the thread runs under SCHED_IDLE (Linux;
/// elsewhere at normal priority), so it takes only CPU time nothing else wants.

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace mact::learner {

class BackgroundJob {
 public:
  explicit BackgroundJob(bool idle_priority = false);
  /// Waits for the job in hand (its exception, if any, is logged, not thrown).
  ~BackgroundJob();
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  /// Waits for the previous job (rethrowing its exception), then starts `job`.
  void run(std::function<void()> job);
  /// Waits until no job runs (rethrowing the last one's exception).
  void wait();
  /// Seconds run() and wait() spent waiting for a job so far.
  double waited_seconds() const { return waited_seconds_; }
  /// Jobs finished so far.
  long finished() const;
  /// Whether the thread runs under SCHED_IDLE (false where it could not be set).
  bool idle() const { return idle_; }

 private:
  void loop();
  void wait_locked(std::unique_lock<std::mutex>& lock);

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::function<void()> job_;
  bool busy_ = false;
  bool stop_ = false;
  bool want_idle_ = false;
  bool idle_ = false;
  bool started_ = false;
  long finished_ = 0;
  double waited_seconds_ = 0.0;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace mact::learner
