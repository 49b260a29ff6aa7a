// learner/update_helper.h: every started job runs exactly once, on the helper
// or on the caller (which takes back a job the helper has not started), and
// wait() returns only after it ran, whatever the helper's CPU.
#include "learner/update_helper.h"

#include <gtest/gtest.h>
#include <sched.h>

#include <cstdint>
#include <cstdio>
#include <vector>

namespace mact::learner {
namespace {

struct Counts {
  std::vector<std::uint32_t> runs;  // per job id
};

void count_job(void* context, int job) { ++static_cast<Counts*>(context)->runs[static_cast<std::size_t>(job)]; }

// Runs `n` jobs through `helper`, each checked done at wait().
void run_jobs(UpdateHelper& helper, Counts& counts, int n) {
  counts.runs.assign(static_cast<std::size_t>(n), 0);
  for (int job = 0; job < n; ++job) {
    helper.start(&count_job, &counts, job);
    if (job % 3 == 0) {
      // Some work of the caller's own between start and wait.
      volatile double x = 0;
      for (int i = 0; i < 2000; ++i) x = x + 1.0;
    }
    helper.wait();
    ASSERT_EQ(counts.runs[static_cast<std::size_t>(job)], 1u) << "job " << job;
  }
}

TEST(UpdateHelperTest, EveryJobRunsOnceOnOneSideOrTheOther) {
  UpdateHelper helper;
  EXPECT_EQ(helper.affinity_error(), "");
  Counts counts;
  constexpr int kJobs = 20000;
  run_jobs(helper, counts, kJobs);
  for (const std::uint32_t r : counts.runs) ASSERT_EQ(r, 1u);
  EXPECT_EQ(helper.jobs_by_helper() + helper.jobs_by_caller(), static_cast<std::uint64_t>(kJobs));
  helper.wait();  // nothing pending: returns at once
}

#ifdef __linux__
// The helper on the caller's own CPU often does not get to run in time: the
// caller then takes jobs back, and nothing is lost, run twice or left waiting.
TEST(UpdateHelperTest, AHelperWithoutACpuOfItsOwnLeavesTheJobsToTheCaller) {
  const int cpu = ::sched_getcpu();
  ASSERT_GE(cpu, 0);
  cpu_set_t mask;
  CPU_ZERO(&mask);
  CPU_SET(static_cast<std::size_t>(cpu), &mask);
  cpu_set_t before;
  ASSERT_EQ(::sched_getaffinity(0, sizeof(before), &before), 0);
  ASSERT_EQ(::sched_setaffinity(0, sizeof(mask), &mask), 0);
  {
    UpdateHelper helper({cpu});
    EXPECT_EQ(helper.affinity_error(), "");
    Counts counts;
    constexpr int kJobs = 5000;
    run_jobs(helper, counts, kJobs);
    EXPECT_EQ(helper.jobs_by_helper() + helper.jobs_by_caller(), static_cast<std::uint64_t>(kJobs));
    // Which side ran how many depends on the scheduler (not asserted).
    std::printf("same CPU: %llu jobs on the helper, %llu taken back by the caller\n",
                static_cast<unsigned long long>(helper.jobs_by_helper()),
                static_cast<unsigned long long>(helper.jobs_by_caller()));
  }
  ASSERT_EQ(::sched_setaffinity(0, sizeof(before), &before), 0);
}

TEST(UpdateHelperTest, ARefusedCpuSetIsReportedNotFatal) {
  UpdateHelper helper({1023});  // no such CPU here
  EXPECT_NE(helper.affinity_error(), "");
  Counts counts;
  run_jobs(helper, counts, 100);
  EXPECT_EQ(helper.jobs_by_helper() + helper.jobs_by_caller(), 100u);
}
#endif

}  // namespace
}  // namespace mact::learner
