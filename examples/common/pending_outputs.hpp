#pragma once
// What a tool has begun to write and not yet committed — temporary files, staging folders, a
// child process writing into them — and its handling of SIGINT, SIGTERM and SIGHUP: on any of
// them every pending path is removed, one line goes to stderr, and the tool exits with status 2.
//
// The signals are not handled in a signal handler, where removing a folder tree is not allowed,
// but by a thread that waits for them (sigwait) with the signals blocked in every other thread.
// It takes the same lock as the code that creates and commits outputs and exits while holding
// it, so an interruption never races with a write: it waits for a file being created under a
// pending folder, or for a rename into place, to finish, and nothing runs on after it.

#include <pthread.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace agrimot_tools {

/// The process's uncommitted outputs (see the file comment).
class PendingOutputs {
 public:
  /// The one registry of the process.
  static PendingOutputs& instance() {
    static PendingOutputs registry;
    return registry;
  }

  /// Holds interruptions off while the lock lives: take it to create a path and register it,
  /// to write files inside a pending folder, and to commit.
  [[nodiscard]] std::unique_lock<std::recursive_mutex> hold() {
    return std::unique_lock<std::recursive_mutex>(mutex_);
  }

  /// Registers a file or folder to remove unless it is dropped first.
  void add(const std::filesystem::path& path) {
    const auto lock = hold();
    paths_.push_back(path);
  }

  /// Forgets `path`: it was committed (renamed into place) or removed.
  void drop(const std::filesystem::path& path) {
    const auto lock = hold();
    paths_.erase(std::remove(paths_.begin(), paths_.end(), path), paths_.end());
  }

  /// Removes `path` (a file or a folder tree) and forgets it.
  void discard(const std::filesystem::path& path) {
    const auto lock = hold();
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
    drop(path);
  }

  /// The child process writing into a pending folder (0: none), killed before it is removed.
  void set_child(pid_t pid) {
    const auto lock = hold();
    child_ = pid;
  }

  /// Kills the child, removes every pending path. Called by the interruption thread.
  void remove_everything() {
    const auto lock = hold();
    if (child_ > 0) {
      ::kill(child_, SIGKILL);
      ::waitpid(child_, nullptr, 0);
      child_ = 0;
    }
    std::error_code ignored;
    for (const auto& path : paths_) std::filesystem::remove_all(path, ignored);
    paths_.clear();
  }

 private:
  PendingOutputs() = default;

  std::recursive_mutex mutex_;
  std::vector<std::filesystem::path> paths_;
  pid_t child_ = 0;
};

/// The signals that interrupt a tool.
inline sigset_t interrupting_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

/// Makes SIGINT, SIGTERM and SIGHUP remove the pending outputs and exit with status 2, printing
/// "<tool>: interrupted by <signal>; no output written or replaced". Call first in main, before
/// any thread starts (threads inherit the blocked signals). Also ignores SIGXFSZ and SIGPIPE, so
/// that a write beyond the file-size limit, or to a closed pipe, fails with an error the tool
/// reports instead of killing it silently.
inline void handle_interruptions(const char* tool) {
  ::signal(SIGXFSZ, SIG_IGN);
  ::signal(SIGPIPE, SIG_IGN);
  const sigset_t set = interrupting_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([tool, set] {
    int signal = 0;
    if (sigwait(&set, &signal) != 0) return;
    auto& pending = PendingOutputs::instance();
    auto lock = pending.hold();  // kept until the process ends: nothing is created after this
    pending.remove_everything();
    const std::string line = std::string(tool) + ": interrupted by " + ::strsignal(signal) +
                             "; no output written or replaced\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, line.data(), line.size());
    ::_exit(2);
  }).detach();
}

}  // namespace agrimot_tools
