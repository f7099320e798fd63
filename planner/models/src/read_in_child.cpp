// A reader run first in a child process; see the header.
#include "planner/models/read_in_child.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <stdexcept>

namespace planner::models {

namespace {

// The child's exit status when the reader refused the file. Not 1: that is
// AddressSanitizer's exit status after a report (the urdf_fuzz campaign's
// TinyXML over-read in the child came back as exit status 1).
constexpr int kRefusedExitStatus = 3;

std::string limit_text(int limit_ms) {
  return limit_ms % 1000 == 0 ? std::to_string(limit_ms / 1000) + " s"
                              : std::to_string(limit_ms) + " ms";
}

}  // namespace

void read_in_child_first(const std::string& path, const std::string& what,
                         const std::string& reader, const std::function<bool()>& read,
                         int limit_ms) {
  const pid_t child = ::fork();
  if (child < 0) {
    return;
  }
  if (child == 0) {
    // Die by the signal, whatever handlers the process had (a fuzzer's, a
    // crash reporter's), so the parent sees the crash for what it is.
    for (const int signal_number : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) {
      std::signal(signal_number, SIG_DFL);
    }
    ::_exit(read() ? 0 : kRefusedExitStatus);
  }
  int status = 0;
  for (int waited_ms = 0;; ++waited_ms) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) {
      break;
    }
    if (done < 0 && errno != EINTR) {
      return;  // not ours to wait for (a SIGCHLD handler took it): read there
    }
    if (waited_ms >= limit_ms) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      throw std::runtime_error(path + ": cannot read " + what + ": the reader (" + reader +
                               ") did not finish in " + limit_text(limit_ms) +
                               "; is the file malformed?");
    }
    ::usleep(1000);
  }
  // Exit 0: read; kRefusedExitStatus: the reader's own error, which the
  // caller's read reports; anything else is a crash.
  const bool finished =
      WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == kRefusedExitStatus);
  if (!finished) {
    const std::string how = WIFSIGNALED(status)
                                ? "signal " + std::to_string(WTERMSIG(status))
                                : "exit status " + std::to_string(WEXITSTATUS(status));
    throw std::runtime_error(path + ": cannot read " + what + ": the reader (" + reader +
                             ") crashed on it (" + how + "); is the file malformed?");
  }
}

}  // namespace planner::models
