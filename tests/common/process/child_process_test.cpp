#include "common/process/child_process.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sched.h>
#include <string>
#include <thread>
#include <vector>

#include "tests/common/process/process_test_util.h"

namespace mact::process {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using testing::count_of;
using testing::read_file;
using testing::ScratchDir;
using testing::wait_until;

ProcessSpec shell(const std::string& name, const std::string& script,
                  const std::string& log_path = "") {
  ProcessSpec spec;
  spec.name = name;
  spec.argv = {"/bin/sh", "-c", script};
  spec.log_path = log_path;
  return spec;
}

ProcessSpec program(const std::string& name, std::vector<std::string> argv) {
  ProcessSpec spec;
  spec.name = name;
  spec.argv = std::move(argv);
  return spec;
}

// Starts `script` with its output in `log` and waits for it to print "ready"
// (after its traps are installed: a signal before that would hit the defaults).
ChildProcess start_ready(const std::string& name, const std::string& script,
                         const std::string& log) {
  ChildProcess child = ChildProcess::start(shell(name, script, log));
  EXPECT_TRUE(wait_until([&] { return read_file(log).find("ready") != std::string::npos; },
                         seconds(10)))
      << name << " never printed ready";
  return child;
}

TEST(ChildProcessTest, ReportsExitCode) {
  ChildProcess child = ChildProcess::start(shell("exit3", "exit 3"));
  EXPECT_GT(child.pid(), 0);
  const std::optional<int> status = child.wait_for_exit(seconds(10));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(exit_code(*status), 3);
  EXPECT_FALSE(termination_signal(*status).has_value());
  EXPECT_FALSE(exited_cleanly(*status));
  EXPECT_EQ(describe_status(*status), "exited with code 3");
  EXPECT_FALSE(child.running());
  EXPECT_EQ(child.exit_status(), status);
  EXPECT_FALSE(child.signal(SIGTERM)) << "a reaped child must not be signalled";
}

TEST(ChildProcessTest, ZeroTimeoutOnlyChecks) {
  ChildProcess child = ChildProcess::start(program("sleeper", {"sleep", "30"}));
  EXPECT_FALSE(child.wait_for_exit(milliseconds(0)).has_value());
  EXPECT_TRUE(child.running());
}

TEST(ChildProcessTest, SleepStopsOnSigintWithinTheGrace) {
  ChildProcess child = ChildProcess::start(program("sleeper", {"sleep", "30"}));
  ASSERT_TRUE(child.running());
  const int status = child.stop(seconds(20), seconds(20));
  EXPECT_EQ(termination_signal(status), SIGINT) << describe_status(status);
  EXPECT_EQ(describe_status(status), "killed by signal 2 (SIGINT)");
  EXPECT_FALSE(child.running());
}

TEST(ChildProcessTest, ChildIgnoringSigintGetsSigterm) {
  ScratchDir dir("mact_process_test");
  ChildProcess child = start_ready("stubborn", "trap '' INT; echo ready; sleep 30", dir.file("log"));
  const int status = child.stop(milliseconds(200), seconds(20));
  EXPECT_EQ(termination_signal(status), SIGTERM) << describe_status(status);
}

TEST(ChildProcessTest, ChildIgnoringSigintAndSigtermGetsSigkill) {
  ScratchDir dir("mact_process_test");
  ChildProcess child =
      start_ready("deaf", "trap '' INT TERM; echo ready; sleep 30", dir.file("log"));
  const int status = child.stop(milliseconds(100), milliseconds(100));
  EXPECT_EQ(termination_signal(status), SIGKILL) << describe_status(status);
}

TEST(ChildProcessTest, ProcessGroupDiesWithItsLeader) {
  ScratchDir dir("mact_process_test");
  const std::string log = dir.file("log");
  // The background sleep is the shell's child, in the shell's group.
  ChildProcess child = start_ready("parent", "sleep 30 & echo \"helper $!\"; echo ready; wait", log);
  const std::string text = read_file(log);
  const std::size_t at = text.find("helper ");
  ASSERT_NE(at, std::string::npos) << text;
  const pid_t helper = std::stoi(text.substr(at + 7));
  ASSERT_TRUE(testing::process_alive(helper));
  child.stop(seconds(20), seconds(20));
  EXPECT_TRUE(wait_until([&] { return !testing::process_alive(helper); }, seconds(10)))
      << "helper " << helper << " outlived its group leader";
}

TEST(ChildProcessTest, MissingProgramThrowsNamingIt) {
  try {
    static_cast<void>(ChildProcess::start(program("ghost", {"mact_no_such_program_42", "--flag"})));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mact_no_such_program_42"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ghost"), std::string::npos) << e.what();
  }
}

TEST(ChildProcessTest, ExecFailureIsDetectedInTheParent) {
  ScratchDir dir("mact_process_test");
  // A path is not searched in PATH: execve itself fails, in the child.
  const std::string missing = dir.file("no_such_dir/mact_learner");
  try {
    static_cast<void>(ChildProcess::start(program("learner", {missing})));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  const std::string not_executable = dir.file("script.sh");
  std::ofstream(not_executable) << "#!/bin/sh\nexit 0\n";
  ::chmod(not_executable.c_str(), 0644);
  try {
    static_cast<void>(ChildProcess::start(program("script", {not_executable})));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
}

TEST(ChildProcessTest, EnvironmentAndLogFile) {
  ScratchDir dir("mact_process_test");
  const std::string log = dir.file("logs/nested/child.log");  // folders are created
  ProcessSpec spec = shell("env", "echo \"value=$MACT_TEST_VALUE\"; echo \"path=${PATH:+set}\"; "
                                  "echo to-stderr >&2",
                           log);
  spec.env = {{"MACT_TEST_VALUE", "hello 42"}};
  for (int run = 0; run < 2; ++run) {
    ChildProcess child = ChildProcess::start(spec);
    const std::optional<int> status = child.wait_for_exit(seconds(10));
    ASSERT_TRUE(status.has_value());
    EXPECT_TRUE(exited_cleanly(*status)) << describe_status(*status);
  }
  const std::string text = read_file(log);
  EXPECT_EQ(count_of(text, "value=hello 42\n"), 2) << text;  // appended, not truncated
  EXPECT_EQ(count_of(text, "path=set\n"), 2) << "the parent's environment is kept: " << text;
  EXPECT_EQ(count_of(text, "to-stderr\n"), 2) << text;
}

#ifdef __linux__
// spec.cpus pins the child (and what it starts) before exec; an impossible
// set is refused in the parent with the reason.
TEST(ChildProcessTest, CpusPinTheChild) {
  ScratchDir dir("mact_process_test");
  const std::string log = dir.file("cpus.log");
  ProcessSpec spec = shell("pinned", "grep Cpus_allowed_list /proc/self/status", log);
  spec.cpus = {0};
  ChildProcess child = ChildProcess::start(spec);
  const std::optional<int> status = child.wait_for_exit(seconds(10));
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(exited_cleanly(*status)) << describe_status(*status);
  const std::string text = read_file(log);
  EXPECT_NE(text.find("Cpus_allowed_list:\t0\n"), std::string::npos) << text;

  spec.cpus = {1000};  // no such CPU here
  try {
    ChildProcess never = ChildProcess::start(spec);
    ADD_FAILURE() << "started on CPU 1000";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("pinned"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CPU affinity to {1000}"), std::string::npos) << e.what();
  }
  spec.cpus = {-1};
  EXPECT_THROW(ChildProcess::start(spec), std::runtime_error);
}

// spec.idle_priority: the child (and what it starts) runs under SCHED_IDLE
// (policy 5, field 41 of /proc/<pid>/stat); without it, the parent's policy
// (SCHED_OTHER, 0, unless the test itself runs under `chrt -i 0`).
TEST(ChildProcessTest, IdlePriorityRunsTheChildUnderSchedIdle) {
  ScratchDir dir("mact_process_test");
  const int parent_policy = sched_getscheduler(0);
  ASSERT_GE(parent_policy, 0);
  for (const bool idle : {true, false}) {
    const std::string log = dir.file(idle ? "idle.log" : "normal.log");
    ProcessSpec spec = shell("idle", "echo policy=$(cut -d' ' -f41 /proc/self/stat)", log);
    spec.idle_priority = idle;
    ChildProcess child = ChildProcess::start(spec);
    const std::optional<int> status = child.wait_for_exit(seconds(10));
    ASSERT_TRUE(status.has_value());
    EXPECT_TRUE(exited_cleanly(*status)) << describe_status(*status);
    const std::string text = read_file(log);
    const std::string expected = "policy=" + std::to_string(idle ? SCHED_IDLE : parent_policy) + "\n";
    EXPECT_NE(text.find(expected), std::string::npos) << idle << ": " << text;
  }
}
#endif

TEST(ChildProcessTest, EnvironmentOverridesTheParents) {
  ScratchDir dir("mact_process_test");
  const std::string log = dir.file("log");
  ProcessSpec spec = shell("env", "echo \"home=$HOME\"", log);
  spec.env = {{"HOME", "/mact/home"}};
  ChildProcess child = ChildProcess::start(spec);
  ASSERT_TRUE(child.wait_for_exit(seconds(10)).has_value());
  EXPECT_EQ(read_file(log), "home=/mact/home\n");
}

TEST(ChildProcessTest, StdinIsDevNull) {
  ScratchDir dir("mact_process_test");
  const std::string log = dir.file("log");
  ChildProcess child = ChildProcess::start(shell("reader", "read line; echo \"read=$?\"", log));
  ASSERT_TRUE(child.wait_for_exit(seconds(10)).has_value());
  EXPECT_EQ(read_file(log), "read=1\n") << "read must see end of file at once";
}

TEST(ChildProcessTest, DestructorKillsARunningChild) {
  pid_t pid = -1;
  {
    ChildProcess child = ChildProcess::start(program("sleeper", {"sleep", "30"}));
    pid = child.pid();
    ASSERT_EQ(::kill(pid, 0), 0);
  }
  errno = 0;
  EXPECT_EQ(::kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH) << "pid " << pid << " still exists (not killed or not reaped)";
}

TEST(ChildProcessTest, MoveTransfersOwnership) {
  ChildProcess first = ChildProcess::start(program("sleeper", {"sleep", "30"}));
  const pid_t pid = first.pid();
  ChildProcess second = std::move(first);
  EXPECT_EQ(second.pid(), pid);
  EXPECT_EQ(first.pid(), -1);  // NOLINT(bugprone-use-after-move): moved-from state is specified
  EXPECT_FALSE(first.running());
  EXPECT_TRUE(second.running());
  // Assigning over a running child stops it.
  second = ChildProcess::start(program("exit0", {"/bin/sh", "-c", "exit 0"}));
  errno = 0;
  EXPECT_EQ(::kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
}

TEST(ChildProcessTest, SignalNames) {
  EXPECT_EQ(signal_name(SIGINT), "SIGINT");
  EXPECT_EQ(signal_name(SIGKILL), "SIGKILL");
  EXPECT_EQ(signal_name(SIGTERM), "SIGTERM");
}

#ifdef __linux__
// On a thread of its own, so the test's thread keeps its CPU set.
TEST(ChildProcessTest, PinThisThreadPinsOrSaysWhyNot) {
  const std::vector<int> allowed = allowed_cpus();
  ASSERT_FALSE(allowed.empty());
  std::string pinned, after, out_of_range, refused, unchanged;
  std::thread t([&] {
    pinned = pin_this_thread({allowed.front()});
    after = cpu_list(allowed_cpus());
    out_of_range = pin_this_thread({-1});
    refused = pin_this_thread({CPU_SETSIZE - 1});  // no such CPU here
    unchanged = cpu_list(allowed_cpus());
  });
  t.join();
  EXPECT_EQ(pinned, "");
  EXPECT_EQ(after, std::to_string(allowed.front()));
  EXPECT_NE(out_of_range.find("cpu -1 out of [0, "), std::string::npos) << out_of_range;
  EXPECT_NE(refused, "");
  EXPECT_EQ(unchanged, after);  // a refused set leaves the thread where it was
  EXPECT_EQ(pin_this_thread({}), "");
  EXPECT_EQ(cpu_list(allowed_cpus()), cpu_list(allowed));
}
#endif

}  // namespace
}  // namespace mact::process
