#include "common/process/supervisor.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>

#include "tests/common/process/process_test_util.h"

namespace mact::process {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using testing::count_of;
using testing::read_file;
using testing::ScratchDir;
using testing::wait_until;
using Kind = SupervisorEvent::Kind;

ProcessSpec shell(const std::string& name, const std::string& script,
                  const std::string& log_path = "") {
  ProcessSpec spec;
  spec.name = name;
  spec.argv = {"/bin/sh", "-c", script};
  spec.log_path = log_path;
  return spec;
}

SupervisedOptions on_failure(int max_restarts, milliseconds backoff, milliseconds max_backoff) {
  SupervisedOptions options;
  options.restart.policy = RestartPolicy::kOnFailure;
  options.restart.max_restarts = max_restarts;
  options.restart.backoff = backoff;
  options.restart.max_backoff = max_backoff;
  return options;
}

struct EventLog {
  std::vector<SupervisorEvent> events;
  Supervisor::EventCallback callback() {
    return [this](const SupervisorEvent& e) { events.push_back(e); };
  }
  int count(Kind kind) const {
    return static_cast<int>(std::count_if(events.begin(), events.end(),
                                          [&](const SupervisorEvent& e) { return e.kind == kind; }));
  }
};

// Polls until `name` is in `state` (bounded).
bool poll_until_state(Supervisor& supervisor, const std::string& name, ChildState state) {
  return wait_until(
      [&] {
        supervisor.poll();
        return supervisor.child(name)->state == state;
      },
      seconds(20));
}

TEST(SupervisorTest, RestartsAFailingChildExactlyMaxRestartsTimesThenGivesUp) {
  ScratchDir dir("mact_supervisor_test");
  const std::string log = dir.file("failing.log");
  EventLog log_events;
  Supervisor supervisor(log_events.callback());
  const pid_t first = supervisor.add(shell("failing", "echo run; exit 1", log),
                                     on_failure(3, milliseconds(0), milliseconds(0)));
  EXPECT_GT(first, 0);
  ASSERT_TRUE(poll_until_state(supervisor, "failing", ChildState::kGaveUp));
  for (int k = 0; k < 5; ++k) supervisor.poll();  // no more restarts after giving up

  EXPECT_EQ(log_events.count(Kind::kExited), 4);
  EXPECT_EQ(log_events.count(Kind::kRestarted), 3);
  EXPECT_EQ(log_events.count(Kind::kGaveUp), 1);
  EXPECT_EQ(log_events.count(Kind::kRestartFailed), 0);
  EXPECT_EQ(log_events.events.back().kind, Kind::kGaveUp);
  EXPECT_EQ(log_events.events.back().restarts, 3);
  EXPECT_EQ(count_of(read_file(log), "run\n"), 4) << "1 start + 3 restarts";
  for (const SupervisorEvent& e : log_events.events) {
    if (e.kind != Kind::kExited) continue;
    ASSERT_TRUE(e.status.has_value());
    EXPECT_EQ(exit_code(*e.status), 1);
    EXPECT_EQ(e.name, "failing");
  }
  const ChildInfo info = *supervisor.child("failing");
  EXPECT_EQ(info.restarts, 3);
  EXPECT_EQ(exit_code(*info.last_status), 1);
  EXPECT_EQ(supervisor.total_restarts(), 3);
  EXPECT_EQ(supervisor.running_count(), 0);
  EXPECT_NE(describe(log_events.events.back()).find("giving up after 3"), std::string::npos)
      << describe(log_events.events.back());
}

TEST(SupervisorTest, RestartedChildGetsANewPid) {
  EventLog log_events;
  Supervisor supervisor(log_events.callback());
  const pid_t first = supervisor.add(shell("failing", "exit 7"),
                                     on_failure(1, milliseconds(0), milliseconds(0)));
  ASSERT_TRUE(poll_until_state(supervisor, "failing", ChildState::kGaveUp));
  ASSERT_EQ(log_events.count(Kind::kRestarted), 1);
  const SupervisorEvent& first_exit = log_events.events.at(0);
  EXPECT_EQ(first_exit.kind, Kind::kExited);
  EXPECT_EQ(first_exit.pid, first);
  const SupervisorEvent& restart = log_events.events.at(1);
  EXPECT_EQ(restart.kind, Kind::kRestarted);
  EXPECT_NE(restart.pid, first);
  EXPECT_EQ(log_events.events.at(2).pid, restart.pid) << "the second exit is the new process";
}

TEST(SupervisorTest, BackoffDoublesUpToItsMaximum) {
  EventLog log_events;
  Supervisor supervisor(log_events.callback());
  supervisor.add(shell("failing", "exit 1"), on_failure(4, milliseconds(10), milliseconds(40)));
  ASSERT_TRUE(poll_until_state(supervisor, "failing", ChildState::kGaveUp));
  std::vector<long> delays;
  for (const SupervisorEvent& e : log_events.events) {
    if (e.kind == Kind::kExited && e.restart_delay) delays.push_back(e.restart_delay->count());
  }
  EXPECT_EQ(delays, (std::vector<long>{10, 20, 40, 40}));
}

TEST(SupervisorTest, CleanExitIsNotRestarted) {
  EventLog log_events;
  Supervisor supervisor(log_events.callback());
  supervisor.add(shell("done", "exit 0"), on_failure(3, milliseconds(0), milliseconds(0)));
  ASSERT_TRUE(poll_until_state(supervisor, "done", ChildState::kExited));
  for (int k = 0; k < 5; ++k) supervisor.poll();
  EXPECT_EQ(log_events.count(Kind::kExited), 1);
  EXPECT_EQ(log_events.count(Kind::kRestarted), 0);
  EXPECT_EQ(supervisor.total_restarts(), 0);
}

TEST(SupervisorTest, NeverPolicyDoesNotRestart) {
  EventLog log_events;
  Supervisor supervisor(log_events.callback());
  supervisor.add(shell("failing", "exit 1"));  // default policy: never
  ASSERT_TRUE(poll_until_state(supervisor, "failing", ChildState::kExited));
  for (int k = 0; k < 5; ++k) supervisor.poll();
  EXPECT_EQ(log_events.count(Kind::kExited), 1);
  EXPECT_EQ(log_events.count(Kind::kGaveUp), 0);
  EXPECT_EQ(supervisor.total_restarts(), 0);
}

TEST(SupervisorTest, ARestartThatCannotStartCountsAndGivesUp) {
  ScratchDir dir("mact_supervisor_test");
  const std::string script = dir.file("vanishing.sh");
  // It deletes itself: gone before its restarts.
  std::ofstream(script) << "#!/bin/sh\nrm -f \"$0\"\nexit 1\n";
  ::chmod(script.c_str(), 0755);
  EventLog log_events;
  Supervisor supervisor(log_events.callback());
  ProcessSpec spec;
  spec.name = "vanishing";
  spec.argv = {script};
  supervisor.add(spec, on_failure(2, milliseconds(0), milliseconds(0)));
  ASSERT_TRUE(poll_until_state(supervisor, "vanishing", ChildState::kGaveUp));
  EXPECT_EQ(log_events.count(Kind::kExited), 1);
  EXPECT_EQ(log_events.count(Kind::kRestartFailed), 2);
  EXPECT_EQ(log_events.count(Kind::kRestarted), 0);
  EXPECT_EQ(log_events.count(Kind::kGaveUp), 1);
  for (const SupervisorEvent& e : log_events.events) {
    if (e.kind == Kind::kRestartFailed) {
      EXPECT_NE(e.message.find(script), std::string::npos) << e.message;
    }
  }
}

TEST(SupervisorTest, StopAllStopsInOrderAndReportsHowEachEnded) {
  ScratchDir dir("mact_supervisor_test");
  const std::string order_file = dir.file("order");
  Supervisor supervisor;
  // Each child appends its name to the order file when it gets SIGINT.
  auto child = [&](const std::string& name, int stop_order) {
    ProcessSpec spec = shell(name,
                             "trap 'echo $NAME >> $ORDER; exit 0' INT; echo ready; "
                             "while :; do sleep 1; done",
                             dir.file(name + ".log"));
    spec.env = {{"NAME", name}, {"ORDER", order_file}};
    SupervisedOptions options;
    options.stop_order = stop_order;
    options.stop_grace = seconds(20);
    supervisor.add(spec, options);
  };
  child("learner", 2);
  child("actor_1", 0);
  child("discriminator", 1);
  child("actor_2", 0);
  // One that ignores SIGINT: SIGTERM after its grace.
  ProcessSpec stubborn = shell("stubborn", "trap '' INT; echo ready; sleep 30", dir.file("stubborn.log"));
  SupervisedOptions stubborn_options;
  stubborn_options.stop_order = 1;
  stubborn_options.stop_grace = milliseconds(100);
  stubborn_options.terminate_grace = seconds(20);
  supervisor.add(stubborn, stubborn_options);
  for (const char* name : {"learner", "actor_1", "discriminator", "actor_2", "stubborn"}) {
    ASSERT_TRUE(wait_until(
        [&] { return read_file(dir.file(std::string(name) + ".log")).find("ready") != std::string::npos; },
        seconds(10)))
        << name;
  }

  const std::vector<StopResult> results = supervisor.stop_all();
  ASSERT_EQ(results.size(), 5u);
  const std::vector<std::string> expected = {"actor_1", "actor_2", "discriminator", "stubborn",
                                             "learner"};
  for (std::size_t k = 0; k < results.size(); ++k) {
    EXPECT_EQ(results[k].name, expected[k]);
    EXPECT_TRUE(results[k].was_running) << results[k].name;
    ASSERT_TRUE(results[k].status.has_value()) << results[k].name;
  }
  for (std::size_t k : {0u, 1u, 2u, 4u}) {
    EXPECT_TRUE(exited_cleanly(*results[k].status)) << describe_status(*results[k].status);
    EXPECT_EQ(results[k].last_signal, SIGINT);
  }
  EXPECT_EQ(termination_signal(*results[3].status), SIGTERM);
  EXPECT_EQ(results[3].last_signal, SIGTERM);
  const std::string order = read_file(order_file);
  // Actors (same stop order) in either order, then the discriminator, learner last.
  EXPECT_TRUE(order == "actor_1\nactor_2\ndiscriminator\nlearner\n" ||
              order == "actor_2\nactor_1\ndiscriminator\nlearner\n")
      << order;
  EXPECT_EQ(supervisor.running_count(), 0);
  for (const StopResult& r : results) {
    errno = 0;
    EXPECT_EQ(::kill(r.pid, 0), -1) << r.name;
    EXPECT_EQ(errno, ESRCH) << r.name;
  }
}

TEST(SupervisorTest, StopAllWithHurryKillsAtOnce) {
  ScratchDir dir("mact_supervisor_test");
  Supervisor supervisor;
  SupervisedOptions options;
  options.stop_grace = seconds(30);
  options.terminate_grace = seconds(30);
  supervisor.add(shell("deaf", "trap '' INT TERM; echo ready; sleep 30", dir.file("log")), options);
  ASSERT_TRUE(wait_until([&] { return read_file(dir.file("log")).find("ready") != std::string::npos; },
                         seconds(10)));
  const std::atomic<bool> hurry{true};
  const std::vector<StopResult> results = supervisor.stop_all(&hurry);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].last_signal, SIGKILL);
  EXPECT_EQ(termination_signal(*results[0].status), SIGKILL);
}

TEST(SupervisorTest, StopAllDoesNotRestartAndReportsExitedChildren) {
  EventLog log_events;
  Supervisor supervisor(log_events.callback());
  supervisor.add(shell("failing", "exit 5"), on_failure(3, seconds(30), seconds(30)));
  ASSERT_TRUE(poll_until_state(supervisor, "failing", ChildState::kRestartPending));
  const std::vector<StopResult> results = supervisor.stop_all();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_FALSE(results[0].was_running);
  EXPECT_EQ(results[0].last_signal, 0);
  EXPECT_EQ(exit_code(*results[0].status), 5);
  supervisor.poll();
  EXPECT_EQ(log_events.count(Kind::kRestarted), 0);
  EXPECT_EQ(supervisor.child("failing")->state, ChildState::kExited);
}

TEST(SupervisorTest, RejectsDuplicateNamesAndPropagatesStartFailures) {
  Supervisor supervisor;
  supervisor.add(shell("one", "sleep 30"));
  EXPECT_THROW(supervisor.add(shell("one", "sleep 30")), std::invalid_argument);
  ProcessSpec missing;
  missing.name = "missing";
  missing.argv = {"mact_no_such_program_42"};
  EXPECT_THROW(supervisor.add(missing), std::runtime_error);
  EXPECT_EQ(supervisor.children().size(), 1u);
}

TEST(SupervisorTest, DestructorKillsWhatIsStillRunning) {
  pid_t pid = -1;
  {
    Supervisor supervisor;
    pid = supervisor.add(shell("sleeper", "sleep 30"));
    ASSERT_EQ(::kill(pid, 0), 0);
  }
  errno = 0;
  EXPECT_EQ(::kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
}

TEST(SupervisorTest, ParsesRestartPolicy) {
  EXPECT_EQ(parse_restart_policy("never", "f"), RestartPolicy::kNever);
  EXPECT_EQ(parse_restart_policy("on_failure", "f"), RestartPolicy::kOnFailure);
  EXPECT_THROW(parse_restart_policy("always", "cluster.yaml.restart.policy"), std::invalid_argument);
}

}  // namespace
}  // namespace mact::process
