#include "common/process/child_process.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sched.h>
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "common/check.h"

extern char** environ;

namespace mact::process {
namespace {

using Clock = std::chrono::steady_clock;

// What the child reports through the exec-error pipe when it cannot exec.
struct ChildFailure {
  int stage;  // kStage*
  int error;  // errno
};
constexpr int kStageRedirect = 1;
constexpr int kStageExec = 2;
constexpr int kStageAffinity = 3;
constexpr int kStageScheduler = 4;

#ifdef __linux__
// Fills `mask` with `cpus`; returns "" or why not (a CPU outside [0, CPU_SETSIZE)).
std::string fill_cpu_mask(const std::vector<int>& cpus, cpu_set_t& mask) {
  CPU_ZERO(&mask);
  for (const int cpu : cpus) {
    if (cpu < 0 || cpu >= CPU_SETSIZE) {
      return "cpu " + std::to_string(cpu) + " out of [0, " + std::to_string(CPU_SETSIZE) + ")";
    }
    CPU_SET(static_cast<std::size_t>(cpu), &mask);
  }
  return {};
}
#endif

std::runtime_error start_error(const ProcessSpec& spec, const std::string& what) {
  const std::string program = spec.argv.empty() ? std::string("(no program)") : spec.argv[0];
  return std::runtime_error("cannot start '" + spec.name + "' (" + program + "): " + what);
}

bool is_executable_file(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         ::access(path.c_str(), X_OK) == 0;
}

// execvp's PATH search, done before fork: after fork only async-signal-safe
// calls are allowed, and the parent gets a clear "not found" message.
std::string resolve_program(const ProcessSpec& spec) {
  const std::string& program = spec.argv[0];
  if (program.find('/') != std::string::npos) return program;
  const char* path_env = std::getenv("PATH");
  const std::string path_list = path_env ? path_env : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= path_list.size()) {
    std::size_t end = path_list.find(':', begin);
    if (end == std::string::npos) end = path_list.size();
    const std::string dir = end > begin ? path_list.substr(begin, end - begin) : ".";
    const std::string candidate = dir + "/" + program;
    if (is_executable_file(candidate)) return candidate;
    begin = end + 1;
  }
  throw start_error(spec, "'" + program + "' not found in PATH");
}

// This process's environment with spec.env applied, as "KEY=value" strings.
std::vector<std::string> child_environment(const ProcessSpec& spec) {
  std::vector<std::string> entries;
  for (char** e = environ; e && *e; ++e) entries.emplace_back(*e);
  for (const auto& [key, value] : spec.env) {
    if (key.empty() || key.find('=') != std::string::npos) {
      throw start_error(spec, "bad environment variable name '" + key + "'");
    }
    const std::string prefix = key + "=";
    entries.erase(std::remove_if(entries.begin(), entries.end(),
                                 [&](const std::string& s) { return s.rfind(prefix, 0) == 0; }),
                  entries.end());
    entries.push_back(prefix + value);
  }
  return entries;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  pointers.reserve(strings.size() + 1);
  for (std::string& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

// Closes a file descriptor on scope exit.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

// Moves `fd` above 0..2: a parent started with stdio closed would otherwise get
// them back from open(), and the child's dup2 onto stdio would clobber them.
int above_stdio(int fd) {
  if (fd < 0 || fd > STDERR_FILENO) return fd;
  const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
  ::close(fd);
  return moved;
}

// The log file opened for appending (its folder created), or -1 for none.
int open_log(const ProcessSpec& spec) {
  if (spec.log_path.empty()) return -1;
  const std::filesystem::path parent = std::filesystem::path(spec.log_path).parent_path();
  std::error_code ignored;  // open() below reports a folder that could not be made
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  const int fd =
      above_stdio(::open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));
  if (fd < 0) throw start_error(spec, "log file " + spec.log_path + ": " + std::strerror(errno));
  return fd;
}

// Runs in the forked child: only async-signal-safe calls from here on.
[[noreturn]] void exec_child(const char* program, char* const* argv, char* const* envp, int stdin_fd,
                             int log_fd, int error_fd, int parent_death_signal, pid_t parent,
                             const void* cpu_mask, bool idle_priority) {
  ::setpgid(0, 0);
#ifdef __linux__
  if (cpu_mask != nullptr && ::sched_setaffinity(0, sizeof(cpu_set_t), static_cast<const cpu_set_t*>(cpu_mask)) != 0) {
    const ChildFailure failure{kStageAffinity, errno};
    const ssize_t written = ::write(error_fd, &failure, sizeof failure);
    static_cast<void>(written);
    ::_exit(127);
  }
  if (idle_priority) {
    const sched_param param{};  // SCHED_IDLE takes priority 0; any user may lower their own
    if (::sched_setscheduler(0, SCHED_IDLE, &param) != 0) {
      const ChildFailure failure{kStageScheduler, errno};
      const ssize_t written = ::write(error_fd, &failure, sizeof failure);
      static_cast<void>(written);
      ::_exit(127);
    }
  }
  if (parent_death_signal > 0) {
    ::prctl(PR_SET_PDEATHSIG, parent_death_signal);
    // The parent may have died before prctl took effect.
    if (::getppid() != parent) ::_exit(127);
  }
#else
  static_cast<void>(parent_death_signal);
  static_cast<void>(parent);
  static_cast<void>(cpu_mask);
  static_cast<void>(idle_priority);
#endif
  // The parent's handlers are reset by exec, but ignored signals and the
  // signal mask are inherited: give the program the defaults.
  for (int s = 1; s < NSIG; ++s) {
    if (s == SIGKILL || s == SIGSTOP) continue;
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    ::sigaction(s, &action, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);

  ChildFailure failure{kStageRedirect, 0};
  if (::dup2(stdin_fd, STDIN_FILENO) < 0 ||
      (log_fd >= 0 && (::dup2(log_fd, STDOUT_FILENO) < 0 || ::dup2(log_fd, STDERR_FILENO) < 0))) {
    failure.error = errno;
  } else {
#ifdef __linux__
    // Descriptors the parent opened without O_CLOEXEC (DDS, gtest) stay out.
    ::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC);
#endif
    ::execve(program, argv, envp);
    failure = {kStageExec, errno};
  }
  const ssize_t written = ::write(error_fd, &failure, sizeof failure);
  static_cast<void>(written);
  ::_exit(127);
}

}  // namespace

ChildProcess ChildProcess::start(const ProcessSpec& spec) {
  if (spec.argv.empty()) throw start_error(spec, "empty argv");
  const std::string program = resolve_program(spec);
  std::vector<std::string> argv_strings = spec.argv;
  std::vector<char*> argv = c_strings(argv_strings);
  std::vector<std::string> env_strings = child_environment(spec);
  std::vector<char*> envp = c_strings(env_strings);

  Fd stdin_fd(above_stdio(::open("/dev/null", O_RDONLY | O_CLOEXEC)));
  if (stdin_fd.get() < 0) throw start_error(spec, std::string("/dev/null: ") + std::strerror(errno));
  Fd log_fd(open_log(spec));

  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw start_error(spec, std::string("pipe: ") + std::strerror(errno));
  }
  Fd error_read(above_stdio(pipe_fds[0]));
  Fd error_write(above_stdio(pipe_fds[1]));
  if (error_read.get() < 0 || error_write.get() < 0) {
    throw start_error(spec, std::string("pipe: ") + std::strerror(errno));
  }

  // The CPU set is built here: after fork only async-signal-safe calls.
  const void* cpu_mask = nullptr;
#ifdef __linux__
  cpu_set_t mask;
  if (const std::string bad = fill_cpu_mask(spec.cpus, mask); !bad.empty()) throw start_error(spec, bad);
  if (!spec.cpus.empty()) cpu_mask = &mask;
#else
  if (!spec.cpus.empty()) throw start_error(spec, "cpus: CPU affinity is Linux only");
  if (spec.idle_priority) throw start_error(spec, "idle_priority: SCHED_IDLE is Linux only");
#endif
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw start_error(spec, std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    exec_child(program.c_str(), argv.data(), envp.data(), stdin_fd.get(), log_fd.get(),
               error_write.get(), spec.parent_death_signal, parent, cpu_mask, spec.idle_priority);
  }
  // Both sides call setpgid so the group exists whichever runs first; the
  // parent's call fails harmlessly (EACCES) once the child has exec'd.
  ::setpgid(pid, pid);
  error_write.reset();

  // The pipe closes on a successful exec (O_CLOEXEC) or carries the failure.
  ChildFailure failure{};
  ssize_t got = 0;
  do {
    got = ::read(error_read.get(), &failure, sizeof failure);
  } while (got < 0 && errno == EINTR);
  ChildProcess child(spec.name, pid);
  if (got == 0) return child;

  child.reap(true);
  child.pid_ = -1;
  if (got != static_cast<ssize_t>(sizeof failure)) throw start_error(spec, "exec status unreadable");
  const std::string reason = std::strerror(failure.error);
  if (failure.stage == kStageRedirect) throw start_error(spec, "redirecting stdio: " + reason);
  if (failure.stage == kStageScheduler) throw start_error(spec, "setting SCHED_IDLE: " + reason);
  if (failure.stage == kStageAffinity) {
    throw start_error(spec, "setting CPU affinity to {" + cpu_list(spec.cpus) + "}: " + reason +
                                " (cpus must be CPUs this machine has and this process may use)");
  }
  throw start_error(spec, "exec failed: " + reason);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : name_(std::move(other.name_)), pid_(other.pid_), status_(other.status_) {
  other.pid_ = -1;
  other.status_.reset();
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    release();
    name_ = std::move(other.name_);
    pid_ = other.pid_;
    status_ = other.status_;
    other.pid_ = -1;
    other.status_.reset();
  }
  return *this;
}

ChildProcess::~ChildProcess() { release(); }

void ChildProcess::release() {
  if (pid_ > 0 && !status_) stop(std::chrono::milliseconds(0), std::chrono::milliseconds(250));
  pid_ = -1;
}

bool ChildProcess::reap(bool block) {
  if (status_) return true;
  MACT_CHECK(pid_ > 0) << "reap of a ChildProcess without a child";
  // WNOWAIT leaves the exited child a zombie: its pid, and so its group id,
  // cannot be reused yet, so the group kill below cannot hit a stranger.
  siginfo_t info{};
  int result = 0;
  do {
    info.si_pid = 0;
    result = ::waitid(P_PID, static_cast<id_t>(pid_), &info,
                      WEXITED | WNOWAIT | (block ? 0 : WNOHANG));
  } while (result < 0 && errno == EINTR);
  MACT_CHECK(result == 0) << "waitid(" << pid_ << ") for '" << name_
                          << "': " << std::strerror(errno) << " (is SIGCHLD ignored?)";
  if (info.si_pid == 0) return false;
  ::kill(-pid_, SIGKILL);
  int status = 0;
  pid_t reaped = 0;
  do {
    reaped = ::waitpid(pid_, &status, 0);
  } while (reaped < 0 && errno == EINTR);
  MACT_CHECK(reaped == pid_) << "waitpid(" << pid_ << ") for '" << name_
                             << "': " << std::strerror(errno);
  status_ = status;
  return true;
}

bool ChildProcess::running() {
  if (pid_ <= 0) return false;
  return !reap(false);
}

bool ChildProcess::signal(int signal_number) {
  if (pid_ <= 0 || status_) return false;
  if (::kill(-pid_, signal_number) != 0 && errno == ESRCH) ::kill(pid_, signal_number);
  return true;
}

std::optional<int> ChildProcess::wait_for_exit(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return status_;
  const Clock::time_point deadline =
      Clock::now() + std::min<std::chrono::milliseconds>(timeout, std::chrono::hours(24));
  // Polling (1 ms growing to 20 ms) keeps this free of SIGCHLD handlers,
  // which would belong to the whole process, not to this object.
  std::chrono::milliseconds pause(1);
  while (!reap(false)) {
    const Clock::time_point now = Clock::now();
    if (now >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::min<Clock::duration>(pause, deadline - now));
    pause = std::min(pause * 2, std::chrono::milliseconds(20));
  }
  return status_;
}

int ChildProcess::stop(std::chrono::milliseconds interrupt_grace,
                       std::chrono::milliseconds terminate_grace) {
  MACT_CHECK(pid_ > 0 || status_) << "stop of a ChildProcess without a child";
  if (status_ || reap(false)) return *status_;
  if (interrupt_grace.count() > 0) {
    signal(SIGINT);
    if (wait_for_exit(interrupt_grace)) return *status_;
  }
  signal(SIGTERM);
  if (wait_for_exit(terminate_grace)) return *status_;
  signal(SIGKILL);
  reap(true);
  return *status_;
}

std::optional<int> exit_code(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  return std::nullopt;
}

std::optional<int> termination_signal(int wait_status) {
  if (WIFSIGNALED(wait_status)) return WTERMSIG(wait_status);
  return std::nullopt;
}

bool exited_cleanly(int wait_status) {
  return WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
}

std::string describe_status(int wait_status) {
  if (const auto code = exit_code(wait_status)) return "exited with code " + std::to_string(*code);
  if (const auto sig = termination_signal(wait_status)) {
    return "killed by signal " + std::to_string(*sig) + " (" + signal_name(*sig) + ")" +
           (WCOREDUMP(wait_status) ? ", core dumped" : "");
  }
  return "wait status " + std::to_string(wait_status);
}

std::vector<int> allowed_cpus() {
  std::vector<int> cpus;
#ifdef __linux__
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (::sched_getaffinity(0, sizeof mask, &mask) == 0) {
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
      if (CPU_ISSET(static_cast<std::size_t>(cpu), &mask)) cpus.push_back(cpu);
    }
  }
#endif
  return cpus;
}

std::string pin_this_thread(const std::vector<int>& cpus) {
  if (cpus.empty()) return {};
#ifdef __linux__
  cpu_set_t mask;
  if (std::string bad = fill_cpu_mask(cpus, mask); !bad.empty()) return bad;
  if (::sched_setaffinity(0, sizeof mask, &mask) != 0) return std::strerror(errno);
  return {};
#else
  return "CPU affinity is Linux only";
#endif
}

std::string cpu_list(const std::vector<int>& cpus) {
  std::string text;
  for (const int cpu : cpus) {
    if (!text.empty()) text += ',';
    text += std::to_string(cpu);
  }
  return text;
}

std::string signal_name(int signal_number) {
  switch (signal_number) {
    case SIGHUP: return "SIGHUP";
    case SIGINT: return "SIGINT";
    case SIGQUIT: return "SIGQUIT";
    case SIGILL: return "SIGILL";
    case SIGTRAP: return "SIGTRAP";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGKILL: return "SIGKILL";
    case SIGUSR1: return "SIGUSR1";
    case SIGSEGV: return "SIGSEGV";
    case SIGUSR2: return "SIGUSR2";
    case SIGPIPE: return "SIGPIPE";
    case SIGALRM: return "SIGALRM";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(signal_number);
  }
}

}  // namespace mact::process
