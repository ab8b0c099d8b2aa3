#pragma once
// Running another program (the figure script's Python) without a shell: its arguments are handed
// over as they are, so no character in a path can become part of a command.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <string>
#include <vector>

#include "../common/pending_outputs.hpp"

extern char** environ;  // NOLINT: POSIX declares it in no header

namespace agrimot_experiment {

/// Runs `argv[0]` (found on the PATH) with `argv` and waits for it; its exit status, or -1 when it
/// could not be started or was killed. `quiet`: its standard output and error go to /dev/null.
/// The child starts with the interrupting signals unblocked and at their defaults (SIGPIPE and
/// SIGXFSZ too), and an
/// interruption of the tool kills it before removing what it was writing into
/// (pending_outputs.hpp).
inline int run_program(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (quiet) {
    posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  }
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  sigset_t defaults = agrimot_tools::interrupting_signals();
  sigaddset(&defaults, SIGPIPE);  // ignored by the tool (pending_outputs.hpp), not by the child
  sigaddset(&defaults, SIGXFSZ);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  auto& pending = agrimot_tools::PendingOutputs::instance();
  pid_t pid = 0;
  int started = 0;
  {
    const auto lock = pending.hold();
    started = posix_spawnp(&pid, args[0], &files, &attributes, args.data(), environ);
    if (started == 0) pending.set_child(pid);
  }
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&files);
  if (started != 0) return -1;

  int status = 0;
  pid_t waited = 0;
  do {
    waited = ::waitpid(pid, &status, 0);
  } while (waited < 0 && errno == EINTR);
  pending.set_child(0);
  if (waited < 0 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace agrimot_experiment
