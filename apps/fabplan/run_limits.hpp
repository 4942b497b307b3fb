#pragma once
// Limits on a whole command, from the first byte it reads to the last it writes: the time
// (--time-limit), the memory (--max-memory), the size of an input file (--max-file-size) and the
// parts a model may expand to (--max-parts). Reaching the time or memory limit is exit 11 with
// what the command was doing; the search, told the time and memory left, stops on its own first
// and reports how far it got.

#include <CLI/CLI.hpp>
#include <cstddef>

#include "fabplan/search/limits.hpp"
#include "fabplan/studgrid/ldraw.hpp"

namespace fabplan::app {

struct RunLimits {
  double time_limit_s = 0;  // 0: none
  double max_memory_mib = 4096;
  double max_file_mib = 64;
  std::size_t max_parts = studgrid::kDefaultMaxParts;
};

void add_run_limit_options(CLI::App& sub, RunLimits& limits);

// Applies the limits to this process from now on. Call it first thing in a command.
void enforce_run_limits(const RunLimits& limits);

// What the command is doing, named when a limit stops it ("reading the goal", "searching").
void set_phase(const char* phase);

// The search's limits within the command's: the time still left and the memory, so the
// search stops with its statistics before the command's limit stops the program.
[[nodiscard]] search::SearchLimits search_limits_within(const RunLimits& limits, search::SearchLimits search);

// The caps on reading LDraw that the command line set (enforce_run_limits).
[[nodiscard]] studgrid::LdrawReadOptions ldraw_read_options();

}  // namespace fabplan::app
