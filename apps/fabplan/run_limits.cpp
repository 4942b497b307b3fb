#include "run_limits.hpp"

#include <sys/resource.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <new>
#include <string>

#include "exit_codes.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/io/file_write.hpp"
#include "option_checks.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define FABPLAN_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FABPLAN_SANITIZED 1
#endif
#endif

namespace fabplan::app {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<const char*> g_phase{"reading the inputs"};
studgrid::LdrawReadOptions g_ldraw;
Clock::time_point g_deadline = Clock::time_point::max();
// The messages are made before they are needed: a signal handler and an allocator that has just
// failed may not allocate.
char g_time_message[160];
char g_memory_message[160];

// Only async-signal-safe calls from here on: write and _exit.
void say_and_exit(const char* message) {
  io::remove_unfinished_file();
  const char* phase = g_phase.load();
  (void)!::write(STDERR_FILENO, message, std::strlen(message));
  (void)!::write(STDERR_FILENO, phase, std::strlen(phase));
  (void)!::write(STDERR_FILENO, ")\n", 2);
  ::_exit(kExitLimit);
}

extern "C" void on_deadline(int /*signal*/) { say_and_exit(g_time_message); }

void on_allocation_failure() { say_and_exit(g_memory_message); }

void arm_deadline(double seconds) {
  std::snprintf(g_time_message, sizeof g_time_message, "fabplan: time limit of %g s reached (exit 11, while ", seconds);
  g_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  struct sigaction action {};
  action.sa_handler = on_deadline;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGALRM, &action, nullptr);
  itimerval timer{};
  const double whole = std::floor(seconds);
  timer.it_value.tv_sec = static_cast<time_t>(whole);
  timer.it_value.tv_usec = static_cast<suseconds_t>((seconds - whole) * 1e6);
  if (timer.it_value.tv_sec == 0 && timer.it_value.tv_usec == 0) timer.it_value.tv_usec = 1;
  ::setitimer(ITIMER_REAL, &timer, nullptr);
}

void cap_memory(double mib) {
  std::snprintf(g_memory_message, sizeof g_memory_message,
                "fabplan: memory limit of %g MiB reached (exit 11, raise --max-memory; while ", mib);
  std::set_new_handler(on_allocation_failure);
#if !defined(FABPLAN_SANITIZED)
  // The system refuses memory beyond the limit (the sanitizers' shadow memory would not fit).
  const auto bytes = static_cast<rlim_t>(mib * 1024 * 1024);
  rlimit limit{bytes, bytes};
  rlimit now{};
  if (::getrlimit(RLIMIT_DATA, &now) == 0 && now.rlim_max != RLIM_INFINITY && now.rlim_max < bytes) {
    limit = rlimit{now.rlim_max, now.rlim_max};
  }
  ::setrlimit(RLIMIT_DATA, &limit);
#endif
}

}  // namespace

void add_run_limit_options(CLI::App& sub, RunLimits& limits) {
  sub.add_option("--time-limit", limits.time_limit_s,
                 "stop the whole command after this many seconds (exit 11; default: none)")
      ->check(kPositiveNumber);
  sub.add_option("--max-memory", limits.max_memory_mib, "stop the whole command at this many MiB of memory (exit 11)")
      ->check(kPositiveNumber)
      ->capture_default_str();
  sub.add_option("--max-file-size", limits.max_file_mib, "refuse an input file larger than this many MiB (exit 20)")
      ->check(kPositiveNumber)
      ->capture_default_str();
  sub.add_option("--max-parts", limits.max_parts,
                 "refuse a model that expands to more parts and submodel references than this (exit 20)")
      ->check(whole_number_up_to(std::size_t{1} << 32))
      ->capture_default_str();
}

void enforce_run_limits(const RunLimits& limits) {
  io::set_max_file_bytes(static_cast<std::size_t>(limits.max_file_mib * 1024 * 1024));
  g_ldraw.max_parts = limits.max_parts;
  cap_memory(limits.max_memory_mib);
  if (limits.time_limit_s > 0) arm_deadline(limits.time_limit_s);
}

void set_phase(const char* phase) { g_phase = phase; }

search::SearchLimits search_limits_within(const RunLimits& limits, search::SearchLimits search) {
  if (g_deadline != Clock::time_point::max()) {
    // Before the deadline, so the plan file of a stopped search is still written: a fifth of
    // the time left, at most half a second, is kept for that.
    const double left = std::chrono::duration<double>(g_deadline - Clock::now()).count();
    const double for_the_search = left - std::min(0.5, 0.2 * left);
    search.time_limit_s = std::min(search.time_limit_s, std::max(for_the_search, 0.0));
  }
  const auto budget = static_cast<std::size_t>(limits.max_memory_mib * 1024 * 1024);
  search.max_memory_bytes = std::min(search.max_memory_bytes, budget);
  // What the system counts; a margin for what comes after the search (the plan, its check).
  search.max_process_bytes = budget / 20 * 19;
  return search;
}

studgrid::LdrawReadOptions ldraw_read_options() { return g_ldraw; }

}  // namespace fabplan::app
