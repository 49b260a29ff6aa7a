#pragma once
/// Starting and stopping real child processes (plain POSIX fork + execve; a
/// few Linux extras behind #ifdef). Used by the cluster launcher and by
/// integration tests, which must bound their time and stop every process they
/// started, by PID, even when they fail.
///
/// Process groups: every child is put in a process group of its own (its pid
/// is the group id), and signals go to that whole group. Two reasons:
///  - a terminal Ctrl-C sends SIGINT to the whole foreground group. If the
///    children shared the launcher's group they would get it at the same time
///    as the launcher, and then again when the launcher stops them in order
///    (actors first, learner last): double delivery, and no order. In a group
///    of their own they see only what their parent forwards.
///  - a child that is a shell script (`sh -c '...; sleep 30'`) has children of
///    its own; signalling the group reaches them too.
/// When a child exits, whatever is left in its group is killed (SIGKILL) before
/// the child is reaped, so a script's background helpers do not outlive it.
/// Children in their own group are not in the terminal's foreground group, so
/// their stdin is always /dev/null (a read from the terminal would stop them).
///
/// Orphans: on Linux a child gets `parent_death_signal` when the thread that
/// started it exits (prctl PR_SET_PDEATHSIG), so a launcher or test killed by
/// SIGKILL does not leave its children running. Start children from a thread
/// that lives as long as they should (the main thread).
///
/// Not thread-safe: one thread owns a ChildProcess. SIGCHLD must not be set to
/// SIG_IGN (the children would be reaped by the kernel behind our back).

#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mact::process {

/// What to start.
struct ProcessSpec {
  /// Names the child in messages and reports, e.g. "learner", "actor_2".
  std::string name;
  /// argv[0] is the program: a path (contains '/') or a name looked up in PATH.
  /// Must not be empty.
  std::vector<std::string> argv;
  /// Variables added to (or replacing those of) this process's environment.
  std::vector<std::pair<std::string, std::string>> env;
  /// stdout and stderr are appended to this file (its folder is created);
  /// empty: the child inherits this process's stdout and stderr.
  std::string log_path;
  /// Linux: the signal the child gets when the thread that started it exits;
  /// 0: none. SIGTERM lets a learner write its checkpoint.
  int parent_death_signal = SIGTERM;
  /// Linux: the CPUs the child (and every thread it starts) may run on, set
  /// before exec; each in [0, 1024). Empty: this process's own set.
  std::vector<int> cpus;
  /// Linux: run the child (and its threads) under SCHED_IDLE, set before
  /// exec: it gets a CPU only when no normal thread wants it (and preempts
  /// none). For work that may lag but must not delay others.
  bool idle_priority = false;
};

/// A started child process. Move-only; the destructor stops (SIGTERM, a short
/// grace, then SIGKILL) and reaps a child that is still running.
class ChildProcess {
 public:
  /// Forks and execs `spec`. Throws std::runtime_error naming spec.name and the
  /// program when it cannot be started (not found, not executable, exec
  /// failed, log file not writable); exec failure is detected here, in the
  /// parent, so a returned ChildProcess is running the program.
  [[nodiscard]] static ChildProcess start(const ProcessSpec& spec);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  const std::string& name() const { return name_; }
  /// The child's pid (also its process group id); -1 for a moved-from object.
  pid_t pid() const { return pid_; }

  /// Non-blocking: reaps the child if it has exited. False once it has exited.
  bool running();
  /// Sends `signal_number` to the child's process group. False (and nothing
  /// sent) when the child has already been reaped.
  bool signal(int signal_number);
  /// Waits up to `timeout` for the child to exit; its wait status (see
  /// exit_code(), termination_signal()) or nullopt if it is still running.
  /// A zero timeout only checks; timeouts are capped at one day.
  std::optional<int> wait_for_exit(std::chrono::milliseconds timeout);
  /// Stops the child: SIGINT, up to `interrupt_grace` for it to exit, then
  /// SIGTERM, up to `terminate_grace`, then SIGKILL; reaps it and returns its
  /// wait status. A zero interrupt_grace skips SIGINT. Returns at once if the
  /// child has already exited.
  int stop(std::chrono::milliseconds interrupt_grace,
           std::chrono::milliseconds terminate_grace = std::chrono::seconds(2));
  /// The wait status once the child has been reaped, else nullopt.
  std::optional<int> exit_status() const { return status_; }

 private:
  ChildProcess(std::string name, pid_t pid) : name_(std::move(name)), pid_(pid) {}
  // Reaps the child if it has exited (blocking: waits for it). True if reaped.
  bool reap(bool block);
  void release();

  std::string name_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

/// The exit code of a child that exited normally, else nullopt.
std::optional<int> exit_code(int wait_status);
/// The signal that killed the child, else nullopt.
std::optional<int> termination_signal(int wait_status);
/// True when the child exited normally with code 0.
bool exited_cleanly(int wait_status);
/// "exited with code 3", "killed by signal 2 (SIGINT)".
std::string describe_status(int wait_status);
/// "SIGINT", "SIGKILL", ...; "signal N" for others.
std::string signal_name(int signal_number);

/// The CPUs the calling thread may run on, ascending (Linux sched_getaffinity;
/// elsewhere empty).
std::vector<int> allowed_cpus();

/// A CPU set for messages: "0,2,3" ("" when empty).
std::string cpu_list(const std::vector<int>& cpus);

/// Restricts the calling thread to `cpus` (Linux sched_setaffinity; an empty
/// set changes nothing). Returns "" on success, else why not (a CPU outside
/// [0, CPU_SETSIZE), the kernel's refusal, or "CPU affinity is Linux only").
std::string pin_this_thread(const std::vector<int>& cpus);

}  // namespace mact::process
