#pragma once
/// A set of named child processes with a restart policy and an ordered stop.
///
///   Supervisor supervisor([](const SupervisorEvent& e) { spdlog::warn(describe(e)); });
///   supervisor.add(learner_spec, {.restart = on_failure, .stop_order = 2, .stop_grace = 30s});
///   while (!stop_requested) { supervisor.poll(); sleep(100 ms); }
///   for (const StopResult& r : supervisor.stop_all()) ...
///
/// Single-threaded: one thread calls every method (and so gets every callback).
/// poll() never blocks; a restart waits for its backoff across polls.

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/process/child_process.h"

namespace mact::process {

enum class RestartPolicy {
  kNever,      ///< a child that exits stays down
  kOnFailure,  ///< restarted when it exits non-zero or is killed by a signal
};

/// "never" | "on_failure"; throws std::invalid_argument naming `field` otherwise.
RestartPolicy parse_restart_policy(const std::string& text, const std::string& field);
const char* to_string(RestartPolicy policy);

struct RestartConfig {
  RestartPolicy policy = RestartPolicy::kNever;
  /// Restarts allowed over the child's life (not per time window); >= 0.
  int max_restarts = 3;
  /// Delay before the first restart; doubled for each further one, up to
  /// max_backoff. >= 0.
  std::chrono::milliseconds backoff{1000};
  std::chrono::milliseconds max_backoff{30000};
};

struct SupervisedOptions {
  RestartConfig restart;
  /// stop_all() stops children in increasing stop_order; those of equal order
  /// together (all their SIGINTs first, then one wait).
  int stop_order = 0;
  /// How long stop_all() waits after SIGINT before SIGTERM.
  std::chrono::milliseconds stop_grace{5000};
  /// How long stop_all() waits after SIGTERM before SIGKILL.
  std::chrono::milliseconds terminate_grace{2000};
};

enum class ChildState {
  kRunning,         ///< started, not yet seen to exit by poll()
  kRestartPending,  ///< exited; restarted once its backoff has passed
  kExited,          ///< exited and will not be restarted (policy, or exit code 0)
  kGaveUp,          ///< failed after max_restarts restarts
};
const char* to_string(ChildState state);

struct SupervisorEvent {
  enum class Kind {
    kExited,         ///< a child exited; `status`, and `restart_delay` if one follows
    kRestarted,      ///< a child was started again; `pid` is the new pid
    kRestartFailed,  ///< a restart could not start the program; `message` says why
    kGaveUp,         ///< no restarts left; the child stays down
  };
  Kind kind = Kind::kExited;
  std::string name;
  pid_t pid = -1;
  /// kExited: the wait status (see describe_status()).
  std::optional<int> status;
  /// Restarts done so far (including this one for kRestarted).
  int restarts = 0;
  /// The child's RestartConfig::max_restarts.
  int max_restarts = 0;
  /// kExited: the delay before the restart, if the child will be restarted.
  std::optional<std::chrono::milliseconds> restart_delay;
  std::string message;
};

/// One line for a log: "actor_2 (pid 123) exited with code 1; restart 1 of 3 in 1.0 s".
std::string describe(const SupervisorEvent& event);

struct ChildInfo {
  std::string name;
  /// Current pid, or the last one when it is not running.
  pid_t pid = -1;
  ChildState state = ChildState::kRunning;
  int restarts = 0;
  /// Wait status of its last exit, if it has exited.
  std::optional<int> last_status;
};

struct StopResult {
  std::string name;
  pid_t pid = -1;
  /// Wait status of its last run; nullopt if it never ran.
  std::optional<int> status;
  /// True if it was running when stop_all() reached it.
  bool was_running = false;
  /// The last signal stop_all() had to send: SIGINT, SIGTERM or SIGKILL (0:
  /// none, it had exited already).
  int last_signal = 0;
};

class Supervisor {
 public:
  using EventCallback = std::function<void(const SupervisorEvent&)>;

  /// `on_event` (may be empty) hears of every exit, restart and give-up.
  explicit Supervisor(EventCallback on_event = {});
  /// Kills what is still running (each child's ChildProcess destructor); call
  /// stop_all() for an orderly stop.
  ~Supervisor() = default;
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  /// Starts a child and supervises it; returns its pid. Throws
  /// std::runtime_error if it cannot be started (see ChildProcess::start) and
  /// std::invalid_argument for a duplicate name or bad options.
  pid_t add(const ProcessSpec& spec, const SupervisedOptions& options = {});

  /// Non-blocking: reaps children that exited, reports them, restarts those
  /// whose policy and backoff say so. Does nothing after stop_all().
  void poll();

  /// Stops every child, in increasing stop_order: SIGINT, stop_grace, SIGTERM,
  /// terminate_grace, SIGKILL, reaped. Children waiting for a restart are not
  /// restarted. If `hurry` is given and becomes true (a second Ctrl-C), the
  /// graces are cut short: whatever still runs gets SIGKILL. Returns one
  /// result per child in the order stopped.
  std::vector<StopResult> stop_all(const std::atomic<bool>* hurry = nullptr);

  std::vector<ChildInfo> children() const;
  /// The child named `name`, or nullopt.
  std::optional<ChildInfo> child(const std::string& name) const;
  /// Children in state kRunning.
  int running_count() const;
  /// Restarts over all children.
  int total_restarts() const;

 private:
  struct Entry {
    ProcessSpec spec;
    SupervisedOptions options;
    std::optional<ChildProcess> process;
    pid_t last_pid = -1;
    ChildState state = ChildState::kRunning;
    int restarts = 0;
    std::optional<int> last_status;
    std::chrono::steady_clock::time_point restart_at;
  };
  void on_exit(Entry& entry, int status);
  void try_restart(Entry& entry);
  void schedule_restart_or_give_up(Entry& entry, SupervisorEvent& event);
  void report(const SupervisorEvent& event) const;
  static ChildInfo info(const Entry& entry);

  EventCallback on_event_;
  std::vector<Entry> entries_;
  bool stopped_ = false;
};

}  // namespace mact::process
