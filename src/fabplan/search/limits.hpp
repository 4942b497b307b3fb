#pragma once
// Stop conditions are values: the search checks them and reports how far it got.

#include <cstddef>
#include <cstdint>
#include <limits>

namespace fabplan::search {

struct SearchLimits {
  std::uint64_t max_states = std::numeric_limits<std::uint64_t>::max();  // situations expanded
  double time_limit_s = std::numeric_limits<double>::infinity();
  std::size_t max_memory_bytes = std::size_t{4} << 30;  // search memory (nodes, situations, index)
  // The whole process's memory, as the system counts it (core/process_memory.hpp): the search
  // stops, with its statistics, before a whole-command limit (--max-memory) stops the program.
  std::size_t max_process_bytes = std::numeric_limits<std::size_t>::max();
};

enum class StopReason { kNone, kMaxStates, kTimeLimit, kMemoryLimit };

[[nodiscard]] const char* to_string(StopReason reason);

}  // namespace fabplan::search
