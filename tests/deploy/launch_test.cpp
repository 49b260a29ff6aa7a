// mact_launch as a real process, over stand-in children (fake_bin/: shell
// scripts that print their pid and arguments and sleep until signalled, or
// for the learner exit with a given code, leaving a curve and a checkpoint).
// The staged tests run a two-stage training config through it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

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
// The staged tests' domain (mact_launch's progress monitor joins it).
constexpr int kStagedDomain = 141;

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
                      std::vector<std::pair<std::string, std::string>> env = {},
                      const std::vector<std::string>& args = {}) {
    ProcessSpec spec;
    spec.name = "mact_launch";
    spec.argv = {MACT_LAUNCH, "-c", config};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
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

  // The lines of the events file (every stand-in's starts, readiness, signals, exits).
  std::vector<std::string> event_lines() const {
    std::vector<std::string> lines;
    std::istringstream text(read_file(events()));
    for (std::string line; std::getline(text, line);) lines.push_back(line);
    return lines;
  }

  // The event lines that are signals ("actor_1 INT") or exits ("learner exit 0").
  std::vector<std::string> stops_and_exits() const {
    std::vector<std::string> lines;
    static const std::regex stop_re("[a-z_0-9]+ (INT|TERM|exit [0-9]+)");
    for (const std::string& line : event_lines()) {
      if (std::regex_match(line, stop_re)) lines.push_back(line);
    }
    return lines;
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
  // (after the failing actor's three runs).
  EXPECT_EQ(stops_and_exits(), (std::vector<std::string>{"actor_2 exit 1", "actor_2 exit 1", "actor_2 exit 1",
                                                         "actor_1 INT", "discriminator INT", "learner INT"}))
      << read_file(events());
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

// A two-stage training config (a: 3000 env steps; b: 2000, learning_starts
// 700) read by every role of the cluster.
class StagedLaunchTest : public LaunchTest {
 protected:
  std::string stage_dir(const std::string& stage) const { return run_dir() + "/" + stage; }

  std::string write_staged_config(const std::string& extra) {
    const std::string training = dir_.file("staged.yaml");
    std::ofstream(training) << "scenario: " << kSource << "/deploy/configs/scenario_5.yaml\n"
                            << "output_dir: " << dir_.file("not_used") << "\n"
                            << "env_steps: 1000\n"
                            << "stages:\n"
                            << "  - name: a\n    env_steps: 3000\n"
                            << "  - name: b\n    env_steps: 2000\n    learning_starts: 700\n";
    const std::string path = dir_.file("cluster.yaml");
    std::ofstream(path) << "bin_dir: " << kSource << "/tests/deploy/fake_bin\n"
                        << "output_dir: " << run_dir() << "\n"
                        << "domain: " << kStagedDomain << "\n"
                        << "learner: {config: " << training << "}\n"
                        << "discriminator: {config: " << training << "}\n"
                        << "actors: {count: 1, config: " << training << "}\n"
                        << extra;
    return path;
  }

  // Each start event's name and arguments ("learner", "-c ... -o ..."), in order.
  std::vector<std::pair<std::string, std::string>> starts() const {
    std::vector<std::pair<std::string, std::string>> result;
    static const std::regex start_re("([a-z_0-9]+) start (.*)");
    std::smatch match;
    for (const std::string& line : event_lines()) {
      if (std::regex_match(line, match, start_re)) result.emplace_back(match[1], match[2]);
    }
    return result;
  }

  // Where `needle` first occurs in the events (-1: nowhere).
  int first_event_with(const std::string& needle) const {
    const std::vector<std::string> lines = event_lines();
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].find(needle) != std::string::npos) return static_cast<int>(i);
    }
    return -1;
  }

  // What the stand-in learner leaves after stage a (3000 env steps from 0
  // updates) and stage b (2000 env steps from stage a's 1500 updates), in the
  // combined curve: env steps and wall seconds continued, updates as counted.
  static std::string expected_combined_curve() {
    return "env_steps,wall_seconds,updates,eval_return,success_rate,danger_rate,collisions,"
           "extra_distance,extra_steps,arrived_share,beta,energy,alpha,train_success_rate,"
           "train_episodes,stage\n"
           "0,0.5,0,-1,0,0,0,0,0,0,1,0,1,0,0,a\n"
           "3000,2.5,1500,2,0.5,0.1,0,0,0,0.75,1,0,0.2,0.25,4,a\n"
           "3000,3,1500,-1,0,0,0,0,0,0,1,0,1,0,0,b\n"
           "5000,5,2500,2,0.5,0.1,0,0,0,0.75,1,0,0.2,0.25,4,b\n";
  }

  std::optional<int> run_to_exit(const std::string& config,
                                 std::vector<std::pair<std::string, std::string>> env,
                                 const std::vector<std::string>& args = {}) {
    ChildProcess launcher = launch(config, std::move(env), args);
    return launcher.wait_for_exit(seconds(40));
  }
};

TEST_F(StagedLaunchTest, RunsStageTwoAfterStageOnesLearnerExitsFromItsCheckpoint) {
  const std::string config = write_staged_config("");
  // An earlier run's resume file: a stage run afresh must not resume from it.
  std::filesystem::create_directories(stage_dir("1_b"));
  std::ofstream(stage_dir("1_b") + "/learner_checkpoint.bin") << "stale\n";

  const std::optional<int> status =
      run_to_exit(config, {{"MACT_FAKE_LEARNER_EXIT", "0"}, {"MACT_FAKE_LEARNER_AWAIT", "2"}});
  ASSERT_TRUE(status.has_value()) << read_file(launch_log());
  EXPECT_EQ(process::exit_code(*status), 0) << read_file(launch_log());

  // Stage a's learner exits, its actor and discriminator are stopped; only then stage b starts.
  EXPECT_EQ(stops_and_exits(), (std::vector<std::string>{"learner exit 0", "actor_1 INT", "discriminator INT",
                                                         "learner exit 0", "actor_1 INT", "discriminator INT"}))
      << read_file(events());
  const auto started = starts();
  ASSERT_EQ(started.size(), 6u) << read_file(events());
  for (std::size_t i = 0; i < started.size(); ++i) {
    const std::string stage = i < 3 ? "0_a" : "1_b";
    EXPECT_NE(started[i].second.find("-c " + stage_dir(stage) + "/config.yaml --domain 141"), std::string::npos)
        << i << ": " << started[i].first << " " << started[i].second;
  }
  // The first "discriminator INT" is stage a's (the last of its stops).
  EXPECT_GT(first_event_with("/1_b/config.yaml"), first_event_with("discriminator INT")) << read_file(events());
  EXPECT_EQ(started_args(stage_dir("1_b") + "/logs/learner.log"),
            std::vector<std::string>{"-c " + stage_dir("1_b") + "/config.yaml --domain 141 -o " + stage_dir("1_b")});
  EXPECT_EQ(started_args(stage_dir("0_a") + "/logs/actor_1.log"),
            std::vector<std::string>{"-c " + stage_dir("0_a") + "/config.yaml --domain 141 --actor-id 1"});

  // Each stage's config: its own keys; stage b from stage a's checkpoint.
  const YAML::Node a = YAML::LoadFile(stage_dir("0_a") + "/config.yaml");
  const YAML::Node b = YAML::LoadFile(stage_dir("1_b") + "/config.yaml");
  EXPECT_EQ(a["env_steps"].as<int>(), 3000);
  EXPECT_FALSE(a["init_checkpoint"]);
  EXPECT_EQ(a["output_dir"].as<std::string>(), stage_dir("0_a"));
  EXPECT_EQ(b["env_steps"].as<int>(), 2000);
  EXPECT_EQ(b["learning_starts"].as<int>(), 700);
  EXPECT_EQ(b["init_checkpoint"].as<std::string>(), stage_dir("0_a") + "/checkpoint.bin");
  EXPECT_EQ(b["output_dir"].as<std::string>(), stage_dir("1_b"));
  EXPECT_EQ(b["scenario"].as<std::string>(), a["scenario"].as<std::string>());

  EXPECT_FALSE(std::filesystem::exists(stage_dir("1_b") + "/learner_checkpoint.bin"));
  EXPECT_EQ(read_file(run_dir() + "/curve.csv"), expected_combined_curve());
  EXPECT_EQ(read_file(run_dir() + "/policy.bin"), "policy of " + stage_dir("1_b") + "\n");
  EXPECT_EQ(read_file(run_dir() + "/checkpoint.bin"), "2500\n");
  const std::string log = read_file(launch_log());
  EXPECT_EQ(count_of(log, "stage 1/2 a: 3000 env steps into " + stage_dir("0_a")), 1) << log;
  EXPECT_EQ(count_of(log, "stage 2/2 b: 2000 env steps into " + stage_dir("1_b") + ", from " +
                              stage_dir("0_a") + "/checkpoint.bin"),
            1)
      << log;
  EXPECT_EQ(count_of(log, "all 2 stages done"), 1) << log;
}

TEST_F(StagedLaunchTest, AFailedFirstStageLearnerStartsNoSecondStage) {
  // Restarted until it gives up, or never restarted: either way the run ends in stage a.
  for (const std::string restart : {"{policy: on_failure, max_restarts: 1, backoff_seconds: 0}", "{policy: never}"}) {
    SCOPED_TRACE(restart);
    std::filesystem::remove_all(run_dir());
    std::filesystem::remove(events());
    const std::string config = write_staged_config("restart: " + restart + "\n");
    const std::optional<int> status = run_to_exit(config, {{"MACT_FAKE_LEARNER_EXIT", "4"}});
    ASSERT_TRUE(status.has_value()) << read_file(launch_log());
    EXPECT_EQ(process::exit_code(*status), 1) << read_file(launch_log());
    EXPECT_EQ(started_args(stage_dir("0_a") + "/logs/learner.log").size(), restart.find("never") != std::string::npos ? 1u : 2u)
        << "one start (and one restart)";
    EXPECT_EQ(first_event_with("1_b"), -1) << read_file(events());
    EXPECT_FALSE(std::filesystem::exists(stage_dir("1_b")));
    EXPECT_FALSE(std::filesystem::exists(run_dir() + "/policy.bin"));
  }
}

TEST_F(StagedLaunchTest, AnActorThatFailsForGoodInTheFirstStageStartsNoSecondStage) {
  const std::string config = write_staged_config("restart: {policy: never}\n");
  // Stage a's learner finishes once the launcher has seen the actor fail.
  const std::optional<int> status =
      run_to_exit(config, {{"MACT_FAKE_LEARNER_EXIT", "0"}, {"MACT_FAKE_FAIL_ACTOR", "1"},
                           {"MACT_FAKE_LAUNCH_LOG", launch_log()}, {"MACT_FAKE_LEARNER_AWAIT_LOG", "exited with code 1"}});
  ASSERT_TRUE(status.has_value()) << read_file(launch_log());
  EXPECT_EQ(process::exit_code(*status), 1) << read_file(launch_log());
  EXPECT_EQ(stops_and_exits(), (std::vector<std::string>{"actor_1 exit 1", "learner exit 0", "discriminator INT"}))
      << read_file(events());
  EXPECT_EQ(first_event_with("1_b"), -1) << read_file(events());
  EXPECT_FALSE(std::filesystem::exists(stage_dir("1_b")));
  EXPECT_FALSE(std::filesystem::exists(run_dir() + "/policy.bin"));
  EXPECT_EQ(read_file(stage_dir("0_a") + "/checkpoint.bin"), "1500\n") << "stage a's checkpoint is kept";
  EXPECT_NE(read_file(launch_log()).find("stage 1/2 a: actor_1 failed during the stage: no later stage starts"),
            std::string::npos)
      << read_file(launch_log());
}

TEST_F(StagedLaunchTest, CtrlCInTheFirstStageStartsNoSecondStage) {
  const std::string config = write_staged_config("");
  ChildProcess launcher = launch(config);
  ASSERT_TRUE(wait_until([&] { return count_of(read_file(events()), " ready\n") == 3; }, seconds(30)))
      << read_file(launch_log());
  launcher.signal(SIGINT);
  const std::optional<int> status = launcher.wait_for_exit(seconds(40));
  ASSERT_TRUE(status.has_value()) << read_file(launch_log());
  EXPECT_EQ(process::exit_code(*status), 0) << read_file(launch_log());
  EXPECT_EQ(stops_and_exits(), (std::vector<std::string>{"actor_1 INT", "discriminator INT", "learner INT"}))
      << read_file(events());
  EXPECT_EQ(first_event_with("1_b"), -1) << read_file(events());
  EXPECT_FALSE(std::filesystem::exists(stage_dir("1_b")));
  EXPECT_FALSE(std::filesystem::exists(run_dir() + "/policy.bin"));
  EXPECT_NE(read_file(launch_log()).find("--from-stage a resumes this stage"), std::string::npos)
      << read_file(launch_log());
}

TEST_F(StagedLaunchTest, FromStageSkipsTheEarlierStagesAndResumesItsOwn) {
  const std::string config = write_staged_config("");
  // What stage a left (as the stand-in writes it), and stage b's resume file.
  std::filesystem::create_directories(stage_dir("0_a"));
  std::filesystem::create_directories(stage_dir("1_b"));
  const std::string stage_a_curve =
      "env_steps,wall_seconds,updates,eval_return,success_rate,danger_rate,collisions,extra_distance,"
      "extra_steps,arrived_share,beta,energy,alpha,train_success_rate,train_episodes\n"
      "0,0.5,0,-1,0,0,0,0,0,0,1,0,1,0,0\n"
      "3000,2.5,1500,2,0.5,0.1,0,0,0,0.75,1,0,0.2,0.25,4\n";
  std::ofstream(stage_dir("0_a") + "/curve.csv") << stage_a_curve;
  std::ofstream(stage_dir("0_a") + "/checkpoint.bin") << "1500\n";
  std::ofstream(stage_dir("1_b") + "/learner_checkpoint.bin") << "resume me\n";

  const std::optional<int> status = run_to_exit(
      config, {{"MACT_FAKE_LEARNER_EXIT", "0"}, {"MACT_FAKE_LEARNER_AWAIT", "2"}}, {"--from-stage", "b"});
  ASSERT_TRUE(status.has_value()) << read_file(launch_log());
  EXPECT_EQ(process::exit_code(*status), 0) << read_file(launch_log());
  const auto started = starts();
  ASSERT_EQ(started.size(), 3u) << read_file(events());
  for (const auto& [name, args] : started) {
    EXPECT_NE(args.find(stage_dir("1_b") + "/config.yaml"), std::string::npos) << name << " " << args;
  }
  EXPECT_FALSE(std::filesystem::exists(stage_dir("0_a") + "/config.yaml")) << "stage a is not run";
  EXPECT_EQ(read_file(stage_dir("0_a") + "/curve.csv"), stage_a_curve);
  EXPECT_EQ(read_file(stage_dir("1_b") + "/learner_checkpoint.bin"), "resume me\n") << "kept: it resumes";
  EXPECT_EQ(read_file(run_dir() + "/curve.csv"), expected_combined_curve());
  EXPECT_EQ(read_file(run_dir() + "/checkpoint.bin"), "2500\n");
}

TEST_F(StagedLaunchTest, FromStageNeedsTheEarlierStagesFilesAndAKnownName) {
  const std::string config = write_staged_config("");
  std::optional<int> status = run_to_exit(config, {}, {"--from-stage", "c"});
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(process::exit_code(*status), 2);
  EXPECT_NE(read_file(launch_log()).find("no stage named 'c' (stages: a, b)"), std::string::npos)
      << read_file(launch_log());

  std::filesystem::create_directories(stage_dir("0_a"));
  std::ofstream(stage_dir("0_a") + "/curve.csv")
      << "env_steps,wall_seconds,updates,eval_return,success_rate,danger_rate,collisions,extra_distance,"
         "extra_steps,arrived_share,beta,energy,alpha,train_success_rate,train_episodes\n";
  status = run_to_exit(config, {}, {"--from-stage", "b"});
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(process::exit_code(*status), 2);
  EXPECT_NE(read_file(launch_log()).find(stage_dir("0_a") + "/checkpoint.bin: no checkpoint of stage 'a'"),
            std::string::npos)
      << read_file(launch_log());
  EXPECT_TRUE(event_lines().empty()) << "nothing is started";
}

TEST_F(StagedLaunchTest, PrintCommandsShowsEachStagesCommands) {
  const std::string config = write_staged_config("");
  const std::optional<int> status = run_to_exit(config, {}, {"--print-commands"});
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(process::exit_code(*status), 0);
  const std::string output = read_file(launch_log());
  const std::string bin = kSource + "/tests/deploy/fake_bin";
  for (const std::string& stage : {std::string("0_a"), std::string("1_b")}) {
    const std::string dir = stage_dir(stage);
    EXPECT_EQ(count_of(output, "learner: " + bin + "/learner/mact_learner -c " + dir + "/config.yaml --domain 141 -o " +
                                   dir + "  > " + dir + "/logs/learner.log\n"),
              1)
        << output;
    EXPECT_EQ(count_of(output, "actor_1: " + bin + "/actor/mact_actor -c " + dir +
                                   "/config.yaml --domain 141 --actor-id 1  > " + dir + "/logs/actor_1.log\n"),
              1)
        << output;
  }
  EXPECT_EQ(count_of(output, "stage 1/2 a: " + stage_dir("0_a") + "/config.yaml (written when the stage starts)\n"),
            1)
      << output;
  EXPECT_EQ(count_of(output, "stage 2/2 b: " + stage_dir("1_b") +
                                 "/config.yaml (written when the stage starts; init_checkpoint " +
                                 stage_dir("0_a") + "/checkpoint.bin)\n"),
            1)
      << output;
  EXPECT_FALSE(std::filesystem::exists(run_dir())) << "nothing is written";
}

}  // namespace
}  // namespace mact::launch
