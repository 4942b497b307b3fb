// The whole `fabplan plan` process on the built-in house, start-up included,
// beside the cost of starting any process at all (/bin/true) in the same run.

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

#include "test_paths.hpp"

extern char** environ;

namespace {

int run_process(std::vector<const char*> argv) {
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, argv[0], &actions, nullptr, const_cast<char* const*>(argv.data()), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void process_baseline_true(benchmark::State& state) {
  for (auto _ : state) {
    if (run_process({"/bin/true"}) != 0) state.SkipWithError("/bin/true failed");
  }
}

void process_fabplan_plan_house(benchmark::State& state) {
  for (auto _ : state) {
    if (run_process({fabplan::test_paths::kFabplanExe, "plan", "-q"}) != 0) state.SkipWithError("fabplan plan failed");
  }
}

}  // namespace

BENCHMARK(process_baseline_true)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(process_fabplan_plan_house)->Unit(benchmark::kMillisecond)->MinTime(1.0);
