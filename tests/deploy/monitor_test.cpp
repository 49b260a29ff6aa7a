#include "deploy/tools/monitor.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/common/process/process_test_util.h"

namespace mact::launch {
namespace {

using Clock = MonitorState::Clock;
using std::chrono::seconds;

ActorView actor(std::uint32_t id, std::uint32_t incarnation, std::uint64_t steps, float rate) {
  ActorView a;
  a.actor_id = id;
  a.incarnation = incarnation;
  a.env_steps = steps;
  a.env_steps_per_second = rate;
  return a;
}

TEST(MonitorStateTest, CountsStepsOverIncarnationsAndMarksSilentActors) {
  MonitorState state(seconds(3));
  const Clock::time_point t0 = Clock::now();
  state.on_actor(actor(1, 10, 5000, 400), t0);
  state.on_actor(actor(2, 20, 3000, 300), t0);
  state.on_actor(actor(2, 21, 100, 250), t0 + seconds(2));  // actor 2 restarted: its old steps still count
  EXPECT_EQ(state.total_env_steps(), 8100u);
  EXPECT_TRUE(state.actor_alive(1, t0 + seconds(3)));
  EXPECT_FALSE(state.actor_alive(1, t0 + seconds(4)));
  EXPECT_TRUE(state.actor_alive(2, t0 + seconds(4)));
  EXPECT_FLOAT_EQ(state.env_steps_per_second(t0 + seconds(4)), 250.0f);
  const std::string table = state.table(t0 + seconds(4));
  EXPECT_NE(table.find("SILENT"), std::string::npos) << table;
  EXPECT_NE(table.find("no stats yet"), std::string::npos) << table;
  EXPECT_NE(state.progress_line(t0 + seconds(4)).find("actors 1/2"), std::string::npos);
}

TEST(MonitorStateTest, SuccessOfTheLastEpisodesAndTheCurve) {
  MonitorState state;
  EXPECT_FALSE(state.recent_success());
  for (int k = 0; k < 100; ++k) {
    state.on_episode(EpisodeView{1, static_cast<std::uint64_t>(1000 * (k + 1)), k >= 80, 0, 1.0f});
  }
  ASSERT_TRUE(state.recent_success(50));
  EXPECT_DOUBLE_EQ(*state.recent_success(50), 20.0 / 50.0);
  EXPECT_DOUBLE_EQ(*state.recent_success(10), 1.0);
  const process::testing::ScratchDir dir("mact_monitor_test");  // unique per run
  const std::string path = dir.file("curve.csv");
  state.write_curve_csv(path, 20);
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "env_steps,success_rate,mean_return,episodes");
  std::vector<std::string> rows;
  while (std::getline(in, row)) rows.push_back(row);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "20000,0,1,20");
  EXPECT_EQ(rows[4], "100000,1,1,100");
  MonitorState few;
  for (int k = 0; k < 5; ++k) few.on_episode(EpisodeView{2, static_cast<std::uint64_t>(100 * (k + 1)), k < 4, 0, 2.0f});
  few.write_curve_csv(path, 20);  // fewer episodes than a bucket: one row of all
  std::ifstream in_few(path);
  std::getline(in_few, header);
  std::getline(in_few, row);
  EXPECT_EQ(row, "500,0.8,2,5");
  EXPECT_FALSE(std::getline(in_few, row));
}

TEST(MonitorStateTest, LearnerLineShowsBetaAgeAndWaiting) {
  MonitorState state;
  LearnerView l;
  l.updates = 1234;
  l.updates_per_second = 500;
  l.beta = 0.5f;
  l.beta_age_seconds = -1;
  l.inserts_waiting = true;
  l.dropped = 7;
  const Clock::time_point t0 = Clock::now();
  state.on_learner(l, t0);
  const std::string table = state.table(t0);
  EXPECT_NE(table.find("no discriminator seen"), std::string::npos) << table;
  EXPECT_NE(table.find("actors wait"), std::string::npos) << table;
  EXPECT_NE(table.find("dropped 7"), std::string::npos) << table;
  EXPECT_NE(state.progress_line(t0).find("updates 1234 (500/s)"), std::string::npos) << state.progress_line(t0);
}

TEST(MonitorStateTest, DiscriminatorLineShowsItsShareOfTheStepsDue) {
  MonitorState state(std::chrono::milliseconds(3000));
  LearnerView l;
  l.updates = 4000;
  const Clock::time_point t0 = Clock::now();
  state.on_learner(l, t0);
  EXPECT_NE(state.table(t0).find("discriminator: no mact/beta yet"), std::string::npos) << state.table(t0);
  EXPECT_EQ(state.progress_line(t0).find("discriminator"), std::string::npos) << state.progress_line(t0);
  // 310 of 1000 steps due: under SCHED_IDLE it took what CPU time was left.
  state.on_discriminator(DiscriminatorView{12, 0.42, 3.1e-5, 2.0e-5, 310, 1000}, t0);
  const std::string table = state.table(t0);
  EXPECT_NE(table.find("discriminator: beta 0.420  energy 3.10e-05  M 2.00e-05  310 of 1000 steps due (31%, 690 behind)"),
            std::string::npos)
      << table;
  EXPECT_NE(state.progress_line(t0).find("discriminator 31% of its steps"), std::string::npos)
      << state.progress_line(t0);
  EXPECT_NE(state.table(t0 + seconds(4)).find("discriminator (SILENT)"), std::string::npos);
  // Beta fixed (plain SAC, adapt_beta off): no steps due, no share.
  state.on_discriminator(DiscriminatorView{13, 1.0, 0.0, 2.0e-5, 0, 0}, t0);
  EXPECT_NE(state.table(t0).find("0 steps (beta fixed or none due yet)"), std::string::npos) << state.table(t0);
  EXPECT_EQ(state.progress_line(t0).find("discriminator"), std::string::npos) << state.progress_line(t0);
}

}  // namespace
}  // namespace mact::launch
