// One job at a time on a thread of its own (learner/background_job.h): jobs
// run in the order given, never two at once, off the caller's thread; run()
// waits for the job in hand; a job's exception comes back from the next
// run() or wait(); SCHED_IDLE is applied when asked (Linux).
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

#include "learner/background_job.h"

namespace mact::learner {
namespace {

TEST(BackgroundJob, JobsRunInOrderOneAtATimeOffTheCallersThread) {
  BackgroundJob job;
  std::vector<int> order;  // written by the job thread only; read after wait()
  std::atomic<int> running{0};
  std::atomic<int> most_running{0};
  std::atomic<int> on_caller{0};
  const auto caller = std::this_thread::get_id();
  for (int i = 0; i < 20; ++i) {
    job.run([&, i] {
      const int now = ++running;
      most_running = std::max(most_running.load(), now);
      if (std::this_thread::get_id() == caller) ++on_caller;
      std::this_thread::sleep_for(std::chrono::microseconds(200 * (i % 3)));
      order.push_back(i);
      --running;
    });
  }
  job.wait();
  ASSERT_EQ(order.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
  EXPECT_EQ(most_running.load(), 1);
  EXPECT_EQ(on_caller.load(), 0);
  EXPECT_EQ(job.finished(), 20);
}

TEST(BackgroundJob, RunReturnsAtOnceAndWaitsOnlyForTheJobInHand) {
  BackgroundJob job;
  std::atomic<bool> release{false};
  std::atomic<bool> second_ran{false};
  job.run([&] {
    while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  EXPECT_EQ(job.finished(), 0);  // the caller is back while the job still runs
  std::thread releaser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    release = true;
  });
  job.run([&] { second_ran = true; });  // waits for the first job
  EXPECT_GE(job.finished(), 1);
  EXPECT_GT(job.waited_seconds(), 0.0);
  job.wait();
  releaser.join();
  EXPECT_TRUE(second_ran.load());
  EXPECT_EQ(job.finished(), 2);
}

TEST(BackgroundJob, AJobsExceptionComesBackOnceFromTheNextCall) {
  BackgroundJob job;
  job.run([] { throw std::runtime_error("curve.csv: cannot be written"); });
  EXPECT_THROW(job.wait(), std::runtime_error);
  job.wait();  // reported once
  int ran = 0;
  job.run([] { throw std::runtime_error("second"); });
  try {
    job.run([&] { ++ran; });
    FAIL() << "run() did not rethrow the previous job's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "second");
  }
  job.run([&] { ++ran; });  // the thread still works
  job.wait();
  EXPECT_EQ(ran, 1);  // the job handed over with the rethrowing run() was not started
}

TEST(BackgroundJob, TheDestructorWaitsForTheJobInHand) {
  std::atomic<bool> done{false};
  {
    BackgroundJob job;
    job.run([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      done = true;
    });
  }
  EXPECT_TRUE(done.load());
}

#ifdef __linux__
TEST(BackgroundJob, IdlePriorityRunsTheJobUnderSchedIdle) {
  BackgroundJob idle(true);
  ASSERT_TRUE(idle.idle());  // an unprivileged thread may always lower itself to SCHED_IDLE
  int policy = -1;
  idle.run([&] {
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
  });
  idle.wait();
  EXPECT_EQ(policy, SCHED_IDLE);

  // Not idle: the thread keeps the caller's policy (SCHED_IDLE itself when the
  // test runs under `chrt -i 0`).
  int own = -1;
  sched_param own_param{};
  pthread_getschedparam(pthread_self(), &own, &own_param);
  BackgroundJob normal;
  EXPECT_FALSE(normal.idle());
  normal.run([&] {
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
  });
  normal.wait();
  EXPECT_EQ(policy, own);
}
#endif

}  // namespace
}  // namespace mact::learner
