#include "learner/background_job.h"

#include <chrono>

#include <spdlog/spdlog.h>

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

namespace mact::learner {

BackgroundJob::BackgroundJob(bool idle_priority) : want_idle_(idle_priority) {
  thread_ = std::thread([this] { loop(); });
  // The thread says whether SCHED_IDLE took before the first job is handed over.
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return started_; });
}

BackgroundJob::~BackgroundJob() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !busy_; });
    stop_ = true;
    if (error_) {
      try {
        std::rethrow_exception(error_);
      } catch (const std::exception& e) {
        spdlog::error("background job: {}", e.what());
      } catch (...) {
        spdlog::error("background job: an unknown exception");
      }
    }
  }
  cv_.notify_all();
  thread_.join();
}

void BackgroundJob::loop() {
  bool idle = false;
#ifdef __linux__
  if (want_idle_) {
    sched_param param{};
    param.sched_priority = 0;
    idle = pthread_setschedparam(pthread_self(), SCHED_IDLE, &param) == 0;
  }
#endif
  std::unique_lock<std::mutex> lock(mutex_);
  idle_ = idle;
  started_ = true;
  cv_.notify_all();
  for (;;) {
    cv_.wait(lock, [this] { return stop_ || busy_; });
    if (!busy_) return;  // stop_, nothing in hand
    std::function<void()> job = std::move(job_);
    lock.unlock();
    std::exception_ptr error;
    try {
      job();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !error_) error_ = error;
    busy_ = false;
    ++finished_;
    cv_.notify_all();
  }
}

void BackgroundJob::wait_locked(std::unique_lock<std::mutex>& lock) {
  if (busy_) {
    const auto t0 = std::chrono::steady_clock::now();
    cv_.wait(lock, [this] { return !busy_; });
    waited_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (error_) {
    std::exception_ptr error = error_;
    error_ = nullptr;
    std::rethrow_exception(error);
  }
}

void BackgroundJob::run(std::function<void()> job) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    wait_locked(lock);
    job_ = std::move(job);
    busy_ = true;
  }
  cv_.notify_all();
}

void BackgroundJob::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  wait_locked(lock);
}

long BackgroundJob::finished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return finished_;
}

}  // namespace mact::learner
