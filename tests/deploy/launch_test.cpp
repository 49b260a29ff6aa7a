// mact_launch as a real process, over stand-in children (fake_bin/: shell
// scripts that print their pid and arguments and sleep until signalled).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "common/process/child_process.h"
#include "tests/common/process/process_test_util.h"

namespace mact::launch {
namespace {

using process::ChildProcess;
using process::ProcessSpec;
using process::testing::count_of;
using process::testing::process_alive;
using process::testing::read_file;
using process::testing::ScratchDir;
using process::testing::wait_until;
using std::chrono::seconds;

const std::string kSource = MACT_SOURCE_DIR;
const std::string kConfigs = kSource + "/tests/deploy/fake_configs";

class LaunchTest : public ::testing::Test {
 protected:
  std::string run_dir() const { return dir_.file("run"); }
  std::string child_log(const std::string& name) const { return run_dir() + "/logs/" + name + ".log"; }
  std::string launch_log() const { return dir_.file("launch.log"); }
  std::string events() const { return dir_.file("events"); }

  std::string write_config(const std::string& extra) {
    const std::string path = dir_.file("cluster.yaml");
    std::ofstream(path) << "bin_dir: " << kSource << "/tests/deploy/fake_bin\n"
                        << "output_dir: " << run_dir() << "\n"
                        << "domain: 77\n"
                        << "learner: {config: " << kConfigs << "/learner.yaml}\n"
                        << "discriminator: {config: " << kConfigs << "/discriminator.yaml}\n"
                        << extra;
    return path;
  }

  ChildProcess launch(const std::string& config,
                      std::vector<std::pair<std::string, std::string>> env = {}) {
    ProcessSpec spec;
    spec.name = "mact_launch";
    spec.argv = {MACT_LAUNCH, "-c", config};
    env.emplace_back("MACT_FAKE_EVENTS", events());
    spec.env = env;
    spec.log_path = launch_log();
    return ChildProcess::start(spec);
  }

  bool ready(const std::string& name) const {
    return read_file(child_log(name)).find("ready\n") != std::string::npos;
  }

  // The pids a stand-in printed: "started pid=N" and "sleeper pid=N" lines.
  static std::vector<pid_t> pids_in(const std::string& log) {
    std::vector<pid_t> pids;
    const std::string text = read_file(log);
    static const std::regex pid_re("pid=([0-9]+)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), pid_re);
         it != std::sregex_iterator(); ++it) {
      pids.push_back(std::stoi((*it)[1]));
    }
    return pids;
  }

  // The arguments of every start in a stand-in's log.
  static std::vector<std::string> started_args(const std::string& log) {
    std::vector<std::string> args;
    std::istringstream lines(read_file(log));
    static const std::regex start_re("started pid=[0-9]+ args: (.*)");
    std::smatch match;
    for (std::string line; std::getline(lines, line);) {
      if (std::regex_match(line, match, start_re)) args.push_back(match[1]);
    }
    return args;
  }

  ScratchDir dir_{"mact_launch_test"};
};

TEST_F(LaunchTest, StartsRestartsAndStopsTheCluster) {
  const std::string config = write_config(
      "actors: {count: 2, config: " + kConfigs + "/actor.yaml}\n"
      "restart: {policy: on_failure, max_restarts: 2, backoff_seconds: 0.05}\n");
  ChildProcess launcher = launch(config, {{"MACT_FAKE_FAIL_ACTOR", "2"}});

  ASSERT_TRUE(wait_until(
      [&] {
        return ready("learner") && ready("discriminator") && ready("actor_1") &&
               read_file(launch_log()).find("giving up") != std::string::npos;
      },
      seconds(30)))
      << read_file(launch_log());
  ASSERT_TRUE(launcher.running()) << read_file(launch_log());

  // Each child got the argv built from the config.
  const std::string domain = "--domain 77";
  EXPECT_EQ(started_args(child_log("learner")),
            std::vector<std::string>{"-c " + kConfigs + "/learner.yaml " + domain + " -o " + run_dir()});
  EXPECT_EQ(started_args(child_log("discriminator")),
            std::vector<std::string>{"-c " + kConfigs + "/discriminator.yaml " + domain});
  EXPECT_EQ(started_args(child_log("actor_1")),
            std::vector<std::string>{"-c " + kConfigs + "/actor.yaml " + domain + " --actor-id 1"});
  // The failing actor: started once and restarted exactly max_restarts = 2 times.
  const std::vector<std::string> failing = started_args(child_log("actor_2"));
  EXPECT_EQ(failing, std::vector<std::string>(3, "-c " + kConfigs + "/actor.yaml " + domain +
                                                     " --actor-id 2"));
  const std::vector<pid_t> failing_pids = pids_in(child_log("actor_2"));
  EXPECT_EQ(std::set<pid_t>(failing_pids.begin(), failing_pids.end()).size(), 3u)
      << "each restart is a new process";
  const std::string report = read_file(launch_log());
  EXPECT_EQ(count_of(report, "actor_2 restarted"), 2) << report;
  EXPECT_EQ(count_of(report, "exited with code 1"), 3) << report;
  EXPECT_EQ(count_of(report, "actor_2 (pid " + std::to_string(failing_pids.back()) +
                                 "): giving up after 2 restart(s)"),
            1)
      << report;
  EXPECT_EQ(count_of(report, "learner restarted") + count_of(report, "actor_1 restarted") +
                count_of(report, "discriminator restarted"),
            0)
      << report;

  std::vector<pid_t> pids;
  for (const char* name : {"learner", "discriminator", "actor_1"}) {
    const std::vector<pid_t> p = pids_in(child_log(name));
    ASSERT_EQ(p.size(), 2u) << name << ": the script and its sleep";
    for (pid_t pid : p) EXPECT_TRUE(process_alive(pid)) << name << " pid " << pid;
    pids.insert(pids.end(), p.begin(), p.end());
  }

  // Ctrl-C: mact_launch is the only process in its group (children have their own).
  launcher.signal(SIGINT);
  const std::optional<int> status = launcher.wait_for_exit(seconds(40));
  ASSERT_TRUE(status.has_value()) << "mact_launch did not exit after SIGINT";
  EXPECT_EQ(process::exit_code(*status), 0) << process::describe_status(*status) << "\n"
                                           << read_file(launch_log());
  for (pid_t pid : pids) {
    EXPECT_TRUE(wait_until([&] { return !process_alive(pid); }, seconds(10))) << "pid " << pid;
  }
  // Each child got one SIGINT, forwarded in order: actor, discriminator, learner.
  EXPECT_EQ(read_file(events()), "actor_1 INT\ndiscriminator INT\nlearner INT\n");
}

TEST_F(LaunchTest, LearnerExitEndsTheCluster) {
  const std::string config = write_config("actors: {count: 1, config: " + kConfigs + "/actor.yaml}\n");
  ChildProcess launcher = launch(config, {{"MACT_FAKE_LEARNER_EXIT", "0"}});
  const std::optional<int> status = launcher.wait_for_exit(seconds(40));
  ASSERT_TRUE(status.has_value()) << read_file(launch_log());
  EXPECT_EQ(process::exit_code(*status), 0) << read_file(launch_log());
  EXPECT_NE(read_file(launch_log()).find("the learner has ended (exited with code 0)"),
            std::string::npos)
      << read_file(launch_log());
  for (const char* name : {"discriminator", "actor_1"}) {
    for (pid_t pid : pids_in(child_log(name))) {
      EXPECT_TRUE(wait_until([&] { return !process_alive(pid); }, seconds(10)))
          << name << " pid " << pid;
    }
  }
}

TEST_F(LaunchTest, FailingLearnerGivesExitCodeOne) {
  const std::string config = write_config(
      "actors: {count: 0}\nrestart: {policy: on_failure, max_restarts: 1, backoff_seconds: 0}\n");
  ChildProcess launcher = launch(config, {{"MACT_FAKE_LEARNER_EXIT", "4"}});
  const std::optional<int> status = launcher.wait_for_exit(seconds(40));
  ASSERT_TRUE(status.has_value()) << read_file(launch_log());
  EXPECT_EQ(process::exit_code(*status), 1) << read_file(launch_log());
  EXPECT_EQ(started_args(child_log("learner")).size(), 2u) << "one start, one restart";
}

TEST_F(LaunchTest, BadConfigExitsNonZeroNamingFileAndField) {
  const std::string config = write_config("actors: {count: 2, confg: x}\n");
  ChildProcess launcher = launch(config);
  const std::optional<int> status = launcher.wait_for_exit(seconds(20));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(process::exit_code(*status), 2);
  const std::string output = read_file(launch_log());
  EXPECT_NE(output.find(config + ".actors: unknown key(s): confg"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(run_dir())) << "nothing is started";
}

TEST_F(LaunchTest, ProgramThatCannotStartStopsTheOthersAndExitsNonZero) {
  const std::string config =
      write_config("actors: {count: 1, config: " + kConfigs + "/actor.yaml, program: actor/no_such_actor}\n");
  ChildProcess launcher = launch(config);
  const std::optional<int> status = launcher.wait_for_exit(seconds(40));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(process::exit_code(*status), 1);
  const std::string output = read_file(launch_log());
  EXPECT_NE(output.find("cannot start 'actor_1'"), std::string::npos) << output;
  EXPECT_NE(output.find("actor/no_such_actor"), std::string::npos) << output;
  // The learner and discriminator were started, then stopped.
  static const std::regex started_re("started (learner|discriminator) \\(pid ([0-9]+)\\)");
  int started = 0;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), started_re);
       it != std::sregex_iterator(); ++it, ++started) {
    const pid_t pid = std::stoi((*it)[2]);
    EXPECT_TRUE(wait_until([&] { return !process_alive(pid); }, seconds(10))) << (*it)[1];
  }
  EXPECT_EQ(started, 2) << output;
}

}  // namespace
}  // namespace mact::launch
