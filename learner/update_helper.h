#pragma once
/// A second thread for one SAC update (learner/sac.h, Sac::set_update_threads):
/// the caller hands it a job, does its own half, and waits for it. Sac gives
/// it the second critic's work (target, critic step, actor-loss pass), which
/// is independent of the first critic's, so an update with the helper computes
/// the same floats as one without, bit for bit (tests/learner/sac_test.cpp).
///
/// Handoff: a request counter the helper watches and a done counter the caller
/// watches (std::atomic, release / acquire). Each side spins for a bounded time
/// (an update hands over five times within about a millisecond), then sleeps on
/// the counter (std::atomic::wait, a futex), so an idle learner costs no CPU
/// and a helper sharing a CPU with its caller still finishes (slowly).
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
  /// Returns once the last started job is done (at once if none is pending).
  void wait();

  /// Empty, or why the requested CPU set was not applied.
  const std::string& affinity_error() const { return affinity_error_; }

 private:
  void loop(std::vector<int> cpus);

  // Written by the caller before `request_` is released, read by the helper after it acquires it.
  Job fn_ = nullptr;
  void* context_ = nullptr;
  int job_ = 0;
  bool quit_ = false;
  alignas(64) std::atomic<std::uint32_t> request_{0};
  alignas(64) std::atomic<std::uint32_t> done_{0};
  std::atomic<bool> started_{false};
  std::string affinity_error_;
  std::thread thread_;
};

}  // namespace mact::learner
