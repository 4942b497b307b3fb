#pragma once
// The memory this process holds, as the operating system counts it: what a whole-command memory
// limit is measured against (the search's own estimate misses allocator slack and capacity).

#include <cstddef>

namespace fabplan {

// Resident set size in bytes (0 where the system does not say).
[[nodiscard]] std::size_t resident_bytes();

}  // namespace fabplan
