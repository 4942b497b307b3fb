#pragma once
// Runs of this program as child processes, for `fabplan batch`: each run is a process of its
// own, so the limits it is given (time, memory) and anything it does wrong stay with it.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace fabplan::app {

struct ChildRun {
  pid_t pid = -1;
  std::chrono::steady_clock::time_point started;
};

// Starts this program (/proc/self/exe) with `args` (argv[1] on), its standard output and error
// into the files given, its standard input from /dev/null. Throws std::runtime_error when the
// process cannot be started.
[[nodiscard]] ChildRun start_child(const std::vector<std::string>& args, const std::string& out_file,
                                   const std::string& err_file);

struct ChildEnd {
  pid_t pid = -1;
  int exit_code = 0;  // the process's exit code, or 128 + the signal that ended it
  bool killed = false;
};

// Blocks SIGCHLD in this thread, so that wait_for_a_child sleeps until a child ends. Call it
// before the first start_child.
void block_child_signals();

// Waits for any of the children to end; one that runs past `deadline` seconds is killed first.
[[nodiscard]] ChildEnd wait_for_a_child(const std::vector<ChildRun>& running, double deadline_s);

}  // namespace fabplan::app
