#include "learner/update_helper.h"

#include <chrono>

#include "common/check.h"
#include "common/process/child_process.h"

namespace mact::learner {

namespace {

// How long each side spins before it sleeps on the counter. The gaps inside
// one update are tens of microseconds; between updates the learner ingests and
// samples (~0.1-0.3 ms), after which the helper is asleep and the first
// handoff of an update pays one futex wake.
constexpr std::chrono::microseconds kSpin{100};

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Waits until `counter` differs from `old` (spin, then sleep); returns its value.
std::uint32_t wait_change(const std::atomic<std::uint32_t>& counter, std::uint32_t old) {
  std::uint32_t now = counter.load(std::memory_order_acquire);
  if (now != old) return now;
  const auto deadline = std::chrono::steady_clock::now() + kSpin;
  int spins = 0;
  while (true) {
    for (int i = 0; i < 64; ++i) {
      cpu_relax();
      now = counter.load(std::memory_order_acquire);
      if (now != old) return now;
    }
    if (++spins % 16 == 0 && std::chrono::steady_clock::now() >= deadline) break;
  }
  while ((now = counter.load(std::memory_order_acquire)) == old) counter.wait(old, std::memory_order_acquire);
  return now;
}

}  // namespace

UpdateHelper::UpdateHelper(const std::vector<int>& cpus) {
  thread_ = std::thread([this, cpus] { loop(cpus); });
  // The affinity is set (or refused) before the first job: affinity_error() is final from here.
  while (!started_.load(std::memory_order_acquire)) std::this_thread::yield();
}

UpdateHelper::~UpdateHelper() {
  wait();
  quit_ = true;
  request_.fetch_add(1, std::memory_order_release);
  request_.notify_one();
  thread_.join();
}

void UpdateHelper::start(Job fn, void* context, int job) {
  MACT_CHECK(state_.load(std::memory_order_acquire) == kIdle)
      << "UpdateHelper::start before the previous job was waited for";
  fn_ = fn;
  context_ = context;
  job_ = job;
  state_.store(kPosted, std::memory_order_release);
  request_.fetch_add(1, std::memory_order_release);
  request_.notify_one();
}

void UpdateHelper::wait() {
  std::uint32_t state = kPosted;
  if (state_.compare_exchange_strong(state, kByCaller, std::memory_order_acq_rel)) {
    fn_(context_, job_);  // the helper had not started it
    ++by_caller_;
    state_.store(kIdle, std::memory_order_release);
    return;
  }
  if (state == kIdle) return;  // nothing pending
  // The helper has it (kByHelper) or is done (kDone).
  while ((state = state_.load(std::memory_order_acquire)) != kDone) state = wait_change(state_, state);
  state_.store(kIdle, std::memory_order_release);
}

void UpdateHelper::loop(std::vector<int> cpus) {
  affinity_error_ = process::pin_this_thread(cpus);
  started_.store(true, std::memory_order_release);
  std::uint32_t seen = 0;
  while (true) {
    seen = wait_change(request_, seen);
    if (quit_) return;
    std::uint32_t state = kPosted;
    // The caller may have taken the job back (and even posted the next one: then this takes that).
    if (!state_.compare_exchange_strong(state, kByHelper, std::memory_order_acq_rel)) continue;
    fn_(context_, job_);
    by_helper_.fetch_add(1, std::memory_order_relaxed);
    state_.store(kDone, std::memory_order_release);
    state_.notify_one();
  }
}

}  // namespace mact::learner
