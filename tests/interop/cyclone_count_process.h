#pragma once
// cyclone_count (tests/interop/cyclone_count.cpp) as a child process of a
// test. The including target defines MACT_CYCLONE_COUNT, the program's path.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace mact::interop_test {

// What cyclone_count reported, parsed from its "key=value ..." line.
struct CountResult {
  int exit_code = -1;
  std::string output;
  std::map<std::string, long long> fields;
  long long field(const std::string& key) const {
    const auto found = fields.find(key);
    return found == fields.end() ? -1 : found->second;
  }
};

// cyclone_count as a child process with its stdout in a pipe. Ended by PID:
// stop() sends SIGTERM, the destructor SIGKILLs one that is still running.
class CycloneCount {
 public:
  explicit CycloneCount(const std::vector<std::string>& args) {
    std::vector<std::string> argv_storage{MACT_CYCLONE_COUNT};
    argv_storage.insert(argv_storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& arg : argv_storage) {
      argv.push_back(arg.data());
    }
    argv.push_back(nullptr);
    // Close-on-exec, so that later children do not hold this pipe open; dup2
    // gives the child a plain stdout.
    int pipe_fds[2];
    if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
      return;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
      pid_ = -1;
    }
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_fds[1]);
    stdout_fd_ = pipe_fds[0];
  }
  ~CycloneCount() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (stdout_fd_ >= 0) {
      ::close(stdout_fd_);
    }
  }
  CycloneCount(const CycloneCount&) = delete;
  CycloneCount& operator=(const CycloneCount&) = delete;

  bool started() const { return pid_ > 0; }

  /// Waits until the child printed the line "matched" (its reader matched a
  /// writer); false on timeout or when the child closed its output first.
  bool wait_for_match(std::chrono::nanoseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (output_.find("matched\n") == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        return false;
      }
      pollfd readable{stdout_fd_, POLLIN, 0};
      if (::poll(&readable, 1, static_cast<int>(left.count())) <= 0) {
        return false;
      }
      char buffer[4096];
      const ssize_t n = ::read(stdout_fd_, buffer, sizeof(buffer));
      if (n <= 0) {
        return false;
      }
      output_.append(buffer, static_cast<std::size_t>(n));
    }
    return true;
  }
  void stop() const {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
    }
  }

  /// Waits for the child to exit on its own (at most `timeout`; then it is
  /// stopped with SIGTERM and, 5 s later, SIGKILL) and parses its output.
  CountResult wait(std::chrono::nanoseconds timeout) {
    CountResult result;
    if (pid_ <= 0) {
      return result;
    }
    int status = 0;
    const auto reap = [&](std::chrono::nanoseconds limit) {
      const auto deadline = std::chrono::steady_clock::now() + limit;
      while (std::chrono::steady_clock::now() < deadline) {
        if (::waitpid(pid_, &status, WNOHANG) == pid_) {
          return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      return false;
    };
    if (!reap(timeout)) {
      stop();
      if (!reap(std::chrono::seconds(5))) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
      }
    }
    pid_ = -1;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    char buffer[4096];
    ssize_t n = 0;
    while ((n = ::read(stdout_fd_, buffer, sizeof(buffer))) > 0) {
      output_.append(buffer, static_cast<std::size_t>(n));
    }
    result.output = output_;
    std::istringstream words(result.output);
    std::string word;
    while (words >> word) {
      const auto equals = word.find('=');
      if (equals != std::string::npos) {
        result.fields[word.substr(0, equals)] = std::stoll(word.substr(equals + 1));
      }
    }
    return result;
  }

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string output_;  // read so far
};

}  // namespace mact::interop_test
