#include "deploy/tools/cluster_launcher.h"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <stdexcept>
#include <thread>

namespace mact::launch {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kPollPeriod(100);
constexpr std::chrono::seconds kProgressPeriod(1);

std::string command_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& arg : argv) line += (line.empty() ? "" : " ") + arg;
  return line;
}

void log_event(const process::SupervisorEvent& event) {
  using Kind = process::SupervisorEvent::Kind;
  if (event.kind == Kind::kRestarted) {
    spdlog::info("{}", process::describe(event));
  } else if (event.kind == Kind::kGaveUp || event.kind == Kind::kRestartFailed) {
    spdlog::error("{}", process::describe(event));
  } else {
    spdlog::warn("{}", process::describe(event));
  }
}

std::string how_stopped(const process::StopResult& result) {
  const std::string who = result.name + " (pid " + std::to_string(result.pid) + ")";
  const std::string how = result.status ? process::describe_status(*result.status) : "never ran";
  if (!result.was_running) return who + " was not running; its last run " + how;
  return "stopped " + who + ": " + how + " after " + process::signal_name(result.last_signal);
}

}  // namespace

std::string default_progress_line(const ClusterStatus& status) {
  return (status.stage.empty() ? std::string() : status.stage + " | ") + "cluster: " + std::to_string(status.running) + "/" + std::to_string(status.children) +
         " running, " + std::to_string(status.restarts) + " restarts, up " +
         std::to_string(status.elapsed.count()) + " s";
}

ClusterLauncher::ClusterLauncher(ClusterConfig config)
    : config_(std::move(config)),
      plans_(plan_children(config_)),
      supervisor_(log_event),
      progress_hook_([](const ClusterStatus& s) { spdlog::info("{}", default_progress_line(s)); }) {}

void ClusterLauncher::start() {
  started_ = Clock::now();
  std::filesystem::create_directories(std::filesystem::path(config_.output_dir) / "logs");
  for (const ChildPlan& plan : plans_) {
    pid_t pid = -1;
    try {
      pid = supervisor_.add(plan.spec, plan.options);
    } catch (const std::exception&) {
      stop_children(nullptr);
      throw;
    }
    const std::string cpus = plan.spec.cpus.empty() ? "" : "  [cpus " + process::cpu_list(plan.spec.cpus) + "]";
    spdlog::info("started {} (pid {}): {}  [log {}]{}{}", plan.spec.name, pid,
                 command_line(plan.spec.argv), plan.spec.log_path, cpus,
                 plan.spec.idle_priority ? "  [SCHED_IDLE]" : "");
  }
}

ClusterRunResult ClusterLauncher::run(const std::atomic<bool>& stop_requested,
                                      const std::atomic<bool>& hurry) {
  Clock::time_point next_progress = Clock::now() + kProgressPeriod;
  ClusterRunResult result;
  bool learner_ended = false;
  while (!stop_requested.load()) {
    supervisor_.poll();
    const process::ChildInfo learner = *supervisor_.child("learner");
    if (learner.state == process::ChildState::kExited ||
        learner.state == process::ChildState::kGaveUp) {
      const bool clean = learner.last_status && process::exited_cleanly(*learner.last_status);
      spdlog::log(clean ? spdlog::level::info : spdlog::level::err,
                  "the learner has ended ({}): stopping the cluster",
                  learner.last_status ? process::describe_status(*learner.last_status) : "?");
      result.learner_finished = clean;
      learner_ended = true;
      break;
    }
    if (Clock::now() >= next_progress) {
      next_progress += kProgressPeriod;
      if (progress_hook_) progress_hook_(status());
    }
    std::this_thread::sleep_for(kPollPeriod);
  }
  result.stop_requested = !learner_ended;
  for (const process::ChildInfo& child : supervisor_.children()) {
    const bool failed_exit = child.state == process::ChildState::kExited && child.last_status &&
                             !process::exited_cleanly(*child.last_status);
    if (child.name != "learner" && (child.state == process::ChildState::kGaveUp || failed_exit)) {
      result.failed.push_back(child.name);
    }
  }
  if (result.stop_requested) {
    spdlog::info("stopping: actors, then the discriminator, the learner last (up to {} s); "
                 "Ctrl-C again to kill at once", config_.learner.stop_grace_seconds);
  }
  stop_children(&hurry);
  return result;
}

void ClusterLauncher::stop_children(const std::atomic<bool>* hurry) {
  for (const process::StopResult& result : supervisor_.stop_all(hurry)) {
    const bool forced = result.last_signal == SIGKILL;
    spdlog::log(forced ? spdlog::level::warn : spdlog::level::info, "{}", how_stopped(result));
  }
}

ClusterStatus ClusterLauncher::status() const {
  ClusterStatus status;
  status.stage = stage_label_;
  status.elapsed = std::chrono::duration_cast<std::chrono::seconds>(Clock::now() - started_);
  status.details = supervisor_.children();
  status.children = static_cast<int>(status.details.size());
  status.running = supervisor_.running_count();
  status.restarts = supervisor_.total_restarts();
  return status;
}

}  // namespace mact::launch
