#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

extern char** environ;

namespace fabplan::app {

ChildRun start_child(const std::vector<std::string>& args, const std::string& out_file, const std::string& err_file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<std::string> argv_text{"fabplan"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(argv_text.size() + 1);
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The child starts with no signal blocked (the parent blocks SIGCHLD to wait for it).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  ChildRun run;
  run.started = std::chrono::steady_clock::now();
  const int error = posix_spawn(&run.pid, "/proc/self/exe", &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error(std::string("cannot start a run: ") + std::strerror(error));
  return run;
}

void block_child_signals() {
  sigset_t child;
  sigemptyset(&child);
  sigaddset(&child, SIGCHLD);
  pthread_sigmask(SIG_BLOCK, &child, nullptr);
}

ChildEnd wait_for_a_child(const std::vector<ChildRun>& running, double deadline_s) {
  sigset_t child;
  sigemptyset(&child);
  sigaddset(&child, SIGCHLD);
  for (;;) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      ChildEnd end;
      end.pid = pid;
      end.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      end.killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
      return end;
    }
    if (pid < 0 && errno != EINTR) throw std::runtime_error(std::string("waiting for a run: ") + std::strerror(errno));
    // Sleep until a child ends (SIGCHLD, blocked, stays pending until taken here) or the first
    // deadline; a child past its deadline is killed.
    const auto now = std::chrono::steady_clock::now();
    double wait_s = 1.0;
    for (const ChildRun& r : running) {
      const double left = deadline_s - std::chrono::duration<double>(now - r.started).count();
      if (left <= 0) kill(r.pid, SIGKILL);
      wait_s = std::clamp(left, 0.001, wait_s);
    }
    timespec timeout{static_cast<time_t>(wait_s),
                     static_cast<long>((wait_s - static_cast<double>(static_cast<time_t>(wait_s))) * 1e9)};
    (void)sigtimedwait(&child, nullptr, &timeout);
  }
}

}  // namespace fabplan::app
