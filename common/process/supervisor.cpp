#include "common/process/supervisor.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <thread>

namespace mact::process {
namespace {

using Clock = std::chrono::steady_clock;

std::chrono::milliseconds backoff_for(const RestartConfig& restart, int restarts_done) {
  std::chrono::milliseconds delay = restart.backoff;
  for (int k = 0; k < restarts_done && delay < restart.max_backoff; ++k) delay *= 2;
  return std::min(delay, restart.max_backoff);
}

std::string seconds_text(std::chrono::milliseconds duration) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", static_cast<double>(duration.count()) / 1000.0);
  return text;
}

}  // namespace

RestartPolicy parse_restart_policy(const std::string& text, const std::string& field) {
  if (text == "never") return RestartPolicy::kNever;
  if (text == "on_failure") return RestartPolicy::kOnFailure;
  throw std::invalid_argument(field + " = '" + text + "': must be never or on_failure");
}

const char* to_string(RestartPolicy policy) {
  return policy == RestartPolicy::kNever ? "never" : "on_failure";
}

const char* to_string(ChildState state) {
  switch (state) {
    case ChildState::kRunning: return "running";
    case ChildState::kRestartPending: return "restart pending";
    case ChildState::kExited: return "exited";
    case ChildState::kGaveUp: return "gave up";
  }
  return "?";
}

std::string describe(const SupervisorEvent& event) {
  std::string line = event.name + " (pid " + std::to_string(event.pid) + ")";
  switch (event.kind) {
    case SupervisorEvent::Kind::kExited:
      line += " " + (event.status ? describe_status(*event.status) : std::string("exited"));
      if (event.restart_delay) {
        line += "; restart " + std::to_string(event.restarts + 1) + " of " +
                std::to_string(event.max_restarts) + " in " + seconds_text(*event.restart_delay);
      }
      return line;
    case SupervisorEvent::Kind::kRestarted:
      return event.name + " restarted (pid " + std::to_string(event.pid) + ", restart " +
             std::to_string(event.restarts) + ")";
    case SupervisorEvent::Kind::kRestartFailed:
      return event.name + " restart " + std::to_string(event.restarts) + " failed: " +
             event.message;
    case SupervisorEvent::Kind::kGaveUp:
      return line + ": giving up after " + std::to_string(event.restarts) + " restart(s)";
  }
  return line;
}

Supervisor::Supervisor(EventCallback on_event) : on_event_(std::move(on_event)) {}

pid_t Supervisor::add(const ProcessSpec& spec, const SupervisedOptions& options) {
  if (stopped_) throw std::invalid_argument("Supervisor::add('" + spec.name + "') after stop_all()");
  if (spec.name.empty()) throw std::invalid_argument("Supervisor::add: a child needs a name");
  for (const Entry& e : entries_) {
    if (e.spec.name == spec.name) {
      throw std::invalid_argument("Supervisor::add: a child named '" + spec.name + "' exists");
    }
  }
  const RestartConfig& r = options.restart;
  if (r.max_restarts < 0 || r.backoff.count() < 0 || r.max_backoff < r.backoff ||
      options.stop_grace.count() < 0 || options.terminate_grace.count() < 0) {
    throw std::invalid_argument("Supervisor::add('" + spec.name +
                                "'): max_restarts, backoff and graces must be >= 0, "
                                "max_backoff >= backoff");
  }
  Entry entry;
  entry.spec = spec;
  entry.options = options;
  entry.process = ChildProcess::start(spec);
  entry.last_pid = entry.process->pid();
  entries_.push_back(std::move(entry));
  return entries_.back().last_pid;
}

void Supervisor::report(const SupervisorEvent& event) const {
  if (on_event_) on_event_(event);
}

void Supervisor::poll() {
  if (stopped_) return;
  for (Entry& entry : entries_) {
    if (entry.state == ChildState::kRunning && !entry.process->running()) {
      on_exit(entry, *entry.process->exit_status());
    }
    if (entry.state == ChildState::kRestartPending && Clock::now() >= entry.restart_at) {
      try_restart(entry);
    }
  }
}

void Supervisor::on_exit(Entry& entry, int status) {
  entry.last_status = status;
  entry.process.reset();
  SupervisorEvent event;
  event.kind = SupervisorEvent::Kind::kExited;
  event.name = entry.spec.name;
  event.pid = entry.last_pid;
  event.status = status;
  event.restarts = entry.restarts;
  event.max_restarts = entry.options.restart.max_restarts;
  if (entry.options.restart.policy == RestartPolicy::kOnFailure && !exited_cleanly(status)) {
    schedule_restart_or_give_up(entry, event);
    return;
  }
  entry.state = ChildState::kExited;
  report(event);
}

// Reports `event` (an exit or a failed restart) and, after it, a give-up if
// no restarts are left.
void Supervisor::schedule_restart_or_give_up(Entry& entry, SupervisorEvent& event) {
  if (entry.restarts < entry.options.restart.max_restarts) {
    const std::chrono::milliseconds delay = backoff_for(entry.options.restart, entry.restarts);
    entry.state = ChildState::kRestartPending;
    entry.restart_at = Clock::now() + delay;
    if (event.kind == SupervisorEvent::Kind::kExited) event.restart_delay = delay;
    report(event);
    return;
  }
  entry.state = ChildState::kGaveUp;
  report(event);
  SupervisorEvent gave_up;
  gave_up.kind = SupervisorEvent::Kind::kGaveUp;
  gave_up.name = entry.spec.name;
  gave_up.pid = entry.last_pid;
  gave_up.status = entry.last_status;
  gave_up.restarts = entry.restarts;
  gave_up.max_restarts = entry.options.restart.max_restarts;
  report(gave_up);
}

void Supervisor::try_restart(Entry& entry) {
  ++entry.restarts;
  SupervisorEvent event;
  event.name = entry.spec.name;
  event.restarts = entry.restarts;
  event.max_restarts = entry.options.restart.max_restarts;
  try {
    entry.process = ChildProcess::start(entry.spec);
  } catch (const std::runtime_error& e) {
    event.kind = SupervisorEvent::Kind::kRestartFailed;
    event.pid = entry.last_pid;
    event.message = e.what();
    schedule_restart_or_give_up(entry, event);
    return;
  }
  entry.last_pid = entry.process->pid();
  entry.state = ChildState::kRunning;
  event.kind = SupervisorEvent::Kind::kRestarted;
  event.pid = entry.last_pid;
  report(event);
}

std::vector<StopResult> Supervisor::stop_all(const std::atomic<bool>* hurry) {
  stopped_ = true;
  std::map<int, std::vector<Entry*>> groups;  // by stop_order, insertion order within
  for (Entry& entry : entries_) groups[entry.options.stop_order].push_back(&entry);

  std::vector<StopResult> results;
  for (auto& [order, group] : groups) {
    struct Stopping {
      Entry* entry;
      std::size_t result;
      Clock::time_point deadline;
    };
    std::vector<Stopping> stopping;
    // Every SIGINT of the group first, then one wait: actors stop together.
    for (Entry* entry : group) {
      StopResult result;
      result.name = entry->spec.name;
      result.pid = entry->last_pid;
      if (entry->state == ChildState::kRunning && entry->process->running()) {
        result.was_running = true;
        const bool interrupt = entry->options.stop_grace.count() > 0;
        result.last_signal = interrupt ? SIGINT : SIGTERM;
        entry->process->signal(result.last_signal);
        const auto grace =
            interrupt ? entry->options.stop_grace : entry->options.terminate_grace;
        stopping.push_back({entry, results.size(), Clock::now() + grace});
      } else if (entry->state == ChildState::kRunning) {
        entry->last_status = *entry->process->exit_status();
        entry->process.reset();
        entry->state = ChildState::kExited;
      } else if (entry->state == ChildState::kRestartPending) {
        entry->state = ChildState::kExited;
      }
      result.status = entry->last_status;
      results.push_back(result);
    }
    while (!stopping.empty()) {
      const bool hurried = hurry && hurry->load();
      const Clock::time_point now = Clock::now();
      for (auto it = stopping.begin(); it != stopping.end();) {
        Entry& entry = *it->entry;
        StopResult& result = results[it->result];
        if (entry.process->running() && (hurried || now >= it->deadline)) {
          if (result.last_signal == SIGINT && !hurried) {
            result.last_signal = SIGTERM;
            it->deadline = now + entry.options.terminate_grace;
          } else {
            result.last_signal = SIGKILL;
          }
          entry.process->signal(result.last_signal);
          if (result.last_signal == SIGKILL) entry.process->wait_for_exit(std::chrono::hours(1));
        }
        if (entry.process->running()) {
          ++it;
          continue;
        }
        entry.last_status = *entry.process->exit_status();
        entry.process.reset();
        entry.state = ChildState::kExited;
        result.status = entry.last_status;
        it = stopping.erase(it);
      }
      if (!stopping.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  return results;
}

ChildInfo Supervisor::info(const Entry& entry) {
  ChildInfo child;
  child.name = entry.spec.name;
  child.pid = entry.last_pid;
  child.state = entry.state;
  child.restarts = entry.restarts;
  child.last_status = entry.last_status;
  return child;
}

std::vector<ChildInfo> Supervisor::children() const {
  std::vector<ChildInfo> all;
  for (const Entry& entry : entries_) all.push_back(info(entry));
  return all;
}

std::optional<ChildInfo> Supervisor::child(const std::string& name) const {
  for (const Entry& entry : entries_) {
    if (entry.spec.name == name) return info(entry);
  }
  return std::nullopt;
}

int Supervisor::running_count() const {
  return static_cast<int>(std::count_if(entries_.begin(), entries_.end(), [](const Entry& e) {
    return e.state == ChildState::kRunning;
  }));
}

int Supervisor::total_restarts() const {
  int total = 0;
  for (const Entry& entry : entries_) total += entry.restarts;
  return total;
}

}  // namespace mact::process
