#pragma once
/// A second thread for one SAC update (learner/sac.h, Sac::set_update_threads):
/// the caller hands it a job, does its own half, and waits for it. Sac gives
/// it the second critic's work (target, critic step, actor-loss pass), which
/// is independent of the first critic's, so an update with the helper computes
/// the same floats as one without, bit for bit (tests/learner/sac_test.cpp).
///
/// Handoff: a job state (posted, taken by the helper, taken by the caller,
/// done; std::atomic, release / acquire) and a request counter the helper
/// sleeps on. Each side spins for a bounded time (an update hands over six
/// times within about a millisecond), then sleeps (std::atomic::wait, a
/// futex), so an idle learner costs no CPU. The caller takes a job back that
/// the helper has not started when the caller gets to wait(): on a machine
/// whose other CPUs are busy (a build beside the learner) the helper is often
/// not scheduled in time, and an update is then as fast as on one thread
/// instead of waiting for it (measured: 7.6 ms per update against 2.2 ms one
/// thread before this; docs/BENCHMARKS.md).
///
/// CPUs: the helper may be given its own CPU set (Linux sched_setaffinity in
/// the helper thread; the learner process's main thread keeps its set): the
/// local cluster runs the learner's main thread alone on one core and the
/// helper beside the actors and the discriminator (docs/CLUSTER.md,
/// `pin_learner`). One caller thread; start() and wait() alternate.

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace mact::learner {

class UpdateHelper {
 public:
  using Job = void (*)(void* context, int job);

  /// Starts the thread. `cpus` (each >= 0): its CPU set; empty: the creating
  /// thread's. A set the kernel refuses is not fatal: the helper runs
  /// unpinned and affinity_error() says why.
  explicit UpdateHelper(const std::vector<int>& cpus = {});
  ~UpdateHelper();  ///< stops and joins the thread
  UpdateHelper(const UpdateHelper&) = delete;
  UpdateHelper& operator=(const UpdateHelper&) = delete;

  /// Hands `job` to the helper (it calls fn(context, job)). Precondition: the
  /// previous job was waited for.
  void start(Job fn, void* context, int job);
  /// Returns once the last started job is done: runs it on this thread if
  /// the helper has not taken it yet, else waits for the helper. At once if
  /// none is pending.
  void wait();
  /// Jobs the helper ran / the caller took back (monotonic; tests, stats).
  std::uint64_t jobs_by_helper() const { return by_helper_.load(std::memory_order_relaxed); }
  std::uint64_t jobs_by_caller() const { return by_caller_; }

  /// Empty, or why the requested CPU set was not applied.
  const std::string& affinity_error() const { return affinity_error_; }

 private:
  void loop(std::vector<int> cpus);

  enum State : std::uint32_t { kIdle = 0, kPosted = 1, kByHelper = 2, kByCaller = 3, kDone = 4 };

  // Written by the caller while the state is kIdle, before it posts; read by
  // whoever moves the state from kPosted to kByHelper / kByCaller.
  Job fn_ = nullptr;
  void* context_ = nullptr;
  int job_ = 0;
  bool quit_ = false;
  alignas(64) std::atomic<std::uint32_t> state_{kIdle};
  alignas(64) std::atomic<std::uint32_t> request_{0};  // bumped per post: the helper sleeps on it
  std::atomic<std::uint64_t> by_helper_{0};
  std::uint64_t by_caller_ = 0;
  std::atomic<bool> started_{false};
  std::string affinity_error_;
  std::thread thread_;
};

}  // namespace mact::learner
